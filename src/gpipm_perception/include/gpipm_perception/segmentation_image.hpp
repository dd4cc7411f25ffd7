#pragma once
// A picture of a segmentation for people: the scene dimmed, the table shaded, each object in its own colour
// with its index and box size written beside it.
#include <opencv2/core.hpp>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

#include "gpipm_perception/segmentation_score.hpp"
#include "gpipm_perception/table_segmenter.hpp"

namespace gpipm::perception {

// Organized cloud: one pixel per point, NaN pixels black. Unorganized cloud: a top-down orthographic view
// (along the table normal when there is a plane, else along the camera's y axis), 640 pixels wide.
// `segmentation` must come from segmenting this cloud (its indices are into it). BGR, 8 bits.
cv::Mat render_segmentation(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const TableSegmentation& segmentation);

// The segmentation beside its ground truth (organized clouds): each segment filled in its own colour, red when it
// found no object and hatched when it covers two or more; each ground-truth object outlined, white when found,
// red when missed, with a second-colour outline when split between segments. `score` must come from scoring
// `segmentation`'s objects, in order, against the labels of this cloud. A title line gives the figures.
cv::Mat render_segmentation_against_truth(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                          const TableSegmentation& segmentation, const std::vector<uint32_t>& labels,
                                          const SegmentationScore& score, const std::string& title);

}  // namespace gpipm::perception
