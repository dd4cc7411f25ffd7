#pragma once
// A set of octree voxels (keys at the map's resolution), kept sorted and unique so that overlaps between an
// object and a track are a linear merge.
#include <cstddef>
#include <cstdint>
#include <vector>

// OcTreeKey.h uses uint16_t, size_t and std::vector without including them: it comes after the std headers.
#include <octomap/OcTreeKey.h>

namespace gpipm::scene {

using VoxelSet = std::vector<octomap::OcTreeKey>;  // sorted by voxel_order, no duplicates

inline uint64_t packed_key(const octomap::OcTreeKey& key) {
  return static_cast<uint64_t>(key[0]) | (static_cast<uint64_t>(key[1]) << 16) |
         (static_cast<uint64_t>(key[2]) << 32);
}
inline bool voxel_order(const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) {
  return packed_key(a) < packed_key(b);
}

// Sorts and removes duplicates.
VoxelSet make_voxel_set(std::vector<octomap::OcTreeKey> keys);
std::size_t count_common(const VoxelSet& a, const VoxelSet& b);
VoxelSet unite(const VoxelSet& a, const VoxelSet& b);

}  // namespace gpipm::scene
