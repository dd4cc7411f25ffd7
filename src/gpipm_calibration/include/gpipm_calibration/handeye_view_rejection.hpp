#pragma once
// Per-view outlier check of the hand-eye calibration: each view's own reprojection RMS (PnP with the given
// intrinsics) under the intrinsic calibration's rule, so a view that step drops is dropped here too.
#include <string>
#include <vector>

#include "gpipm_calibration/handeye_observations.hpp"
#include "gpipm_calibration/view_rejection.hpp"

namespace gpipm::calibration {

struct RejectedView {
  std::string name;
  double rms_px = 0;  // its PnP reprojection RMS
};

struct ViewScreening {
  HandEyeObservations kept;
  std::vector<RejectedView> rejected;
};

// Drops the worst offender, recomputes the statistics, repeats; never leaves fewer than min_views.
ViewScreening reject_handeye_views(const HandEyeObservations& observations, const ViewRejection& rule = {},
                                   size_t min_views = 3);

}  // namespace gpipm::calibration
