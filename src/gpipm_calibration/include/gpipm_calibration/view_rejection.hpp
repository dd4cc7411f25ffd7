#pragma once
// The per-view outlier rule shared by the intrinsic and the hand-eye calibration, so that a view one step rejects
// the other rejects too.
#include <cstddef>
#include <optional>
#include <vector>

namespace gpipm::calibration {

struct ViewRejection {
  double mad_factor = 3.0;    // outlier: view RMS > median + mad_factor * 1.4826 * MAD ...
  double accept_rms = 0.5;    // ... and above this (px); views this good are never rejected statistically
  double max_view_rms = 2.0;  // any view above this (px) is rejected; <= 0 disables
};

// The index of the worst view that breaks the rule, or nullopt when every view passes. Callers drop one view at a
// time and recompute: one bad view inflates the statistics of the others until it is gone.
std::optional<size_t> worst_outlier(const std::vector<double>& view_rms, const ViewRejection& rule);

}  // namespace gpipm::calibration
