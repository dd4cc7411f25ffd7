#include "gpipm_scene/view_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace gpipm::scene {

void ViewEvidence::reset(const octomap::OcTreeKey& min_key, const std::array<int, 3>& dims) {
  min_key_ = min_key;
  dims_ = dims;
  cells_.assign(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2], 0);
  free_ = occupied_ = 0;
}

void ViewEvidence::clear() {
  std::fill(cells_.begin(), cells_.end(), 0);
  free_ = occupied_ = 0;
}

octomap::OcTreeKey ViewEvidence::key(std::size_t index) const {
  const std::size_t nx = dims_[0], ny = dims_[1];
  const std::size_t x = index % nx, y = (index / nx) % ny, z = index / (nx * ny);
  return octomap::OcTreeKey(static_cast<octomap::key_type>(min_key_[0] + x),
                            static_cast<octomap::key_type>(min_key_[1] + y),
                            static_cast<octomap::key_type>(min_key_[2] + z));
}

bool ViewEvidence::mark_occupied(std::size_t index) {
  uint8_t& cell = cells_[index];
  const uint8_t state = cell & kStateMask;
  if (state == static_cast<uint8_t>(CellEvidence::occupied)) return false;
  if (state == static_cast<uint8_t>(CellEvidence::free)) --free_;
  cell = static_cast<uint8_t>((cell & ~kStateMask) | static_cast<uint8_t>(CellEvidence::occupied));
  ++occupied_;
  return true;
}

void ViewEvidence::mark_segmented(std::size_t index) {
  if ((cells_[index] & kStateMask) == static_cast<uint8_t>(CellEvidence::occupied)) cells_[index] |= kSegmentedFlag;
}

bool ViewEvidence::mark_exit(std::size_t index) {
  uint8_t& cell = cells_[index];
  if (cell & kExitFlag) return false;
  cell |= kExitFlag;
  return true;
}

void ViewEvidence::mark_free_along(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  // Amanatides & Woo: step into whichever neighbouring cell the segment enters next.
  const double infinity = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d d = to - from;
  int cell[3], end[3], step[3];
  double t_next[3], t_delta[3];
  const long stride[3] = {1, dims_[0], static_cast<long>(dims_[0]) * dims_[1]};
  long index = 0;
  int remaining = 0;
  for (int a = 0; a < 3; ++a) {
    cell[a] = std::clamp(static_cast<int>(std::floor(from[a])), 0, dims_[a] - 1);
    end[a] = std::clamp(static_cast<int>(std::floor(to[a])), 0, dims_[a] - 1);
    step[a] = end[a] > cell[a] ? 1 : (end[a] < cell[a] ? -1 : 0);
    if (step[a] == 0) {
      t_next[a] = t_delta[a] = infinity;
    } else {
      t_delta[a] = 1.0 / std::abs(d[a]);
      t_next[a] = (step[a] > 0 ? (cell[a] + 1 - from[a]) : (from[a] - cell[a])) * t_delta[a];
    }
    index += cell[a] * stride[a];
    remaining += std::abs(end[a] - cell[a]);
  }
  // One step per cell boundary crossed, each axis stopping at the end cell's coordinate: exactly the Manhattan
  // distance between the two cells, so rounding can reorder steps but never leave the segment's cell range.
  for (; remaining > 0; --remaining) {
    mark_free(static_cast<std::size_t>(index));
    const int a = t_next[0] < t_next[1] ? (t_next[0] < t_next[2] ? 0 : 2) : (t_next[1] < t_next[2] ? 1 : 2);
    if (t_next[a] == infinity) break;
    cell[a] += step[a];
    index += step[a] * stride[a];
    t_next[a] = cell[a] == end[a] ? infinity : t_next[a] + t_delta[a];
  }
}

}  // namespace gpipm::scene
