#pragma once
// Conversions between the pose forms that calibration files use: theta-u (rotation vector) + translation,
// quaternions, OpenCV rvec/tvec, Eigen isometries.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace gpipm::calibration {

Eigen::Isometry3d pose_from_theta_u(const Eigen::Vector3d& translation, const Eigen::Vector3d& theta_u);
Eigen::Vector3d theta_u_of(const Eigen::Matrix3d& rotation);  // rotation vector, angle in [0, pi]
Eigen::Isometry3d pose_from_rvec_tvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec);
void rvec_tvec_of(const Eigen::Isometry3d& pose, cv::Vec3d& rvec, cv::Vec3d& tvec);
double rotation_angle_deg(const Eigen::Matrix3d& rotation);
// Angle (deg) and distance between two poses: the rotation of a^-1 b and |t_a - t_b|.
double rotation_difference_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
double translation_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
// Rotation nearest (Frobenius) to the mean of rotations, translation mean: the average of several pose estimates.
Eigen::Isometry3d average_poses(const std::vector<Eigen::Isometry3d>& poses);

}  // namespace gpipm::calibration
