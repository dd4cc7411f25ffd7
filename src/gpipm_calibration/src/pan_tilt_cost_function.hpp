#pragma once
// Ceres cost of the pan/tilt head calibration (private to the library): the reprojection error of one target corner
// in one camera at one joint configuration,
//   p_camera = tilt_T_camera^-1 * Ry(tilt)^-1 * pan_T_tilt^-1 * Rz(pan)^-1 * base_T_pan^-1 * base_T_target * p.
// base_T_target is a pose block [theta-u, t]; each estimated link is a correction [w, v] of its nominal value
// (R0, t0) in the parent frame, T = (Exp(w) R0, t0 + v), so that holding w and v components along a joint axis
// fixes the unobservable motions about and along that axis (and a nominal value is reached by w = v = 0).
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "gpipm_calibration/camera_info.hpp"
#include "gpipm_calibration/camera_projection.hpp"

namespace gpipm::calibration::detail {

struct FixedPose {
  double r[9];  // row-major rotation
  double t[3];
  explicit FixedPose(const Eigen::Isometry3d& pose) {
    for (int i = 0; i < 3; ++i) {
      t[i] = pose.translation()[i];
      for (int j = 0; j < 3; ++j) r[3 * i + j] = pose.linear()(i, j);
    }
  }
  template <typename T>
  void apply(const T* p, T* out) const {
    for (int i = 0; i < 3; ++i) out[i] = T(r[3 * i]) * p[0] + T(r[3 * i + 1]) * p[1] + T(r[3 * i + 2]) * p[2] + T(t[i]);
  }
  // R0^T p
  template <typename T>
  void rotate_inverse(const T* p, T* out) const {
    for (int i = 0; i < 3; ++i) out[i] = T(r[i]) * p[0] + T(r[3 + i]) * p[1] + T(r[6 + i]) * p[2];
  }
};

// (Exp(w) R0, t0 + v)^-1 p = R0^T Exp(-w) (p - t0 - v)
template <typename T>
void apply_corrected_link_inverse(const FixedPose& nominal, const T* correction, const T* p, T* out) {
  T shifted[3];
  for (int i = 0; i < 3; ++i) shifted[i] = p[i] - T(nominal.t[i]) - correction[3 + i];
  const T minus_w[3] = {-correction[0], -correction[1], -correction[2]};
  T rotated[3];
  ceres::AngleAxisRotatePoint(minus_w, shifted, rotated);
  nominal.rotate_inverse(rotated, out);
}

struct HeadReprojectionCost {
  HeadReprojectionCost(const Eigen::Isometry3d& pan_frame_T_base, const Eigen::Isometry3d& pan_T_tilt_nominal,
                       const Eigen::Isometry3d& tilt_frame_T_tilt, const Eigen::Isometry3d& tilt_T_camera_nominal,
                       const cv::Point3f& target_point, const cv::Point2f& observed, const CameraInfo& camera)
      : to_pan(pan_frame_T_base), pan_tilt(pan_T_tilt_nominal), to_tilt(tilt_frame_T_tilt),
        tilt_camera(tilt_T_camera_nominal) {
    point[0] = target_point.x;
    point[1] = target_point.y;
    point[2] = target_point.z;
    pixel[0] = observed.x;
    pixel[1] = observed.y;
    projection = CameraProjection(camera);
  }

  // target: base_T_target [theta-u, t]; pan_tilt_correction, camera_correction: [w, v].
  template <typename T>
  bool operator()(const T* target, const T* pan_tilt_correction, const T* camera_correction, T* residual) const {
    const T p[3] = {T(point[0]), T(point[1]), T(point[2])};
    T in_base[3];
    ceres::AngleAxisRotatePoint(target, p, in_base);
    for (int i = 0; i < 3; ++i) in_base[i] += target[3 + i];
    T in_pan[3], in_tilt_link[3], in_tilt[3], in_camera[3];
    to_pan.apply(in_base, in_pan);  // Rz(pan)^-1 base_T_pan^-1
    apply_corrected_link_inverse(pan_tilt, pan_tilt_correction, in_pan, in_tilt_link);
    to_tilt.apply(in_tilt_link, in_tilt);  // Ry(tilt)^-1
    apply_corrected_link_inverse(tilt_camera, camera_correction, in_tilt, in_camera);
    projection.residual(in_camera, pixel, residual);
    return true;
  }

  static ceres::CostFunction* create(const HeadReprojectionCost& cost) {
    return new ceres::AutoDiffCostFunction<HeadReprojectionCost, 2, 6, 6, 6>(new HeadReprojectionCost(cost));
  }

  FixedPose to_pan, pan_tilt, to_tilt, tilt_camera;
  double point[3], pixel[2];
  CameraProjection projection;
};

}  // namespace gpipm::calibration::detail
