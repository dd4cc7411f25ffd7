#pragma once
// Random tabletop worlds from a seed: objects of a category mix in stable resting poses with random yaw, apart
// from each other, some of them right next to another (touching or occluding, as in cluttered scenes).
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/world.hpp"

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
  int attempts = 400;            // placement tries per object
  // Share of objects taken from the YCB meshes (ycb_directory/categories.csv) instead of parametric models;
  // only categories the table lists can be drawn from it.
  double ycb_share = 0.0;
  std::string ycb_directory;
};

// Same arguments -> the same world, bit for bit. Throws WorldError when an object cannot be placed (naming which,
// and how many tries) or for an unknown category in the mix.
World generate_world(uint64_t seed, int n_objects, const CategoryMix& mix = {},
                     const WorldGeneratorOptions& options = {});

}  // namespace gpipm::sim
