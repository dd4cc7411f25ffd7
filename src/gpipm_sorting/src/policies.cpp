#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "gpipm_sorting/policy.hpp"
#include "gpipm_sorting/interactive_policy.hpp"

namespace gpipm::sorting {

int TrackView::label() const {
  if (belief.size() == 0) return -1;
  Eigen::Index i = 0;
  belief.maxCoeff(&i);
  return static_cast<int>(i);
}

double TrackView::confidence() const { return belief.size() ? belief.maxCoeff() : 0.0; }

namespace {

std::string percent(double p) {
  std::ostringstream s;
  s.precision(3);
  s << p;
  return s.str();
}

const TrackView& most_confident(const std::vector<TrackView>& tracks) {
  return *std::max_element(tracks.begin(), tracks.end(),
                           [](const TrackView& a, const TrackView& b) { return a.confidence() < b.confidence(); });
}

}  // namespace

Decision sort_decision(const TrackView& t, const std::string& why, int unknown_bin) {
  const int bin = t.label();
  return {Decision::Kind::sort, t.track_id, bin,
          bin >= 0 && bin == unknown_bin ? "unlike every known class, set aside: " + why : why};
}

namespace {

class GreedyPolicy : public Policy {
 public:
  explicit GreedyPolicy(int unknown_bin) : unknown_bin_(unknown_bin) {}
  std::string name() const override { return "greedy"; }
  Decision choose(const std::vector<TrackView>& tracks, int) override {
    if (tracks.empty()) return {Decision::Kind::none, 0, -1, "the table is empty"};
    const TrackView& best = most_confident(tracks);
    return sort_decision(best, "most confident (" + percent(best.confidence()) + ")", unknown_bin_);
  }

 private:
  int unknown_bin_;
};

class RandomPolicy : public Policy {
 public:
  explicit RandomPolicy(std::uint64_t seed) : rng_(seed) {}
  std::string name() const override { return "random"; }
  Decision choose(const std::vector<TrackView>& tracks, int classes) override {
    if (tracks.empty()) return {Decision::Kind::none, 0, -1, "the table is empty"};
    if (classes < 1) throw std::invalid_argument("random policy: no bins to choose from");
    const auto& t = tracks[std::uniform_int_distribution<std::size_t>(0, tracks.size() - 1)(rng_)];
    const int bin = std::uniform_int_distribution<int>(0, classes - 1)(rng_);
    return {Decision::Kind::sort, t.track_id, bin, "random object, random bin"};
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace

const std::vector<std::string>& policy_names() {
  static const std::vector<std::string> names = {"gp_ipm", "svm", "greedy", "random"};
  return names;
}

std::unique_ptr<Policy> make_policy(const std::string& name, const PolicyOptions& options) {
  if (name == "gp_ipm" || name == "svm") return std::make_unique<InteractivePolicy>(name, options);
  if (name == "greedy") return std::make_unique<GreedyPolicy>(options.unknown_bin);
  if (name == "random") return std::make_unique<RandomPolicy>(options.seed);
  throw std::invalid_argument("unknown policy '" + name + "' (gp_ipm, svm, greedy, random)");
}

}  // namespace gpipm::sorting
