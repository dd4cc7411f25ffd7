#include "gpipm_sorting/look_first_policy.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace gpipm::sorting {

namespace {

class LookFirstPolicy : public Policy {
 public:
  LookFirstPolicy(std::unique_ptr<Policy> inner, int max_looks) : inner_(std::move(inner)), max_looks_(max_looks) {}

  std::string name() const override { return inner_->name(); }

  Decision choose(const std::vector<TrackView>& tracks, int classes) override {
    Decision d = inner_->choose(tracks, classes);
    if (d.kind != Decision::Kind::isolate) return d;
    const auto t = std::find_if(tracks.begin(), tracks.end(), [&](const TrackView& v) { return v.track_id == d.track_id; });
    if (t == tracks.end() || t->looks >= max_looks_) return d;
    d.kind = Decision::Kind::look;
    d.reason += "; look from another side first (" + std::to_string(t->looks + 1) + " of " +
                std::to_string(max_looks_) + ")";
    return d;
  }

 private:
  std::unique_ptr<Policy> inner_;
  int max_looks_;
};

}  // namespace

std::unique_ptr<Policy> look_before_isolating(std::unique_ptr<Policy> inner, int max_looks) {
  if (!inner) throw std::invalid_argument("look_before_isolating: no policy");
  if (max_looks < 0) throw std::invalid_argument("look_before_isolating: max_looks must not be negative");
  return std::make_unique<LookFirstPolicy>(std::move(inner), max_looks);
}

}  // namespace gpipm::sorting
