#include "gpipm_sim/world_draw.hpp"

#include <optional>
#include <sstream>

#include "gpipm_sim/random.hpp"

namespace gpipm::sim {

namespace {

// Far from the streams generate_world derives its objects' seeds from (0, 1, 2, ...).
constexpr uint64_t kRedrawStream = 0x7EED0000ull;

std::string note_of(uint64_t seed, int n_objects, const PlacementError& first, uint64_t drawn_seed, int drawn) {
  std::ostringstream s;
  s << "seed " << seed << " could not place " << n_objects << " objects (object " << first.object_id << ", "
    << first.category << ", found no place); drew ";
  if (drawn == n_objects) {
    s << "seed " << drawn_seed << " instead";
  } else {
    s << drawn << " object" << (drawn == 1 ? "" : "s") << " with seed " << drawn_seed << " instead";
  }
  return s.str();
}

}  // namespace

uint64_t redrawn_seed(uint64_t seed, int attempt) {
  return derive_seed(seed, kRedrawStream + static_cast<uint64_t>(attempt));
}

DrawnWorld draw_world(uint64_t seed, int n_objects, const CategoryMix& mix, const WorldGeneratorOptions& options,
                      int reseeds) {
  std::optional<PlacementError> first;
  for (int n = n_objects; n >= 1 || n == n_objects; --n) {
    for (int attempt = 0; attempt <= reseeds; ++attempt) {
      const uint64_t s = attempt == 0 ? seed : redrawn_seed(seed, attempt);
      try {
        World world = generate_world(s, n, mix, options);
        return {std::move(world), first ? note_of(seed, n_objects, *first, s, n) : ""};
      } catch (const PlacementError& e) {
        if (!first) first = e;
      }
    }
  }
  throw PlacementError("draw_world(seed " + std::to_string(seed) + "): not even one object could be placed with " +
                           std::to_string(reseeds + 1) + " seeds; first: " + first->what(),
                       first->object_id, first->category);
}

}  // namespace gpipm::sim
