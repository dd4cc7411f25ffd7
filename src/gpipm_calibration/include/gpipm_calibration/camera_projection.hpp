#pragma once
// A calibrated camera as the Ceres cost functions use it: pinhole with OpenCV's plumb_bob / rational distortion
// (k1 k2 p1 p2 k3 [k4 k5 k6]; the rational terms are zero for plumb_bob), templated for automatic differentiation.
#include "gpipm_calibration/camera_info.hpp"

namespace gpipm::calibration {

struct CameraProjection {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double k[8] = {0, 0, 0, 0, 0, 0, 0, 0};

  CameraProjection() = default;
  explicit CameraProjection(const CameraInfo& camera) {
    fx = camera.camera_matrix(0, 0);
    fy = camera.camera_matrix(1, 1);
    cx = camera.camera_matrix(0, 2);
    cy = camera.camera_matrix(1, 2);
    for (int i = 0; i < camera.distortion_coefficients.cols && i < 8; ++i)
      k[i] = camera.distortion_coefficients.at<double>(0, i);
  }

  // Image point of `p` (camera frame) minus the observed pixel.
  template <typename T>
  void residual(const T* p, const double* observed, T* out) const {
    const T xn = p[0] / p[2], yn = p[1] / p[2];
    const T r2 = xn * xn + yn * yn, r4 = r2 * r2, r6 = r4 * r2;
    const T radial = (T(1) + T(k[0]) * r2 + T(k[1]) * r4 + T(k[4]) * r6) /
                     (T(1) + T(k[5]) * r2 + T(k[6]) * r4 + T(k[7]) * r6);
    const T xd = xn * radial + T(2 * k[2]) * xn * yn + T(k[3]) * (r2 + T(2) * xn * xn);
    const T yd = yn * radial + T(k[2]) * (r2 + T(2) * yn * yn) + T(2 * k[3]) * xn * yn;
    out[0] = T(fx) * xd + T(cx) - T(observed[0]);
    out[1] = T(fy) * yd + T(cy) - T(observed[1]);
  }
};

}  // namespace gpipm::calibration
