#pragma once
// Chapter 5.3.1: the table plane and the objects standing on it, from one point cloud, with PCL's stages:
// NaN removal, workspace crop, voxel grid, RANSAC plane, convex hull, polygonal prism, Euclidean clustering,
// then (beyond the thesis, optional) a split of each cluster into locally convex parts (supervoxels + LCCP) so that
// stacked and touching objects come apart.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <string>
#include <vector>

#include "gpipm_perception/oriented_box.hpp"
#include "gpipm_perception/segmentation_parameters.hpp"

namespace gpipm::perception {

enum class SegmentationStatus { ok, empty_input, no_points_in_workspace, no_plane, no_objects };
const char* to_string(SegmentationStatus status);

struct StageTime {
  std::string name;
  double milliseconds = 0;
};

struct SegmentedObject {
  pcl::Indices indices;        // every point of the object, indices into the input cloud
  pcl::Indices voxel_indices;  // the same object in TableSegmentation::downsampled
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();  // of the input points
  OrientedBox box;
  float height_above_table = 0;  // top of the box over the plane, metres
};

struct TableSegmentation {
  SegmentationStatus status = SegmentationStatus::empty_input;
  std::string message;
  // n.p + d = 0 with unit n pointing to the sensor side (objects have positive distance). Zero without a plane.
  Eigen::Vector4f plane = Eigen::Vector4f::Zero();
  pcl::Indices table_indices;  // input points within plane_distance of the plane inside the workspace
  pcl::PointCloud<pcl::PointXYZ> hull;  // convex polygon of the table, on the plane
  std::vector<SegmentedObject> objects;  // nearest to the sensor first
  // The workspace points after the voxel grid (a copy of them when it is off): the search surface for description.
  // On the image path the grid is of every second pixel of every second row (it serves the table's RANSAC).
  pcl::PointCloud<pcl::PointXYZRGBA>::Ptr downsampled;
  std::vector<StageTime> stage_times;

  bool has_plane() const { return plane.head<3>().squaredNorm() > 0; }
  double total_milliseconds() const;
};

class TableSegmenter {
 public:
  // Throws std::invalid_argument (from SegmentationParameters::validate) for parameters out of range.
  explicit TableSegmenter(SegmentationParameters parameters);

  // Throws CloudError when the cloud's size is not width*height, std::invalid_argument when voxel_size is too
  // fine for the extent of the workspace points (more than 2^31 voxels); every other outcome is a status.
  TableSegmentation segment(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud) const;

  const SegmentationParameters& parameters() const { return parameters_; }

 private:
  SegmentationParameters parameters_;
};

}  // namespace gpipm::perception
