#pragma once
// Chapter 5.3.2 for one object given only its own points (what the ObjectDescriber component receives): voxel
// grid, normals and FPFH on the object itself, then the bag-of-words code. The segmenter's scene is not needed.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include "gpipm_perception/bag_of_words.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/fpfh_features.hpp"
#include "gpipm_perception/table_segmenter.hpp"

namespace gpipm::perception {

// FPFH rows (N x 33) of `points` after a voxel grid of `voxel_size` (0 = none). Empty cloud -> 0 x 33.
Eigen::MatrixXf object_fpfh(const pcl::PointCloud<pcl::PointXYZRGBA>& points, float voxel_size,
                            const FpfhFeatures& features);

struct ObjectCode {
  Eigen::VectorXf code;  // codebook.words() long, unit norm (zero when the object had no usable points)
  int fpfh_rows = 0;
  double fpfh_milliseconds = 0;
  double encode_milliseconds = 0;
};
ObjectCode describe_object(const pcl::PointCloud<pcl::PointXYZRGBA>& points, float voxel_size,
                           const FpfhFeatures& features, const Codebook& codebook, Pooling pooling);

}  // namespace gpipm::perception
