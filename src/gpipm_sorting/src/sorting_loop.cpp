#include "gpipm_sorting/sorting_loop.hpp"

#include <stdexcept>
#include <utility>

namespace gpipm::sorting {

SortingLoop::SortingLoop(std::unique_ptr<Policy> policy, LoopOptions options)
    : policy_(std::move(policy)), options_(options) {
  if (!policy_) throw std::invalid_argument("SortingLoop: no policy");
  if (options_.max_cycles < 1 || options_.rounds < 1 || options_.empty_views < 1 || options_.max_refusals < 1)
    throw std::invalid_argument("SortingLoop: max_cycles, rounds, empty_views and max_refusals must be at least 1");
}

LoopStep SortingLoop::start() {
  if (state_ != State::idle) throw std::logic_error("SortingLoop::start: already started");
  return observe();
}

LoopStep SortingLoop::step(LoopStep::Kind kind, Decision decision, std::string reason) const {
  LoopStep s;
  s.kind = kind;
  s.cycle = cycle_;
  s.round = round_;
  s.decision = std::move(decision);
  s.reason = std::move(reason);
  return s;
}

LoopStep SortingLoop::observe() {
  if (cycle_ - round_first_cycle_ >= options_.max_cycles)
    return finish("cycle limit " + std::to_string(options_.max_cycles) + " reached");
  ++cycle_;
  state_ = State::observing;
  return step(LoopStep::Kind::observe);
}

LoopStep SortingLoop::finish(std::string reason) {
  state_ = State::finished;
  finish_reason_ = reason;
  return step(LoopStep::Kind::finish, {}, std::move(reason));
}

int SortingLoop::count(const std::map<std::uint32_t, int>& counts, std::uint32_t id) {
  const auto it = counts.find(id);
  return it == counts.end() ? 0 : it->second;
}
int SortingLoop::isolations(std::uint32_t id) const { return count(isolations_, id); }
int SortingLoop::looks(std::uint32_t id) const { return count(looks_, id); }
bool SortingLoop::refused(std::uint32_t id) const { return count(refusals_, id) >= options_.max_refusals; }

Decision SortingLoop::decide(std::vector<TrackView> tracks, int classes) {
  std::vector<TrackView> offered;
  for (TrackView& t : tracks) {
    if (refused(t.track_id)) continue;
    t.investigations = isolations(t.track_id);
    t.looks = looks(t.track_id);
    offered.push_back(std::move(t));
  }
  return policy_->choose(offered, classes);
}

LoopStep SortingLoop::on_view(std::vector<TrackView> tracks, int classes) {
  if (state_ != State::observing) throw std::logic_error("SortingLoop::on_view: no observation was asked for");
  Decision d = decide(std::move(tracks), classes);
  if (d.kind != Decision::Kind::none) {
    empty_in_a_row_ = 0;
    pending_ = d;
    state_ = State::acting;
    return step(LoopStep::Kind::act, std::move(d));
  }
  // Nothing to act on: a view may miss what is there, so only views in a row mean the table is empty.
  if (++empty_in_a_row_ < options_.empty_views) {
    LoopStep s = observe();
    if (s.kind == LoopStep::Kind::observe) s.decision = std::move(d);
    return s;
  }
  empty_in_a_row_ = 0;
  const std::string why = "the table is empty (seen empty " + std::to_string(options_.empty_views) + " times in a row)";
  if (round_ >= options_.rounds) return finish(why);
  state_ = State::idle;
  return step(LoopStep::Kind::next_round, {}, why);
}

void SortingLoop::record(std::uint32_t track_id, Decision::Kind kind, const ActionOutcome& outcome) {
  if (!outcome.done) {
    if (!outcome.corrected) ++refusals_[track_id];
    return;
  }
  if (kind == Decision::Kind::isolate) ++isolations_[track_id];
  if (kind == Decision::Kind::look) ++looks_[track_id];
  if (kind == Decision::Kind::sort) ++sorted_;
}

LoopStep SortingLoop::on_result(const ActionOutcome& outcome) {
  if (state_ != State::acting) throw std::logic_error("SortingLoop::on_result: no action is pending");
  record(pending_.track_id, pending_.kind, outcome);
  return observe();
}

LoopStep SortingLoop::begin_round() {
  if (state_ != State::idle || cycle_ == 0) throw std::logic_error("SortingLoop::begin_round: no round has ended");
  ++round_;
  round_first_cycle_ = cycle_;
  isolations_.clear();
  looks_.clear();
  refusals_.clear();
  return observe();
}

void SortingLoop::replace_policy(std::unique_ptr<Policy> policy) {
  if (!policy) throw std::invalid_argument("SortingLoop::replace_policy: no policy");
  policy_ = std::move(policy);
}

}  // namespace gpipm::sorting
