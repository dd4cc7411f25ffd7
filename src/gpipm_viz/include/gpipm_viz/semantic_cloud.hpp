#pragma once
// A cloud coloured by what the robot thinks each object is, and its PCD file.
#include <Eigen/Core>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

namespace gpipm::viz {

// One recognised object of a cloud: its points (indices into that cloud), predicted category and confidence
// in [0, 1], and its centroid in the cloud's frame (where its label is drawn).
struct LabelledObject {
  std::vector<int> indices;
  std::string category;
  double confidence = 0;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
};

// True when the object is drawn in uncertain_colour(): confidence below the threshold, or not a number.
bool is_uncertain(const LabelledObject& object, double uncertain_below);

// A copy of `cloud` (same width, height, header, NaN points) in which every object's points have its category
// colour, or uncertain_colour() when its confidence is below `uncertain_below`, and every other point is a grey
// at 40% of its own brightness. Where objects share a point, the later object wins. Alpha is kept.
// Throws std::out_of_range naming the object (number and category) and the index when an index is outside the
// cloud, and std::invalid_argument when `uncertain_below` is not a number.
pcl::PointCloud<pcl::PointXYZRGBA> colour_by_category(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                                      const std::vector<LabelledObject>& objects,
                                                      double uncertain_below = 0.0);

// Binary PCD (fields x y z rgba). Throws std::runtime_error naming the path when it cannot be written.
void write_semantic_pcd(const std::string& path, const pcl::PointCloud<pcl::PointXYZRGBA>& coloured);

}  // namespace gpipm::viz
