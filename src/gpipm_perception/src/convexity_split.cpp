#include "gpipm_perception/convexity_split.hpp"

#include <pcl/common/io.h>
#include <pcl/segmentation/lccp_segmentation.h>
#include <pcl/segmentation/supervoxel_clustering.h>

#include <map>

namespace gpipm::perception {

using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

std::vector<pcl::Indices> split_by_convexity(const Cloud& cloud, const pcl::Indices& points,
                                             const SegmentationParameters& P) {
  auto subset = pcl::make_shared<Cloud>();
  pcl::copyPointCloud(cloud, points, *subset);
  pcl::SupervoxelClustering<pcl::PointXYZRGBA> supervoxels(P.supervoxel_resolution, P.supervoxel_seed_resolution);
  supervoxels.setUseSingleCameraTransform(false);
  supervoxels.setInputCloud(subset);
  supervoxels.setColorImportance(0);  // geometry only: texture would cut printed boxes apart
  supervoxels.setSpatialImportance(1);
  supervoxels.setNormalImportance(4);
  std::map<uint32_t, pcl::Supervoxel<pcl::PointXYZRGBA>::Ptr> patches;
  supervoxels.extract(patches);
  if (patches.size() < 2) return {};
  std::multimap<uint32_t, uint32_t> adjacency;
  supervoxels.getSupervoxelAdjacency(adjacency);
  pcl::LCCPSegmentation<pcl::PointXYZRGBA> lccp;
  lccp.setConcavityToleranceThreshold(P.concavity_tolerance_degrees);
  lccp.setSanityCheck(true);
  lccp.setSmoothnessCheck(true, P.supervoxel_resolution, P.supervoxel_seed_resolution, 0.1f);
  lccp.setKFactor(0);
  lccp.setMinSegmentSize(static_cast<uint32_t>(P.min_segment_supervoxels));
  lccp.setInputSupervoxels(patches, adjacency);
  lccp.segment();
  const pcl::PointCloud<pcl::PointXYZL>::Ptr labelled = supervoxels.getLabeledCloud();
  lccp.relabelCloud(*labelled);
  std::map<uint32_t, pcl::Indices> by_label;  // label 0: points no supervoxel took
  for (size_t k = 0; k < labelled->size() && k < points.size(); ++k) by_label[(*labelled)[k].label].push_back(points[k]);
  uint32_t largest = 0;
  size_t largest_size = 0;
  for (const auto& [label, indices] : by_label)
    if (label != 0 && indices.size() > largest_size) largest = label, largest_size = indices.size();
  if (largest == 0) return {};
  // Small patches and unassigned points stay with the largest patch.
  const double min_points = P.min_segment_fraction * static_cast<double>(points.size());
  std::vector<pcl::Indices> out;
  pcl::Indices main_part;
  for (auto& [label, indices] : by_label) {
    if (label == largest || label == 0 || static_cast<double>(indices.size()) < min_points)
      main_part.insert(main_part.end(), indices.begin(), indices.end());
    else
      out.push_back(std::move(indices));
  }
  out.push_back(std::move(main_part));
  return out;
}

}  // namespace gpipm::perception
