// Render time of the virtual RGB-D camera: 10 YCB objects of ~16k faces at 640x480, noise off and on, beside
// the requirement (50 ms per frame). There is no peer figure: Open3D 0.16.1's RaycastingScene (Debian 12) returns
// no hit on this machine even for a unit box, and its offscreen renderer needs a GPU.
//   render_bench [YCB_DIR]   (default: $GPIPM_DATA/models/ycb)
#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "gpipm_sim/mesh_builders.hpp"
#include "gpipm_sim/rgbd_camera.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sim/ycb_catalog.hpp"

using namespace gpipm::sim;

namespace {

World ycb_world(const std::string& directory) {
  WorldGeneratorOptions options;
  options.ycb_share = 1.0;
  options.ycb_directory = directory;
  options.close_fraction = 0.4;
  options.placement_half_size = {0.35, 0.25};
  // Categories that the YCB table has, so that every object is a scanned mesh of ~16k faces.
  const CategoryMix mix{{"can", 1}, {"box", 1}, {"bottle", 1}, {"mug", 1}, {"cup", 1}, {"bowl", 1}, {"fruit", 1},
                        {"banana", 1}, {"ball", 1}};
  return generate_world(7, 10, mix, options);
}

// Without the data folder: spheres of 16k faces each, on a grid.
World sphere_world() {
  World world;
  for (int k = 0; k < 10; ++k) {
    WorldObject o;
    o.id = k + 1;
    o.model.category = "ball";
    auto mesh = std::make_shared<TriangleMesh>(make_sphere(0.04, 128, 64, {0, 0, 0.04}));
    o.mesh = mesh;
    o.hull = mesh;
    o.pose.translation() = Eigen::Vector3d(-0.4 + 0.2 * (k % 5), -0.1 + 0.2 * (k / 5), world.table.height);
    world.objects.push_back(o);
  }
  return world;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const char* data = std::getenv("GPIPM_DATA");
  const std::string directory = argc > 1 ? argv[1] : ycb_directory(data ? data : "../shared/data");
  const bool have_ycb = std::filesystem::exists(std::filesystem::path(directory) / "categories.csv");
  World world = have_ycb ? ycb_world(directory) : sphere_world();
  prepare(world);
  std::size_t faces = 0;
  for (const auto& o : world.objects) faces += o.mesh->faces.size();
  std::printf("world: %zu objects, %zu faces (%s)\n", world.objects.size(), faces,
              have_ycb ? "YCB meshes" : "spheres, no YCB data found");
  for (const bool noise : {false, true}) {
    DepthNoiseOptions options;
    options.enabled = noise;
    RgbdCamera camera({}, default_camera_pose(world.table), options, 1);
    camera.render(world);  // warm-up
    std::vector<double> ms;
    for (int i = 0; i < 20; ++i) ms.push_back(camera.render(world).render_milliseconds);
    std::printf("render 640x480, noise %-3s: median %6.2f ms, max %6.2f ms per frame   (requirement: < 50 ms)\n",
                noise ? "on" : "off", median(ms), *std::max_element(ms.begin(), ms.end()));
  }
  return 0;
}
