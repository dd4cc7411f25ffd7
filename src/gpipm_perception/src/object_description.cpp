#include "gpipm_perception/object_description.hpp"

#include <pcl/filters/voxel_grid.h>

#include <chrono>
#include <numeric>

namespace gpipm::perception {

using Clock = std::chrono::steady_clock;

Eigen::MatrixXf object_fpfh(const pcl::PointCloud<pcl::PointXYZRGBA>& points, float voxel_size,
                            const FpfhFeatures& features) {
  if (points.empty()) return Eigen::MatrixXf(0, kFpfhBins);
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr input(new pcl::PointCloud<pcl::PointXYZRGBA>(points));
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  if (voxel_size > 0) {
    pcl::VoxelGrid<pcl::PointXYZRGBA> grid;
    grid.setInputCloud(input);
    grid.setLeafSize(voxel_size, voxel_size, voxel_size);
    grid.filter(cloud);
  } else {
    cloud = points;
  }
  pcl::Indices all(cloud.size());
  std::iota(all.begin(), all.end(), 0);
  return features.compute(cloud, all);
}

ObjectCode describe_object(const pcl::PointCloud<pcl::PointXYZRGBA>& points, float voxel_size,
                           const FpfhFeatures& features, const Codebook& codebook, Pooling pooling) {
  ObjectCode out;
  const auto t0 = Clock::now();
  const Eigen::MatrixXf fpfh = object_fpfh(points, voxel_size, features);
  const auto t1 = Clock::now();
  out.code = encode(codebook, fpfh, pooling);
  const auto t2 = Clock::now();
  out.fpfh_rows = static_cast<int>(fpfh.rows());
  out.fpfh_milliseconds = std::chrono::duration<double, std::milli>(t1 - t0).count();
  out.encode_milliseconds = std::chrono::duration<double, std::milli>(t2 - t1).count();
  return out;
}

}  // namespace gpipm::perception
