#include "gpipm_calibration/handeye_linear.hpp"

#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <cmath>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

std::string to_string(LinearMethod method) {
  switch (method) {
    case LinearMethod::tsai: return "tsai";
    case LinearMethod::park: return "park";
    case LinearMethod::daniilidis: return "daniilidis";
  }
  return "?";
}

LinearMethod parse_linear_method(const std::string& name) {
  if (name == "tsai") return LinearMethod::tsai;
  if (name == "park") return LinearMethod::park;
  if (name == "daniilidis") return LinearMethod::daniilidis;
  throw CalibrationError("unknown hand-eye method '" + name + "' (expected tsai, park or daniilidis)");
}

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// (R_A - I) t_X = R_X t_B - t_A, stacked over the motions, least squares.
Eigen::Vector3d solve_translation(const std::vector<HandEyeMotion>& motions, const Eigen::Matrix3d& rx) {
  Eigen::MatrixXd m(3 * motions.size(), 3);
  Eigen::VectorXd b(3 * motions.size());
  for (size_t k = 0; k < motions.size(); ++k) {
    m.block<3, 3>(3 * static_cast<Eigen::Index>(k), 0) = motions[k].A.linear() - Eigen::Matrix3d::Identity();
    b.segment<3>(3 * static_cast<Eigen::Index>(k)) = rx * motions[k].B.translation() - motions[k].A.translation();
  }
  return m.colPivHouseholderQr().solve(b);
}

Eigen::Matrix3d rotation_tsai(const std::vector<HandEyeMotion>& motions) {
  // Modified Rodrigues vectors P = 2 sin(theta / 2) n: skew(P_A + P_B) P' = P_B - P_A.
  auto modified = [](const Eigen::Matrix3d& r) {
    const Eigen::AngleAxisd aa(r);
    return Eigen::Vector3d(2.0 * std::sin(aa.angle() / 2) * aa.axis());
  };
  Eigen::MatrixXd m(3 * motions.size(), 3);
  Eigen::VectorXd b(3 * motions.size());
  for (size_t k = 0; k < motions.size(); ++k) {
    const Eigen::Vector3d pa = modified(motions[k].A.linear()), pb = modified(motions[k].B.linear());
    m.block<3, 3>(3 * static_cast<Eigen::Index>(k), 0) = skew(pa + pb);
    b.segment<3>(3 * static_cast<Eigen::Index>(k)) = pb - pa;
  }
  const Eigen::Vector3d p_prime = m.colPivHouseholderQr().solve(b);
  const Eigen::Vector3d p = 2.0 * p_prime / std::sqrt(1.0 + p_prime.squaredNorm());
  const double n2 = p.squaredNorm();
  return (1.0 - n2 / 2) * Eigen::Matrix3d::Identity() +
         0.5 * (p * p.transpose() + std::sqrt(std::max(0.0, 4.0 - n2)) * skew(p));
}

Eigen::Matrix3d rotation_park(const std::vector<HandEyeMotion>& motions) {
  // log(R_A) = R_X log(R_B): the rotation best mapping the B axes onto the A axes (Kabsch).
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (const auto& m : motions) h += theta_u_of(m.B.linear()) * theta_u_of(m.A.linear()).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;
  return svd.matrixV() * d * svd.matrixU().transpose();
}

Eigen::Isometry3d daniilidis_opencv(const HandEyeObservations& obs) {
  std::vector<cv::Mat> rg, tg, rc, tc;
  for (const auto& v : obs.views) {
    const Eigen::Isometry3d g = chain_pose(obs.setup, v.base_T_ee);
    cv::Mat r, t, r2, t2;
    cv::eigen2cv(Eigen::Matrix3d(g.linear()), r);
    cv::eigen2cv(Eigen::Vector3d(g.translation()), t);
    cv::eigen2cv(Eigen::Matrix3d(v.camera_T_target.linear()), r2);
    cv::eigen2cv(Eigen::Vector3d(v.camera_T_target.translation()), t2);
    rg.push_back(r);
    tg.push_back(t);
    rc.push_back(r2);
    tc.push_back(t2);
  }
  cv::Mat r, t;
  cv::calibrateHandEye(rg, tg, rc, tc, r, t, cv::CALIB_HAND_EYE_DANIILIDIS);
  Eigen::Matrix3d re;
  Eigen::Vector3d te;
  cv::cv2eigen(r, re);
  cv::cv2eigen(t, te);
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = re;
  x.translation() = te;
  return x;
}

}  // namespace

Eigen::Isometry3d estimate_fixed_pose(const HandEyeObservations& obs, const Eigen::Isometry3d& X) {
  std::vector<Eigen::Isometry3d> w;
  for (const auto& v : obs.views) w.push_back(chain_pose(obs.setup, v.base_T_ee) * X * v.camera_T_target);
  return average_poses(w);
}

std::vector<double> chain_view_rms(const HandEyeObservations& obs, const Eigen::Isometry3d& X,
                                   const Eigen::Isometry3d& W) {
  std::vector<double> rms;
  for (const auto& v : obs.views) {
    const Eigen::Isometry3d c = X.inverse() * chain_pose(obs.setup, v.base_T_ee).inverse() * W;
    cv::Vec3d rvec, tvec;
    rvec_tvec_of(c, rvec, tvec);
    std::vector<cv::Point2f> projected;
    cv::projectPoints(v.object_points, rvec, tvec, obs.camera.camera_matrix, obs.camera.distortion_coefficients,
                      projected);
    double sum = 0;
    for (size_t k = 0; k < projected.size(); ++k) {
      const cv::Point2f d = projected[k] - v.image_points[k];
      sum += d.dot(d);
    }
    rms.push_back(std::sqrt(sum / static_cast<double>(projected.size())));
  }
  return rms;
}

double chain_rms(const HandEyeObservations& obs, const Eigen::Isometry3d& X, const Eigen::Isometry3d& W) {
  const auto per_view = chain_view_rms(obs, X, W);
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0; i < per_view.size(); ++i) {
    sum += per_view[i] * per_view[i] * static_cast<double>(obs.views[i].image_points.size());
    n += obs.views[i].image_points.size();
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

HandEyeEstimate solve_handeye_linear(const HandEyeObservations& obs, const MotionSelection& motions,
                                     LinearMethod method) {
  if (motions.used.size() < 2) throw CalibrationError("hand-eye linear solution: fewer than 2 motions");
  HandEyeEstimate e;
  e.method = to_string(method);
  if (method == LinearMethod::daniilidis) {
    e.X = daniilidis_opencv(obs);
  } else {
    const Eigen::Matrix3d r = method == LinearMethod::tsai ? rotation_tsai(motions.used) : rotation_park(motions.used);
    e.X.linear() = r;
    e.X.translation() = solve_translation(motions.used, r);
  }
  e.W = estimate_fixed_pose(obs, e.X);
  e.rms_px = chain_rms(obs, e.X, e.W);
  return e;
}

}  // namespace gpipm::calibration
