#include "gpipm_perception/grid_search.hpp"

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gpipm::perception {

GridSearch::GridSearch(float cell_size)
    : Base("GridSearch", false), cell_size_(cell_size), inverse_cell_(1.0f / cell_size) {
  if (!(cell_size > 0) || !std::isfinite(cell_size))
    throw std::invalid_argument("GridSearch cell_size = " + std::to_string(cell_size) + ": must be > 0");
}

Eigen::Vector3i GridSearch::cell_of(const Eigen::Vector3f& p) const {
  return (p * inverse_cell_).array().floor().cast<int>();
}

uint64_t GridSearch::key_of(const Eigen::Vector3i& c) {
  // 21 bits per axis: +-1e6 cells, 10 km at 1 cm.
  const auto bits = [](int v) { return static_cast<uint64_t>(v + (1 << 20)) & ((uint64_t{1} << 21) - 1); };
  return bits(c.x()) | (bits(c.y()) << 21) | (bits(c.z()) << 42);
}

void GridSearch::setInputCloud(const PointCloudConstPtr& cloud, const IndicesConstPtr& indices) {
  input_ = cloud;
  indices_ = indices;
  cells_.clear();
  order_.clear();
  positions_.clear();
  if (!cloud) return;
  std::vector<std::pair<uint64_t, pcl::index_t>> keyed;
  keyed.reserve(indices ? indices->size() : cloud->size());
  lowest_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::max());
  highest_ = Eigen::Vector3i::Constant(std::numeric_limits<int>::min());
  const auto add = [&](pcl::index_t i) {
    const PointT& p = (*cloud)[i];
    if (!pcl::isFinite(p)) return;
    const Eigen::Vector3i c = cell_of(p.getVector3fMap());
    lowest_ = lowest_.cwiseMin(c);
    highest_ = highest_.cwiseMax(c);
    keyed.emplace_back(key_of(c), i);
  };
  if (indices)
    for (const auto i : *indices) add(i);
  else
    for (size_t i = 0; i < cloud->size(); ++i) add(static_cast<pcl::index_t>(i));
  std::sort(keyed.begin(), keyed.end());
  order_.reserve(keyed.size());
  positions_.reserve(keyed.size());
  cells_.reserve(keyed.size() / 2 + 1);
  for (size_t k = 0; k < keyed.size();) {
    size_t e = k;
    while (e < keyed.size() && keyed[e].first == keyed[k].first) {
      order_.push_back(keyed[e].second);
      positions_.push_back((*cloud)[keyed[e].second].getVector3fMap());
      ++e;
    }
    cells_.emplace(keyed[k].first, Range{static_cast<uint32_t>(k), static_cast<uint32_t>(e)});
    k = e;
  }
}

int GridSearch::radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices,
                             std::vector<float>& k_sqr_distances, unsigned int max_nn) const {
  k_indices.clear();
  k_sqr_distances.clear();
  if (order_.empty() || !pcl::isFinite(point)) return 0;
  const Eigen::Vector3f q = point.getVector3fMap();
  const float r2 = static_cast<float>(radius * radius);
  const Eigen::Vector3i lo = cell_of(q - Eigen::Vector3f::Constant(static_cast<float>(radius))).cwiseMax(lowest_);
  const Eigen::Vector3i hi = cell_of(q + Eigen::Vector3f::Constant(static_cast<float>(radius))).cwiseMin(highest_);
  for (int x = lo.x(); x <= hi.x(); ++x)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int z = lo.z(); z <= hi.z(); ++z) {
        const auto it = cells_.find(key_of(Eigen::Vector3i(x, y, z)));
        if (it == cells_.end()) continue;
        for (uint32_t j = it->second.begin; j < it->second.end; ++j) {
          const float d2 = (positions_[j] - q).squaredNorm();
          if (d2 > r2) continue;
          k_indices.push_back(order_[j]);
          k_sqr_distances.push_back(d2);
          if (max_nn > 0 && k_indices.size() >= max_nn) return static_cast<int>(k_indices.size());
        }
      }
  return static_cast<int>(k_indices.size());
}

int GridSearch::nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                               std::vector<float>& k_sqr_distances) const {
  k_indices.clear();
  k_sqr_distances.clear();
  if (k <= 0 || order_.empty() || !pcl::isFinite(point)) return 0;
  // Grow the searched radius until k points lie within it (then no point outside can be nearer).
  const Eigen::Vector3f q = point.getVector3fMap();
  const Eigen::Vector3f box_lo = lowest_.cast<float>() * cell_size_;
  const Eigen::Vector3f box_hi = (highest_.cast<float>().array() + 1).matrix() * cell_size_;
  const float farthest = (q - box_lo).cwiseAbs().cwiseMax((q - box_hi).cwiseAbs()).norm();
  pcl::Indices found;
  std::vector<float> d2;
  for (float r = cell_size_;; r *= 2) {
    radiusSearch(point, r, found, d2);
    if (static_cast<int>(found.size()) >= k || r >= farthest) break;
  }
  std::vector<size_t> rank(found.size());
  std::iota(rank.begin(), rank.end(), size_t{0});
  const size_t n = std::min(found.size(), static_cast<size_t>(k));
  std::partial_sort(rank.begin(), rank.begin() + static_cast<std::ptrdiff_t>(n), rank.end(),
                    [&](size_t a, size_t b) { return d2[a] < d2[b] || (d2[a] == d2[b] && found[a] < found[b]); });
  for (size_t i = 0; i < n; ++i) {
    k_indices.push_back(found[rank[i]]);
    k_sqr_distances.push_back(d2[rank[i]]);
  }
  return static_cast<int>(n);
}

}  // namespace gpipm::perception
