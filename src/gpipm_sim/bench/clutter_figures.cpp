// How cluttered each world preset is over evaluation-like worlds (the camera at 0.9 m, 50 degrees, azimuth 0; 4-10
// objects, world w from seed * 7919 + w as `gpipm sort evaluate` draws them):
//   gpipm_sim_clutter_figures [worlds=50] [seed=99] [ycb_directory=$GPIPM_DATA/models/ycb] [presets...]
// Per preset: the share of objects with a neighbour within 1 cm, less than whole in the image, less than 90 %
// unoccluded, and less than 90 % visible either way; and how many worlds draw_world had to draw again.
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "gpipm_sim/world_clutter.hpp"
#include "gpipm_sim/world_draw.hpp"
#include "gpipm_sim/world_presets.hpp"
#include "gpipm_sim/ycb_catalog.hpp"

using namespace gpipm::sim;

namespace {

struct Figures {
  int objects = 0, touching = 0, partly_in_view = 0, occluded = 0, hidden = 0, redrawn = 0;
};

void count(const std::vector<ObjectClutter>& clutter, Figures& f) {
  for (const auto& c : clutter) {
    ++f.objects;
    f.touching += c.nearest_gap < 0.01;
    f.partly_in_view += c.in_view < 1.0;
    f.occluded += c.unoccluded < 0.9;
    f.hidden += c.in_view * c.unoccluded < 0.9;
  }
}

Figures measure(const std::string& preset, int worlds, uint64_t seed, const std::string& ycb) {
  const CameraView view = default_camera_view(Table{}, 0.9, 50, 0);
  const WorldGeneratorOptions options = world_preset(preset, ycb, view);
  std::printf("%s: %s\n", preset.c_str(), describe_world_options(options).c_str());
  std::mt19937_64 rng(seed);
  Figures f;
  for (int w = 0; w < worlds; ++w) {
    const int n = std::uniform_int_distribution<int>(4, 10)(rng);
    const DrawnWorld drawn = draw_world(seed * 7919 + static_cast<uint64_t>(w), n, {}, options);
    if (!drawn.note.empty()) {
      ++f.redrawn;
      std::printf("  world %d: %s\n", w, drawn.note.c_str());
    }
    count(world_clutter(drawn.world, view), f);
  }
  return f;
}

double percent(int part, int whole) { return whole ? 100.0 * part / whole : 0.0; }

}  // namespace

int main(int argc, char** argv) {
  try {
    const int worlds = argc > 1 ? std::atoi(argv[1]) : 50;
    const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 99;
    const std::string ycb = argc > 3 ? argv[3] : ycb_directory();
    std::vector<std::string> presets(argv + std::min(argc, 4), argv + argc);
    if (presets.empty()) presets = world_preset_names();
    std::printf("%d worlds of 4-10 objects from seed %llu\n", worlds, static_cast<unsigned long long>(seed));
    for (const auto& p : presets) {
      const Figures f = measure(p, worlds, seed, ycb);
      std::printf("  %d objects: %.1f %% with a neighbour within 1 cm, %.1f %% not wholly in the image, %.1f %% less "
                  "than 90 %% unoccluded, %.1f %% less than 90 %% visible; %d worlds drawn again\n",
                  f.objects, percent(f.touching, f.objects), percent(f.partly_in_view, f.objects),
                  percent(f.occluded, f.objects), percent(f.hidden, f.objects), f.redrawn);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gpipm_sim_clutter_figures: %s\n", e.what());
    return 1;
  }
  return 0;
}
