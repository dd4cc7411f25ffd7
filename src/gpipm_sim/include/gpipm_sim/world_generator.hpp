#pragma once
// Random tabletop worlds from a seed: objects of a category mix in stable resting poses with random yaw, apart
// from each other, some of them right next to another (touching or occluding, as in cluttered scenes), right
// behind another as the camera sees it, or only partly in the camera's view.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/world.hpp"
#include "gpipm_sim/world_yaml.hpp"  // WorldError

namespace gpipm::sim {

// Category -> relative weight; empty = every parametric category alike.
using CategoryMix = std::map<std::string, double>;

struct WorldGeneratorOptions {
  Table table;
  double close_fraction = 0.3;   // share of objects placed next to an earlier one
  double close_gap_min = 0.001;  // metres between a close object and its neighbour
  double close_gap_max = 0.01;
  double clearance = 0.02;       // minimum gap between other objects
  double edge_margin = 0.05;     // kept free along the table edges
  // Centre region the objects are placed in (half sizes, metres); zero = the whole table minus edge_margin.
  Eigen::Vector2d placement_half_size = Eigen::Vector2d::Zero();
  // Share of objects set down on their own base (the model's -z face, how people put cans and cups on a table)
  // when that pose is stable; the others take a stable pose drawn by its probability (as if dropped).
  double upright_share = 0.6;
  // When set, every object is placed where this camera sees its whole hull: a robot that cannot see an object
  // cannot sort it.
  std::optional<CameraView> view;
  // Share of objects placed right behind an earlier one as `view` sees it (needs view): along the camera's ground
  // direction through that one, a gap in [behind_gap_min, behind_gap_max] behind it, so the front one hides part
  // of it. 0 draws nothing for it: the worlds stay those of before the option.
  double behind_fraction = 0.0;
  double behind_gap_min = 0.003;
  double behind_gap_max = 0.03;
  double behind_spread_degrees = 20.0;  // the direction varies this much about the camera's, to either side
  // Share of objects that need only be partly in `view`: at least min_visible_fraction of their hull's points in
  // the image instead of all of them (an object at the edge of what the robot sees). 0: every object whole.
  double partly_visible_share = 0.0;
  double min_visible_fraction = 0.4;
  int attempts = 400;            // placement tries per object
  // Share of objects taken from the YCB meshes (ycb_directory/categories.csv) instead of parametric models;
  // only categories the table lists can be drawn from it.
  double ycb_share = 0.0;
  std::string ycb_directory;
};

// An object found no place in options.attempts tries: bad luck with the seed, not a wrong argument (draw_world
// tries again).
class PlacementError : public WorldError {
 public:
  PlacementError(const std::string& what, int object_id, std::string category)
      : WorldError(what), object_id(object_id), category(std::move(category)) {}
  int object_id;         // 1-based: the objects before it were placed
  std::string category;
};

// Same arguments -> the same world, bit for bit. Throws PlacementError when an object cannot be placed (naming
// which, and how many tries), WorldError for an unknown category in the mix, a bad weight or bad options.
World generate_world(uint64_t seed, int n_objects, const CategoryMix& mix = {},
                     const WorldGeneratorOptions& options = {});

}  // namespace gpipm::sim
