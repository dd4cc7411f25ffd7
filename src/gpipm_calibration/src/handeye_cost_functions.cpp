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
  projection = CameraProjection(camera);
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
  projection.residual(pc, observed, residual);
  return true;
}

ceres::CostFunction* ChainReprojectionCost::create(const Eigen::Isometry3d& h, const cv::Point3f& target_point,
                                                   const cv::Point2f& observed, const CameraInfo& camera) {
  return new ceres::AutoDiffCostFunction<ChainReprojectionCost, 2, 6, 6, 6>(
      new ChainReprojectionCost(h, target_point, observed, camera));
}

}  // namespace gpipm::calibration
