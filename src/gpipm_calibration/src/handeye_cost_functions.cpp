#include "gpipm_calibration/handeye_cost_functions.hpp"

#include <ceres/rotation.h>

#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

ChainReprojectionCost::ChainReprojectionCost(const Eigen::Isometry3d& h, const cv::Point3f& target_point,
                                             const cv::Point2f& obs, const CameraInfo& camera) {
  const Eigen::Vector3d r = theta_u_of(h.linear());
  for (int i = 0; i < 3; ++i) {
    h_rotation[i] = r[i];
    h_translation[i] = h.translation()[i];
  }
  point[0] = target_point.x;
  point[1] = target_point.y;
  point[2] = target_point.z;
  observed[0] = obs.x;
  observed[1] = obs.y;
  fx = camera.camera_matrix(0, 0);
  fy = camera.camera_matrix(1, 1);
  cx = camera.camera_matrix(0, 2);
  cy = camera.camera_matrix(1, 2);
  for (int i = 0; i < camera.distortion_coefficients.cols && i < 8; ++i)
    k[i] = camera.distortion_coefficients.at<double>(0, i);
}

template <typename T>
bool ChainReprojectionCost::operator()(const T* x, const T* w, const T* d, T* residual) const {
  // p_fixed = W p; p_chain = D H p_fixed; p_camera = X^-1 p_chain = R_X^T (p_chain - t_X).
  const T p[3] = {T(point[0]), T(point[1]), T(point[2])};
  T pw[3];
  ceres::AngleAxisRotatePoint(w, p, pw);
  for (int i = 0; i < 3; ++i) pw[i] += w[3 + i];
  const T hr[3] = {T(h_rotation[0]), T(h_rotation[1]), T(h_rotation[2])};
  T phr[3];
  ceres::AngleAxisRotatePoint(hr, pw, phr);
  for (int i = 0; i < 3; ++i) phr[i] += T(h_translation[i]);
  T ph[3];
  ceres::AngleAxisRotatePoint(d, phr, ph);
  for (int i = 0; i < 3; ++i) ph[i] += d[3 + i] - x[3 + i];
  const T inverse_rotation[3] = {-x[0], -x[1], -x[2]};
  T pc[3];
  ceres::AngleAxisRotatePoint(inverse_rotation, ph, pc);
  // Pinhole with OpenCV's rational / plumb_bob distortion (k4..k6 are zero for plumb_bob).
  const T xn = pc[0] / pc[2], yn = pc[1] / pc[2];
  const T r2 = xn * xn + yn * yn, r4 = r2 * r2, r6 = r4 * r2;
  const T radial = (T(1) + T(k[0]) * r2 + T(k[1]) * r4 + T(k[4]) * r6) / (T(1) + T(k[5]) * r2 + T(k[6]) * r4 + T(k[7]) * r6);
  const T xd = xn * radial + T(2 * k[2]) * xn * yn + T(k[3]) * (r2 + T(2) * xn * xn);
  const T yd = yn * radial + T(k[2]) * (r2 + T(2) * yn * yn) + T(2 * k[3]) * xn * yn;
  residual[0] = T(fx) * xd + T(cx) - T(observed[0]);
  residual[1] = T(fy) * yd + T(cy) - T(observed[1]);
  return true;
}

ceres::CostFunction* ChainReprojectionCost::create(const Eigen::Isometry3d& h, const cv::Point3f& target_point,
                                                   const cv::Point2f& observed, const CameraInfo& camera) {
  return new ceres::AutoDiffCostFunction<ChainReprojectionCost, 2, 6, 6, 6>(
      new ChainReprojectionCost(h, target_point, observed, camera));
}

}  // namespace gpipm::calibration
