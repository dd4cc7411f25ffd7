#pragma once
// How cluttered a world is as a camera sees it: how close each object is to another, how much of it is in the
// image and how much of that the others leave visible.
#include <vector>

#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/world.hpp"

namespace gpipm::sim {

struct ObjectClutter {
  int id = 0;
  double nearest_gap = 0;      // metres between its footprint and the nearest other one (infinity: alone)
  double in_view = 0;          // share of its hull's points in the image (CameraView::visible_fraction)
  double unoccluded = 0;       // its pixels in the world's picture over its pixels with the other objects gone
};

// One entry per object, in world order. Renders the world once and each object alone once (no depth noise).
std::vector<ObjectClutter> world_clutter(const World& world, const CameraView& view);

}  // namespace gpipm::sim
