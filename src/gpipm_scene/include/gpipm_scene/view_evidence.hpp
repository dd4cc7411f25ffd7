#pragma once
// What one view saw of each workspace cell: nothing, free space (a ray passed through it) or a surface (a point
// fell in it), and whether that surface belongs to one of the view's segmented objects (or to the background:
// the table, or anything the segmentation did not report). A dense grid over the workspace keys: the scene model asks about every voxel of every track each
// view, and the map update walks the marked cells, so both are array lookups instead of hashing.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

// OcTreeKey.h uses uint16_t, size_t and std::vector without including them: it comes after the std headers.
#include <octomap/OcTreeKey.h>

namespace gpipm::scene {

enum class CellEvidence : uint8_t { unobserved = 0, free = 1, occupied = 2 };

class ViewEvidence {
 public:
  // Covers the keys min_key .. min_key + dims - 1 on each axis, all unobserved.
  void reset(const octomap::OcTreeKey& min_key, const std::array<int, 3>& dims);
  void clear();  // every cell back to unobserved, same extent

  bool contains(const octomap::OcTreeKey& key) const;
  std::size_t index(const octomap::OcTreeKey& key) const;  // key must be contained
  octomap::OcTreeKey key(std::size_t index) const;
  std::size_t cell_count() const { return cells_.size(); }

  CellEvidence at(const octomap::OcTreeKey& key) const {
    return contains(key) ? static_cast<CellEvidence>(cells_[index(key)] & kStateMask) : CellEvidence::unobserved;
  }
  CellEvidence at(std::size_t index) const { return static_cast<CellEvidence>(cells_[index] & kStateMask); }

  // A hit overrides free space (as in octomap: the endpoint of one ray beats the pass of another). Each returns
  // true when the cell changed state.
  bool mark_free(std::size_t index);
  bool mark_occupied(std::size_t index);
  // A separate flag per cell, for de-duplicating rays that leave the workspace through the same cell.
  bool mark_exit(std::size_t index);
  // Flags an occupied cell as hit by a segmented object's point (ignored for other cells).
  void mark_segmented(std::size_t index);
  bool segmented(const octomap::OcTreeKey& key) const {
    return contains(key) && (cells_[index(key)] & kSegmentedFlag) != 0;
  }
  // Marks free every cell a straight segment passes through, from the cell of `from` up to but not including the
  // cell of `to` (a 3D DDA). Both are in grid units: the lower corner of the first cell is 0, one cell is 1; both
  // must lie inside the grid.
  void mark_free_along(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

  // Calls f(key, evidence) for every observed cell, in grid order (x fastest), which visits neighbouring voxels
  // together.
  template <class F>
  void for_each_observed(F&& f) const;

  std::size_t free_cells() const { return free_; }
  std::size_t occupied_cells() const { return occupied_; }

 private:
  static constexpr uint8_t kStateMask = 0x3;
  static constexpr uint8_t kExitFlag = 0x4;
  static constexpr uint8_t kSegmentedFlag = 0x8;
  octomap::OcTreeKey min_key_;
  std::array<int, 3> dims_{0, 0, 0};
  std::vector<uint8_t> cells_;
  std::size_t free_ = 0, occupied_ = 0;
};

inline bool ViewEvidence::contains(const octomap::OcTreeKey& key) const {
  for (int a = 0; a < 3; ++a) {
    const int offset = static_cast<int>(key[a]) - static_cast<int>(min_key_[a]);
    if (offset < 0 || offset >= dims_[a]) return false;
  }
  return true;
}

inline std::size_t ViewEvidence::index(const octomap::OcTreeKey& key) const {
  const std::size_t x = key[0] - min_key_[0], y = key[1] - min_key_[1], z = key[2] - min_key_[2];
  return (z * static_cast<std::size_t>(dims_[1]) + y) * static_cast<std::size_t>(dims_[0]) + x;
}

inline bool ViewEvidence::mark_free(std::size_t index) {
  uint8_t& cell = cells_[index];
  if ((cell & kStateMask) != static_cast<uint8_t>(CellEvidence::unobserved)) return false;
  cell = static_cast<uint8_t>(cell | static_cast<uint8_t>(CellEvidence::free));
  ++free_;
  return true;
}

template <class F>
void ViewEvidence::for_each_observed(F&& f) const {
  std::size_t index = 0;
  for (int z = 0; z < dims_[2]; ++z) {
    for (int y = 0; y < dims_[1]; ++y) {
      for (int x = 0; x < dims_[0]; ++x, ++index) {
        const uint8_t state = cells_[index] & kStateMask;
        if (state == 0) continue;
        f(octomap::OcTreeKey(static_cast<octomap::key_type>(min_key_[0] + x),
                             static_cast<octomap::key_type>(min_key_[1] + y),
                             static_cast<octomap::key_type>(min_key_[2] + z)),
          static_cast<CellEvidence>(state));
      }
    }
  }
}

}  // namespace gpipm::scene
