#include "gpipm_calibration/rigid_transform.hpp"

#include <Eigen/SVD>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

Eigen::Isometry3d fit_rigid_transform(const std::vector<Eigen::Vector3d>& source,
                                      const std::vector<Eigen::Vector3d>& target) {
  if (source.size() != target.size() || source.size() < 3)
    throw CalibrationError("rigid fit: need >= 3 matched points, got " + std::to_string(source.size()) + " and " +
                           std::to_string(target.size()));
  Eigen::Vector3d cs = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < source.size(); ++i) {
    cs += source[i];
    ct += target[i];
  }
  cs /= static_cast<double>(source.size());
  ct /= static_cast<double>(source.size());
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < source.size(); ++i) h += (source[i] - cs) * (target[i] - ct).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  // A reflection is not a rotation: flip the weakest axis instead.
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = svd.matrixV() * d * svd.matrixU().transpose();
  t.translation() = ct - t.linear() * cs;
  return t;
}

}  // namespace gpipm::calibration
