#include "gpipm_calibration/view_rejection.hpp"

#include <algorithm>
#include <cmath>

namespace gpipm::calibration {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::optional<size_t> worst_outlier(const std::vector<double>& errors, const ViewRejection& rule) {
  if (errors.empty()) return std::nullopt;
  const double med = median(errors);
  std::vector<double> deviations;
  for (double e : errors) deviations.push_back(std::abs(e - med));
  const double limit = med + rule.mad_factor * 1.4826 * median(deviations);
  std::optional<size_t> worst;
  for (size_t j = 0; j < errors.size(); ++j) {
    const bool statistical = errors[j] > limit && errors[j] > rule.accept_rms;
    const bool absolute = rule.max_view_rms > 0 && errors[j] > rule.max_view_rms;
    if ((statistical || absolute) && (!worst || errors[j] > errors[*worst])) worst = j;
  }
  return worst;
}

}  // namespace gpipm::calibration
