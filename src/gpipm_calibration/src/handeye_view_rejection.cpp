#include "gpipm_calibration/handeye_view_rejection.hpp"

#include "gpipm_calibration/intrinsic_calibration.hpp"

namespace gpipm::calibration {

ViewScreening reject_handeye_views(const HandEyeObservations& obs, const ViewRejection& rule, size_t min_views) {
  ViewScreening out{obs, {}};
  std::vector<double> rms;
  for (const auto& v : obs.views) rms.push_back(view_rms_pnp(v.object_points, v.image_points, obs.camera));
  while (out.kept.views.size() > min_views) {
    const auto worst = worst_outlier(rms, rule);
    if (!worst) break;
    const auto at = static_cast<std::ptrdiff_t>(*worst);
    out.rejected.push_back({out.kept.views[*worst].name, rms[*worst]});
    out.kept.views.erase(out.kept.views.begin() + at);
    rms.erase(rms.begin() + at);
  }
  return out;
}

}  // namespace gpipm::calibration
