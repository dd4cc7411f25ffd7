#pragma once
// A segmented view as the scene model takes it: the cloud's finite points moved into the world frame, the
// sensor's position, and each segmented object's points (by index) with its class probabilities. Shared by the
// DDS-free session and the SceneModel component, so both feed the model the same way.
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "gpipm_scene/observation.hpp"

namespace gpipm::sorting {

struct ObjectEvidence {
  pcl::Indices indices;           // into the cloud
  Eigen::VectorXd probabilities;  // one per class
};

// Objects with no finite point are left out; `kept`, when given, receives for each object of the observation the
// index of the evidence it came from. Throws std::invalid_argument for an index outside the cloud.
scene::Observation make_observation(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                    const Eigen::Isometry3d& world_T_sensor,
                                    const std::vector<ObjectEvidence>& objects,
                                    std::vector<std::size_t>* kept = nullptr);

}  // namespace gpipm::sorting
