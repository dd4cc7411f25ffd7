#pragma once
// Test helper: renders a gpipm_sim world and turns the frame into a scene-model Observation, segmented by the
// ground-truth object id of each pixel (so the scene-model tests do not depend on the perception library).
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "gpipm_scene/observation.hpp"
#include "gpipm_sim/rgbd_camera.hpp"
#include "gpipm_sim/world.hpp"

namespace gpipm::scene::sim_views {

// Class probabilities the "classifier" reports for a world object.
using Classifier = std::function<std::vector<double>(const sim::WorldObject&)>;

inline std::vector<double> sixty_forty(const sim::WorldObject&) { return {0.6, 0.4}; }

struct SimView {
  Observation observation;
  std::map<int, std::size_t> object_of_id;  // world object id -> index in observation.objects
  sim::RgbdFrame frame;
};

// Pixels without depth are dropped; objects with fewer than min_pixels points are not reported as segments
// (as a real segmentation would drop them).
inline SimView observe(const sim::World& world, sim::RgbdCamera& camera, const Classifier& classify = sixty_forty,
                       std::size_t min_pixels = 50) {
  SimView view;
  view.frame = camera.render(world);
  const Eigen::Isometry3f world_T_camera = view.frame.world_T_camera.cast<float>();
  std::map<int, std::vector<std::size_t>> indices_of_id;
  const sim::OrganizedCloud& cloud = view.frame.cloud;
  view.observation.points.reserve(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const sim::CloudPoint& p = cloud.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const int id = view.frame.object_id[i];
    if (id >= 1) indices_of_id[id].push_back(view.observation.points.size());
    view.observation.points.push_back(world_T_camera * Eigen::Vector3f(p.x, p.y, p.z));
  }
  view.observation.sensor_origin = view.frame.world_T_camera.translation();
  for (auto& [id, indices] : indices_of_id) {
    if (indices.size() < min_pixels) continue;
    const sim::WorldObject* object = world.find(id);
    std::vector<double> p = classify(*object);
    const double confidence = *std::max_element(p.begin(), p.end());
    view.object_of_id[id] = view.observation.objects.size();
    view.observation.objects.push_back(
        describe_segment(view.observation.points, std::move(indices), std::move(p), confidence));
  }
  return view;
}

}  // namespace gpipm::scene::sim_views
