#pragma once
// A neighbour search over a hashed uniform grid, for the fixed-radius queries of clustering, normals and FPFH.
// On voxel-grid clouds it answers a radius query several times faster than PCL's FLANN kd-tree (whose per-call
// overhead dominates at a few dozen neighbours), and it plugs into PCL's estimators as their search method.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/search.h>

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace gpipm::perception {

class GridSearch : public pcl::search::Search<pcl::PointXYZRGBA> {
 public:
  using PointT = pcl::PointXYZRGBA;
  using Base = pcl::search::Search<PointT>;
  using Base::nearestKSearch;
  using Base::radiusSearch;

  // Queries are fastest for radii up to cell_size (27 cells visited). Results are unsorted, indices are into the
  // input cloud (also when the grid holds only some of its points).
  explicit GridSearch(float cell_size);

  void setInputCloud(const PointCloudConstPtr& cloud, const IndicesConstPtr& indices = IndicesConstPtr()) override;

  int nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override;

  int radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances,
                   unsigned int max_nn = 0) const override;

 private:
  struct Range {
    uint32_t begin, end;  // into order_ / positions_
  };
  struct KeyHash {
    size_t operator()(uint64_t k) const { return static_cast<size_t>((k ^ (k >> 29)) * 0xbf58476d1ce4e5b9ull); }
  };
  Eigen::Vector3i cell_of(const Eigen::Vector3f& p) const;
  static uint64_t key_of(const Eigen::Vector3i& c);

  float cell_size_;
  float inverse_cell_;
  std::unordered_map<uint64_t, Range, KeyHash> cells_;
  std::vector<pcl::index_t> order_;          // cloud indices grouped by cell
  std::vector<Eigen::Vector3f> positions_;   // their coordinates, same order (contiguous distance checks)
  Eigen::Vector3i lowest_ = Eigen::Vector3i::Zero(), highest_ = Eigen::Vector3i::Zero();
};

}  // namespace gpipm::perception
