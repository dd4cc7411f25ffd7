#pragma once
// The convexity split after Euclidean clustering: a cluster's points as supervoxels, joined into locally convex
// connected patches (PCL's LCCP), so stacked and touching objects, which one Euclidean cluster holds, come apart.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

#include "gpipm_perception/segmentation_parameters.hpp"

namespace gpipm::perception {

// The patches of `points` (indices into `cloud`) as indices into `cloud`. Patches with less than
// min_segment_fraction of the points, and points no supervoxel took, stay with the largest patch; the largest
// patch comes last. Empty when the cluster does not split (fewer than two supervoxels).
std::vector<pcl::Indices> split_by_convexity(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                             const pcl::Indices& points, const SegmentationParameters& parameters);

}  // namespace gpipm::perception
