#pragma once
// An object's class belief fused over views. Each view's classifier output p is taken as independent evidence,
// so the fused belief is the normalised product of the views' probabilities: b_k ~ prod_v max(p_v,k, floor).
// It is kept as the sum of log-probabilities (no underflow however many views) and normalised on demand. The
// floor keeps one overconfident wrong view from zeroing a class for good: later views can still bring it back.
// Two views of p = [0.6, 0.4] give [0.692, 0.308], more confident than either.
// A view is only new evidence when something changed: the same unmoved object seen again from the same place gives
// nearly the same image, and counting it again would make the belief certain of whatever the first view said. Views
// fused with a key (fuse_view) therefore replace the earlier view of the same key instead of adding to it.
#include <cstdint>
#include <map>
#include <vector>

namespace gpipm::scene {

class ClassBelief {
 public:
  ClassBelief() = default;  // no class count yet: takes it from the first fuse()

  // Throws std::invalid_argument when the size differs from the earlier views' (naming both sizes) or when a
  // value is not a probability.
  void fuse(const std::vector<double>& probabilities, double floor);
  // The same, but a view with the key of an earlier one (same viewpoint, object not moved) replaces that view's
  // evidence. Counts as a view either way.
  void fuse_view(const std::vector<double>& probabilities, double floor, std::uint64_t key);

  int views() const { return views_; }
  // Views that were new evidence: fuse() calls plus distinct keys of fuse_view().
  int distinct_views() const { return independent_ + static_cast<int>(keyed_.size()); }
  int class_count() const { return static_cast<int>(log_sum_.size()); }
  const std::vector<double>& probabilities() const { return probabilities_; }  // sums to 1; empty before a view
  const std::vector<double>& log_probability_sums() const { return log_sum_; }  // unnormalised
  int most_likely() const;  // -1 before a view
  double confidence() const;  // probability of the most likely class, 0 before a view

 private:
  std::vector<double> log_sum_;
  std::vector<double> probabilities_;
  int views_ = 0, independent_ = 0;
  std::map<std::uint64_t, std::vector<double>> keyed_;  // key -> its view's floored log-probabilities

  std::vector<double> checked_log(const std::vector<double>& probabilities, double floor);
  void normalise();
};

}  // namespace gpipm::scene
