#include "gpipm_sorting/interactive_policy.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace gpipm::sorting {

namespace {

// The right-bin chance of a whole object seen plainly: what an investigation can at best bring a doubtful
// segment to (about the classifier's accuracy on single views).
constexpr double kWholeObject = 0.85;

// 1 - (1 - a)(1 - b): two independent reasons for the same doubt.
double either(double a, double b) { return 1.0 - (1.0 - a) * (1.0 - b); }

void add_evidence(std::string& text, const std::string& what) { text += (text.empty() ? "" : ", ") + what; }

void judge_size(const TrackView& t, const PolicyOptions& o, TrackAssessment& a) {
  const int label = t.label();
  if (!o.sizes || label < 0 || label >= static_cast<int>(o.class_names.size())) return;
  const std::string& category = o.class_names[static_cast<std::size_t>(label)];
  const SizeJudgement j = o.sizes->judge(category, t.extents);
  if (j.oversize > o.oversize_limit) {
    a.merged = either(a.merged, std::min(0.9, 0.5 + (j.oversize - o.oversize_limit)));
    add_evidence(a.evidence, fmt::format("{:.1f}x a {}'s size", j.oversize, category));
  }
  if (j.undersize > 0 && j.undersize < o.undersize_limit) {
    a.partial = either(a.partial, 0.6);
    add_evidence(a.evidence, fmt::format("{:.0f} % of the smallest {}", 100 * j.undersize, category));
  }
}

}  // namespace

TrackAssessment assess(const TrackView& t, const PolicyOptions& o) {
  TrackAssessment a;
  a.confidence = t.confidence();
  a.novelty = t.novelty;
  if (o.segment_doubts) judge_size(t, o, a);
  if (o.segment_doubts && t.merges > 0) {
    a.merged = either(a.merged, 0.5);
    add_evidence(a.evidence, "overlaps another track");
  }
  if (o.segment_doubts && t.splits > 0) {
    a.merged = either(a.merged, 0.3);
    add_evidence(a.evidence, "came as several segments");
  }
  if (t.novelty > 0.5) add_evidence(a.evidence, fmt::format("unlike the training views (novelty {:.2f})", t.novelty));
  a.right_bin = a.confidence * (1.0 - a.merged) * (1.0 - 0.5 * a.partial);
  const double shortfall = std::max(0.0, kWholeObject - a.right_bin), unsure = 1.0 - a.confidence;
  // Isolating separates what a segment merged and turns the object; looking shows what was hidden and another side,
  // but leaves touching objects touching.
  a.isolate_gain = a.merged * shortfall + (1.0 - a.merged) * 0.25 * unsure;
  a.look_gain = a.partial * 0.7 * shortfall + a.merged * 0.2 * shortfall + 0.35 * unsure * (0.5 + t.novelty);
  return a;
}

InteractivePolicy::InteractivePolicy(std::string name, PolicyOptions options)
    : name_(std::move(name)), options_(std::move(options)) {}

namespace {

struct Candidate {
  const TrackView* track = nullptr;
  TrackAssessment assessment;
  Decision::Kind kind = Decision::Kind::none;
  double gain_per_cost = 0;
};

std::string describe(const TrackAssessment& a) {
  std::string s = fmt::format("confidence {:.2f}, novelty {:.2f}", a.confidence, a.novelty);
  if (a.right_bin < a.confidence - 1e-9) s += fmt::format(", right-bin chance {:.2f}", a.right_bin);
  if (!a.evidence.empty()) s += " (" + a.evidence + ")";
  return s;
}

}  // namespace

Decision InteractivePolicy::choose(const std::vector<TrackView>& tracks, int) {
  if (tracks.empty()) return {Decision::Kind::none, 0, -1, "the table is empty"};
  Candidate best_sort, best_investigation;
  for (const TrackView& t : tracks) {
    const TrackAssessment a = assess(t, options_);
    if (!best_sort.track || a.right_bin > best_sort.assessment.right_bin) best_sort = {&t, a, Decision::Kind::sort, 0};
    const auto consider = [&](Decision::Kind kind, double gain, double cost, bool allowed) {
      if (!allowed || cost <= 0) return;
      if (gain / cost > best_investigation.gain_per_cost) best_investigation = {&t, a, kind, gain / cost};
    };
    consider(Decision::Kind::isolate, a.isolate_gain, options_.isolate_cost, t.investigations < options_.max_investigations);
    consider(Decision::Kind::look, a.look_gain, options_.look_cost, t.looks < options_.max_looks);
  }
  const TrackAssessment& s = best_sort.assessment;
  if (s.right_bin >= options_.confidence_threshold)
    return sort_decision(*best_sort.track, describe(s) + fmt::format(" >= threshold {:.2f}", options_.confidence_threshold),
                         options_.unknown_bin);
  if (best_investigation.track && best_investigation.gain_per_cost >= options_.min_gain_per_cost) {
    const bool isolate = best_investigation.kind == Decision::Kind::isolate;
    Decision d{best_investigation.kind, best_investigation.track->track_id, -1,
               fmt::format("{}: {} (expected gain {:.2f} per cost)", describe(best_investigation.assessment),
                           isolate ? "isolate and look again" : "look again from another side",
                           best_investigation.gain_per_cost)};
    d.restart_belief = isolate && best_investigation.assessment.merged >= 0.5;
    return d;
  }
  return sort_decision(*best_sort.track,
                       describe(s) + ": below the threshold, but no investigation is worth its cost any more: sort the best",
                       options_.unknown_bin);
}

}  // namespace gpipm::sorting
