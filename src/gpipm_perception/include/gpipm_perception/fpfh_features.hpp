#pragma once
// Chapter 5.3.2, low level: surface normals and a 33-bin Fast Point Feature Histogram for every point of an object.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <vector>

#include "gpipm_perception/table_segmenter.hpp"

namespace gpipm::perception {

struct FpfhParameters {
  float normal_radius = 0.01f;   // metres
  float feature_radius = 0.025f; // metres, must exceed normal_radius
  // Normals are estimated on every point of the scene given; features on one point per cell of this grid (the
  // object's points first), so that an FPFH neighbourhood holds ~40 points instead of ~100 on a 5 mm voxel
  // cloud: about 4x less work for a histogram of the same surface. 0 = a feature for every point.
  float feature_spacing = 0.0075f;
  int threads = 2;               // OpenMP threads for normals and features (0 = all cores)

  // Throws std::invalid_argument naming the parameter and its value.
  void validate() const;
};

constexpr int kFpfhBins = 33;

class FpfhFeatures {
 public:
  explicit FpfhFeatures(FpfhParameters parameters);

  // One row per object point kept by feature_spacing that has a normal (points with too few neighbours within
  // normal_radius have none and are left out), kFpfhBins columns, all finite. `scene` is the search surface (the
  // downsampled workspace), `object` indexes into it; normals point towards the sensor at the origin.
  // Empty object -> 0 x 33.
  Eigen::MatrixXf compute(const pcl::PointCloud<pcl::PointXYZRGBA>& scene, const pcl::Indices& object) const;

  // compute() for every object of a segmentation, on its downsampled cloud (voxel_indices).
  std::vector<Eigen::MatrixXf> compute(const TableSegmentation& segmentation) const;

  const FpfhParameters& parameters() const { return parameters_; }

 private:
  FpfhParameters parameters_;
};

}  // namespace gpipm::perception
