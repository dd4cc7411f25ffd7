#pragma once
// A TableSegmentation as the SegmentedObjects message the TableSegmenter component publishes: plane, hull, and
// for each object its indices into the input cloud, its points as a cloud, centroid, oriented box and height.
#include <gpipm_interfaces/msg/segmented_objects.hpp>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "gpipm_perception/table_segmenter.hpp"

namespace gpipm::perception {

// `cloud` is the segmented input (its points are copied into each object); `header` that of the input message.
// Object ids are 1, 2, ... in the segmentation's order (nearest first). Timings are the segmentation's stages.
gpipm_interfaces::msg::SegmentedObjects to_message(const TableSegmentation& segmentation,
                                                  const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                                  const std_msgs::msg::Header& header);

}  // namespace gpipm::perception
