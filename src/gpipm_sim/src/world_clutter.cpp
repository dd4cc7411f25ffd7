#include "gpipm_sim/world_clutter.hpp"

#include <algorithm>
#include <limits>

#include "gpipm_sim/footprint.hpp"
#include "gpipm_sim/rgbd_camera.hpp"

namespace gpipm::sim {

namespace {

std::size_t pixels_of(const RgbdFrame& frame, int id) {
  return static_cast<std::size_t>(std::count(frame.object_id.begin(), frame.object_id.end(), id));
}

double nearest_gap(const World& world, std::size_t k) {
  double gap = std::numeric_limits<double>::infinity();
  const Polygon2 own = object_footprint(world.objects[k]);
  for (std::size_t j = 0; j < world.objects.size(); ++j) {
    if (j != k) gap = std::min(gap, polygon_gap(own, object_footprint(world.objects[j])));
  }
  return gap;
}

}  // namespace

std::vector<ObjectClutter> world_clutter(const World& world_in, const CameraView& view) {
  World world = world_in;
  prepare(world);
  RgbdCamera camera(view.intrinsics, view.world_T_camera);
  camera.noise().enabled = false;
  const RgbdFrame all = camera.render(world);
  std::vector<ObjectClutter> result;
  for (std::size_t k = 0; k < world.objects.size(); ++k) {
    const WorldObject& object = world.objects[k];
    World alone = world;
    alone.objects = {object};
    const std::size_t own = pixels_of(camera.render(alone), object.id);
    const double unoccluded = own == 0 ? 0.0 : double(pixels_of(all, object.id)) / double(own);
    result.push_back({object.id, nearest_gap(world, k), view.visible_fraction(object), unoccluded});
  }
  return result;
}

}  // namespace gpipm::sim
