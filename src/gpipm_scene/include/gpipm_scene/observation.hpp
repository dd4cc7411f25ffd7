#pragma once
// What the scene model is told after one look at the table: the cloud in the world frame, where the sensor was,
// and the objects the segmentation found in this cloud, each with its class probabilities.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <vector>

namespace gpipm::scene {

// A box with its own axes: centre and size in the world frame, orientation = world_R_box.
struct OrientedBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // full edge lengths along the box axes (metres)
};

struct SegmentedObject {
  // The object's points: indices into Observation::points, or (when `point_indices` is empty) its own points in
  // the world frame. Exactly one of the two is non-empty.
  std::vector<std::size_t> point_indices;
  std::vector<Eigen::Vector3f> points;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  OrientedBox box;
  std::vector<double> class_probabilities;  // size K, each in [0, 1], summing to 1
  double confidence = 0;                   // the classifier's confidence in its top class, [0, 1]
};

struct Observation {
  std::vector<Eigen::Vector3f> points;  // world frame, all finite (drop NaN pixels before)
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();  // world frame
  std::vector<SegmentedObject> objects;
};

// Centroid and an axis-aligned box (orientation identity) of the given points of `cloud`, e.g. to fill a
// SegmentedObject from a segmentation's indices. Throws std::invalid_argument for no points or an index outside
// the cloud.
SegmentedObject describe_segment(const std::vector<Eigen::Vector3f>& cloud, std::vector<std::size_t> indices,
                                 std::vector<double> class_probabilities, double confidence);

// Checks everything integrate() relies on; throws std::invalid_argument naming the offending element and value
// (first non-finite point by index, object index and probability vector size against K, ...). `class_count` 0
// accepts any K as long as every object has the same one.
void validate_observation(const Observation& observation, int class_count, double probability_sum_tolerance);

}  // namespace gpipm::scene
