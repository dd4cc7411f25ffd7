// Time of SceneModel::integrate for one 640x480 view of gpipm_sim's default world (default camera, noise on):
// the first view (empty map, every voxel new) and later views (the map already holds the scene), against the
// requirement of well under 100 ms. Not part of the test run.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "../test/sim_views.hpp"
#include "gpipm_scene/scene_model.hpp"
#include "gpipm_sim/world_generator.hpp"

using namespace gpipm;

int main() {
  const sim::World world = sim::generate_world(5, 8);
  sim::RgbdCamera camera;
  std::vector<double> first, later, map_part;
  std::size_t points = 0, free_cells = 0, occupied_cells = 0;
  for (int run = 0; run < 5; ++run) {
    scene::SceneModel model;
    for (int view = 0; view < 6; ++view) {
      // Alternate between two poses so the later views are not identical.
      camera.set_pose(sim::default_camera_pose(world.table, 0.9, 50.0, view % 2 ? 20.0 : 0.0));
      const auto observed = scene::sim_views::observe(world, camera);
      const scene::IntegrationResult r = model.integrate(observed.observation);
      (view == 0 ? first : later).push_back(r.milliseconds);
      map_part.push_back(r.map_milliseconds);
      points = observed.observation.points.size();
      free_cells = r.free_cells;
      occupied_cells = r.occupied_cells;
    }
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("integrate, one 640x480 view (%zu finite points, %zu free + %zu occupied voxels at 1 cm):\n", points,
              free_cells, occupied_cells);
  std::printf("  first view  median %.1f ms   (requirement: well under 100 ms)\n", median(first));
  std::printf("  later views median %.1f ms   (requirement: well under 100 ms)\n", median(later));
  std::printf("  octree insert share median %.1f ms\n", median(map_part));
  return 0;
}
