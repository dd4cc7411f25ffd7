#pragma once
// Where a camera on the arm looks from when the policy asks to look at a track again: from the side, around the
// track, so that what hid part of it or what it hid comes into view. Nothing on the table is touched.
#include <Eigen/Geometry>

namespace gpipm::sim {

// The k-th look again (k = 0, 1, ...) at `target` (world frame, on the table), from a camera that otherwise
// looks from `home`: alternately 60 degrees to the left and right of home's direction around the target, at
// `range` metres from it and `elevation_degrees` above the table. The defaults are the middle of the training
// views' (`gpipm sim dataset`: 0.9 m, 35 and 55 degrees): a view like those the classifier learnt from, not a
// closer or steeper one whose point density and outline it has never seen.
Eigen::Isometry3d look_again_pose(const Eigen::Isometry3d& home, const Eigen::Vector3d& target, int k,
                                  double range = 0.9, double elevation_degrees = 45.0);

}  // namespace gpipm::sim
