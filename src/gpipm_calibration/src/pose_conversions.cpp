#include "gpipm_calibration/pose_conversions.hpp"

#include <Eigen/SVD>

#include <cmath>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

Eigen::Isometry3d pose_from_theta_u(const Eigen::Vector3d& translation, const Eigen::Vector3d& theta_u) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const double angle = theta_u.norm();
  if (angle > 1e-15) pose.linear() = Eigen::AngleAxisd(angle, theta_u / angle).toRotationMatrix();
  pose.translation() = translation;
  return pose;
}

Eigen::Vector3d theta_u_of(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

Eigen::Isometry3d pose_from_rvec_tvec(const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  return pose_from_theta_u({tvec[0], tvec[1], tvec[2]}, {rvec[0], rvec[1], rvec[2]});
}

void rvec_tvec_of(const Eigen::Isometry3d& pose, cv::Vec3d& rvec, cv::Vec3d& tvec) {
  const Eigen::Vector3d r = theta_u_of(pose.linear());
  rvec = {r.x(), r.y(), r.z()};
  tvec = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
}

double rotation_angle_deg(const Eigen::Matrix3d& rotation) {
  return Eigen::AngleAxisd(rotation).angle() * 180.0 / M_PI;
}

double rotation_difference_deg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return rotation_angle_deg(a.linear().transpose() * b.linear());
}

double translation_difference(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

Eigen::Isometry3d average_poses(const std::vector<Eigen::Isometry3d>& poses) {
  if (poses.empty()) throw CalibrationError("average_poses: no poses");
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const auto& p : poses) {
    sum += p.linear();
    t += p.translation();
  }
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) d(2, 2) = -1;
  Eigen::Isometry3d mean = Eigen::Isometry3d::Identity();
  mean.linear() = svd.matrixU() * d * svd.matrixV().transpose();
  mean.translation() = t / static_cast<double>(poses.size());
  return mean;
}

}  // namespace gpipm::calibration
