#pragma once
// Where a camera on the arm looks from when the policy asks to look at a track again: from the side, around the
// track, so that what hid part of it or what it hid comes into view. Nothing on the table is touched.
#include <Eigen/Geometry>

namespace gpipm::sim {

// The k-th look again (k = 0, 1, ...) at `target` (world frame, on the table), from a camera that otherwise
// looks from `home`: alternately 60 degrees to the left and right of home's direction around the target, 15
// degrees steeper, at 0.75 of home's distance from the target (closer: the track fills more of the image).
Eigen::Isometry3d look_again_pose(const Eigen::Isometry3d& home, const Eigen::Vector3d& target, int k);

}  // namespace gpipm::sim
