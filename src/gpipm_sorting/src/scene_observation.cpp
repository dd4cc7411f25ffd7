#include "gpipm_sorting/scene_observation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gpipm::sorting {

scene::Observation make_observation(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                    const Eigen::Isometry3d& world_T_sensor,
                                    const std::vector<ObjectEvidence>& objects, std::vector<std::size_t>* kept) {
  scene::Observation o;
  if (kept) kept->clear();
  o.sensor_origin = world_T_sensor.translation();
  const Eigen::Isometry3f T = world_T_sensor.cast<float>();
  std::vector<long> world_index(cloud.size(), -1);
  o.points.reserve(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    world_index[i] = static_cast<long>(o.points.size());
    o.points.push_back(T * p.getVector3fMap());
  }
  for (std::size_t k = 0; k < objects.size(); ++k) {
    std::vector<std::size_t> indices;
    indices.reserve(objects[k].indices.size());
    for (int i : objects[k].indices) {
      if (i < 0 || static_cast<std::size_t>(i) >= cloud.size())
        throw std::invalid_argument("object " + std::to_string(k) + ": point index " + std::to_string(i) +
                                    " is outside the cloud of " + std::to_string(cloud.size()) + " points");
      if (world_index[static_cast<std::size_t>(i)] >= 0)
        indices.push_back(static_cast<std::size_t>(world_index[static_cast<std::size_t>(i)]));
    }
    if (indices.empty()) continue;
    if (kept) kept->push_back(k);
    const Eigen::VectorXd& p = objects[k].probabilities;
    o.objects.push_back(scene::describe_segment(o.points, std::move(indices),
                                                std::vector<double>(p.data(), p.data() + p.size()), p.maxCoeff()));
  }
  return o;
}

}  // namespace gpipm::sorting
