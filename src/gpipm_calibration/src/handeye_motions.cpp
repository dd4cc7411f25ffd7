#include "gpipm_calibration/handeye_motions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

Eigen::Isometry3d chain_pose(HandEyeSetup setup, const Eigen::Isometry3d& base_T_ee) {
  return setup == HandEyeSetup::eye_in_hand ? base_T_ee : base_T_ee.inverse();
}

MotionSelection select_motions(const HandEyeObservations& obs, const MotionFilter& filter) {
  if (obs.views.size() < 3)
    throw CalibrationError("hand-eye: " + std::to_string(obs.views.size()) +
                           " views with the target, need at least 3 (two independent motions)");
  MotionSelection out;
  std::vector<Eigen::Vector3d> axes;
  char text[256];
  for (size_t i = 0; i < obs.views.size(); ++i)
    for (size_t j = i + 1; j < obs.views.size(); ++j) {
      const auto& vi = obs.views[i];
      const auto& vj = obs.views[j];
      HandEyeMotion m;
      m.i = i;
      m.j = j;
      m.A = chain_pose(obs.setup, vj.base_T_ee).inverse() * chain_pose(obs.setup, vi.base_T_ee);
      m.B = vj.camera_T_target * vi.camera_T_target.inverse();
      m.angle_a_deg = rotation_angle_deg(m.A.linear());
      m.angle_b_deg = rotation_angle_deg(m.B.linear());
      const std::string label = vi.name + " -> " + vj.name;
      if (std::min(m.angle_a_deg, m.angle_b_deg) < filter.min_rotation_deg) {
        std::snprintf(text, sizeof text, ": rotation %.2f deg < %.2f", m.angle_a_deg, filter.min_rotation_deg);
        out.dropped.push_back(label + text);
        continue;
      }
      if (std::abs(m.angle_a_deg - m.angle_b_deg) > filter.max_angle_mismatch_deg) {
        std::snprintf(text, sizeof text, ": robot rotates %.2f deg, camera %.2f deg", m.angle_a_deg, m.angle_b_deg);
        out.dropped.push_back(label + text);
        continue;
      }
      out.used.push_back(m);
      axes.push_back(theta_u_of(m.A.linear()).normalized());
    }
  for (size_t a = 0; a < axes.size(); ++a)
    for (size_t b = a + 1; b < axes.size(); ++b)
      out.axis_spread_deg = std::max(
          out.axis_spread_deg, std::acos(std::min(1.0, std::abs(axes[a].dot(axes[b])))) * 180.0 / M_PI);
  if (out.used.size() < 2 || out.axis_spread_deg < filter.min_axis_spread_deg) {
    std::snprintf(text, sizeof text,
                  "hand-eye: degenerate motions: %zu usable motions whose rotation axes span %.2f deg (need >= 2 "
                  "motions about axes at least %.1f deg apart)",
                  out.used.size(), out.axis_spread_deg, filter.min_axis_spread_deg);
    std::string message = text;
    if (!out.dropped.empty()) message += "; dropped e.g. " + out.dropped.front();
    throw CalibrationError(message);
  }
  return out;
}

}  // namespace gpipm::calibration
