#pragma once
// Worlds that never fail for bad luck: an evaluation or a demo round draws another world, and says so, when the
// seed it was given cannot place its objects.
#include <cstdint>
#include <string>

#include "gpipm_sim/world_generator.hpp"

namespace gpipm::sim {

struct DrawnWorld {
  World world;
  std::string note;  // empty when the world is the one asked for; else what was drawn instead, and why
};

// generate_world(seed, n_objects, mix, options); when it throws PlacementError, the same with `reseeds` seeds
// derived from `seed` (derive_seed), then all of that with one object fewer each time, down to one object.
// Unknown categories, bad weights and bad options throw WorldError at once: they are the caller's mistake. Throws
// PlacementError when not even one object can be placed.
DrawnWorld draw_world(uint64_t seed, int n_objects, const CategoryMix& mix = {},
                      const WorldGeneratorOptions& options = {}, int reseeds = 5);

// The seed draw_world tries as its `attempt`-th (1-based) replacement of `seed`.
uint64_t redrawn_seed(uint64_t seed, int attempt);

}  // namespace gpipm::sim
