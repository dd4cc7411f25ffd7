#include "gpipm_calibration/handeye_pose_direction.hpp"

#include <cstdio>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

HandEyeEstimate best_linear_estimate(const HandEyeObservations& obs, const MotionSelection& motions,
                                     std::vector<HandEyeEstimate>* all) {
  std::vector<HandEyeEstimate> estimates;
  for (auto method : {LinearMethod::tsai, LinearMethod::park, LinearMethod::daniilidis})
    estimates.push_back(solve_handeye_linear(obs, motions, method));
  const HandEyeEstimate* best = &estimates.front();
  for (const auto& e : estimates)
    if (e.rms_px < best->rms_px) best = &e;
  const HandEyeEstimate out = *best;
  if (all) *all = std::move(estimates);
  return out;
}

void check_robot_pose_direction(const HandEyeObservations& obs, const MotionFilter& filter, double given_rms_px,
                                double ratio) {
  HandEyeObservations inverted = obs;
  for (auto& v : inverted.views) v.base_T_ee = v.base_T_ee.inverse();
  double inverted_rms = 0;
  try {
    inverted_rms = best_linear_estimate(inverted, select_motions(inverted, filter)).rms_px;
  } catch (const CalibrationError&) {
    return;  // inverted, the motions are degenerate: no evidence against the poses as given
  }
  if (!(inverted_rms < ratio * given_rms_px)) return;
  char figures[160];
  std::snprintf(figures, sizeof figures, "reprojection RMS %.2f px with the poses as given, %.2f px with every pose "
                "inverted", given_rms_px, inverted_rms);
  throw CalibrationError((obs.source.empty() ? std::string("hand-eye dataset") : obs.source) +
                         ": the robot poses look inverted (" + figures +
                         "): they are probably ee_T_base where base_T_ee (the end effector in the robot base frame) "
                         "is expected; invert them");
}

}  // namespace gpipm::calibration
