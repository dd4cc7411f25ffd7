#pragma once
// The interactive policy (gp_ipm, and svm with an SVM's probabilities): act where it pays. For each track it
// weighs the chance that a sort now puts the object in its right bin (its belief's confidence, discounted by the
// doubt that the segment is one whole object) against what an investigation is expected to gain: isolating it
// (moving it apart: a segment of two objects comes apart, a turned object shows another side) or looking at it
// again from another viewpoint (what hid part of it comes into view; another side for an uncertain belief), each
// per its cost. It sorts when the best right-bin chance passes the threshold, otherwise investigates the best
// gain per cost, and sorts the best anyway when no investigation is worth its cost or every budget is spent.
#include <string>

#include "gpipm_sorting/policy.hpp"

namespace gpipm::sorting {

// What the policy makes of one track.
struct TrackAssessment {
  double confidence = 0;  // the belief's largest probability
  double novelty = 0;     // TrackView::novelty
  double merged = 0;      // the doubt that the segment holds more than one object (size, merges, splits)
  double partial = 0;     // the doubt that it shows only part of one (too small for its category)
  double right_bin = 0;   // chance that sorting it now puts it in its right bin
  double isolate_gain = 0, look_gain = 0;  // expected gain in that chance of each investigation
  std::string evidence;   // what raised a doubt, in words; empty when nothing did
};

TrackAssessment assess(const TrackView& track, const PolicyOptions& options);

class InteractivePolicy : public Policy {
 public:
  InteractivePolicy(std::string name, PolicyOptions options);
  std::string name() const override { return name_; }
  Decision choose(const std::vector<TrackView>& tracks, int classes) override;

 private:
  std::string name_;
  PolicyOptions options_;
};

}  // namespace gpipm::sorting
