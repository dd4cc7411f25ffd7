#include "gpipm_scene/voxel_set.hpp"

#include <algorithm>
#include <iterator>

namespace gpipm::scene {

VoxelSet make_voxel_set(std::vector<octomap::OcTreeKey> keys) {
  std::sort(keys.begin(), keys.end(), voxel_order);
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

std::size_t count_common(const VoxelSet& a, const VoxelSet& b) {
  std::size_t common = 0;
  auto i = a.begin(), j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (voxel_order(*i, *j)) {
      ++i;
    } else if (voxel_order(*j, *i)) {
      ++j;
    } else {
      ++common, ++i, ++j;
    }
  }
  return common;
}

VoxelSet unite(const VoxelSet& a, const VoxelSet& b) {
  VoxelSet out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out), voxel_order);
  return out;
}

}  // namespace gpipm::scene
