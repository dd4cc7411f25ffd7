#include "gpipm_scene/occupancy_map.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace gpipm::scene {

namespace {

// Cells of the per-view grid at most (1 byte each): 1.5 x 1 x 0.5 m at 1 cm is 0.75 M.
constexpr std::size_t kMaxWorkspaceCells = std::size_t(1) << 27;

// Parameter range [t0, t1] within [0, 1] of the segment from + t (to - from) inside the box; false if none.
bool clip_segment(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double& t0,
                  double& t1) {
  t0 = 0, t1 = 1;
  const Eigen::Vector3d d = to - from;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (from[a] < box.min()[a] || from[a] > box.max()[a]) return false;
      continue;
    }
    double near = (box.min()[a] - from[a]) / d[a], far = (box.max()[a] - from[a]) / d[a];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

octomap::point3d to_point3d(const Eigen::Vector3d& p) {
  return octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
}

}  // namespace

OccupancyMap::OccupancyMap(const SceneParameters& parameters)
    : parameters_((parameters.validate(), parameters)), tree_(parameters.resolution) {
  tree_.setProbHit(parameters.probability_hit);
  tree_.setProbMiss(parameters.probability_miss);
  tree_.setClampingThresMin(parameters.clamping_min);
  tree_.setClampingThresMax(parameters.clamping_max);
  octomap::OcTreeKey min_key, max_key;
  if (!tree_.coordToKeyChecked(to_point3d(parameters.workspace.min()), min_key) ||
      !tree_.coordToKeyChecked(to_point3d(parameters.workspace.max()), max_key)) {
    throw std::invalid_argument("SceneParameters.workspace does not fit an octree of resolution " +
                                std::to_string(parameters.resolution) + " m (too far from the origin)");
  }
  std::array<int, 3> dims{};
  std::size_t cells = 1;
  for (int a = 0; a < 3; ++a) {
    dims[a] = static_cast<int>(max_key[a]) - static_cast<int>(min_key[a]) + 1;
    cells *= static_cast<std::size_t>(dims[a]);
  }
  if (cells > kMaxWorkspaceCells) {
    throw std::invalid_argument("SceneParameters.workspace has " + std::to_string(cells) + " voxels at resolution " +
                                std::to_string(parameters.resolution) + " m; at most " +
                                std::to_string(kMaxWorkspaceCells) + " are supported (shrink it or coarsen)");
  }
  evidence_.reset(min_key, dims);
  const double half = parameters.resolution / 2, hair = parameters.resolution * 1e-3;
  const octomap::point3d lo = tree_.keyToCoord(min_key), hi = tree_.keyToCoord(max_key);
  grid_corner_ = Eigen::Vector3d(lo.x(), lo.y(), lo.z()).array() - half;
  clip_box_ = Eigen::AlignedBox3d(Eigen::Vector3d(lo.x(), lo.y(), lo.z()).array() - half + hair,
                                  Eigen::Vector3d(hi.x(), hi.y(), hi.z()).array() + half - hair);
}

bool OccupancyMap::key_of(const Eigen::Vector3d& point, octomap::OcTreeKey& key) const {
  if (!tree_.coordToKeyChecked(to_point3d(point), key)) return false;
  return evidence_.contains(key);
}

Eigen::Vector3d OccupancyMap::centre_of(const octomap::OcTreeKey& key) const {
  const octomap::point3d c = tree_.keyToCoord(key);
  return {c.x(), c.y(), c.z()};
}

void OccupancyMap::cast_free(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  // The end voxel is not included (it is the hit, or marked by the caller).
  evidence_.mark_free_along((from - grid_corner_) / resolution(), (to - grid_corner_) / resolution());
}

const ViewEvidence& OccupancyMap::insert(const std::vector<Eigen::Vector3f>& points,
                                         const Eigen::Vector3d& sensor_origin) {
  evidence_.clear();
  hit_cells_.clear();
  const double max_range_squared = parameters_.max_range * parameters_.max_range;
  double t0 = 0, t1 = 0;
  octomap::OcTreeKey key;
  // Hits first, one per voxel; points outside the workspace only carve the part of their ray inside it, one ray
  // per voxel they leave it through.
  for (const Eigen::Vector3f& pf : points) {
    const Eigen::Vector3d p = pf.cast<double>();
    if ((p - sensor_origin).squaredNorm() > max_range_squared) continue;
    if (key_of(p, key)) {
      const std::size_t cell = evidence_.index(key);
      if (evidence_.mark_occupied(cell)) hit_cells_.push_back(cell);
      continue;
    }
    if (!clip_segment(clip_box_, sensor_origin, p, t0, t1)) continue;
    const Eigen::Vector3d exit = sensor_origin + t1 * (p - sensor_origin);
    if (!key_of(exit, key)) continue;
    const std::size_t exit_cell = evidence_.index(key);
    if (!evidence_.mark_exit(exit_cell)) continue;
    cast_free(sensor_origin + t0 * (p - sensor_origin), exit);
    evidence_.mark_free(exit_cell);
  }
  for (const std::size_t cell : hit_cells_) {
    const Eigen::Vector3d end = centre_of(evidence_.key(cell));
    if (!clip_segment(clip_box_, sensor_origin, end, t0, t1)) continue;
    cast_free(sensor_origin + t0 * (end - sensor_origin), end);
  }
  // Lazy updates (inner nodes once at the end), in grid order so that consecutive descents share their path.
  evidence_.for_each_observed([this](const octomap::OcTreeKey& key, CellEvidence evidence) {
    tree_.updateNode(key, evidence == CellEvidence::occupied, true);
  });
  tree_.updateInnerOccupancy();
  return evidence_;
}

void OccupancyMap::mark_segmented(const VoxelSet& voxels) {
  for (const octomap::OcTreeKey& key : voxels)
    if (evidence_.contains(key)) evidence_.mark_segmented(evidence_.index(key));
}

double OccupancyMap::free_share(const VoxelSet& voxels) const {
  if (voxels.empty()) return 0.0;
  std::size_t free = 0;
  for (const octomap::OcTreeKey& key : voxels) {
    const octomap::OcTreeNode* node = tree_.search(key);
    if (node && !tree_.isNodeOccupied(node)) ++free;
  }
  return static_cast<double>(free) / static_cast<double>(voxels.size());
}

void OccupancyMap::save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write the octree to '" + path + "': " + std::strerror(errno));
  if (!tree_.writeBinaryConst(out) || !out.flush()) {
    throw std::runtime_error("writing the octree to '" + path + "' failed (disk full or I/O error?)");
  }
}

}  // namespace gpipm::scene
