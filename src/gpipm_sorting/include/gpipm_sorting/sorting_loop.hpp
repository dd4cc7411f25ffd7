#pragma once
// The perception-action loop of a sorting session as one state machine, without DDS and without a simulator:
// observe, choose with the policy, act, observe again, until the table is seen empty twice or the cycle limit.
// A driver executes what each step asks for and reports back: `gpipm sort evaluate` drives it with the simulated
// camera and operator in one thread (sorting_session.cpp), the SortingCoordinator component with messages, and
// tests with made-up views. What it keeps across cycles: the cycle and round counts, how often each track was
// isolated, looked at again and refused, and the empty views in a row.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gpipm_sorting/policy.hpp"

namespace gpipm::sorting {

struct LoopOptions {
  int max_cycles = 40;   // per round
  int rounds = 1;        // tables to sort one after the other; an empty table starts the next
  int empty_views = 2;   // views in a row with nothing on the table that end a round
  int max_refusals = 2;  // a track refused this often without a correction is not offered again (a phantom)
};

// What the driver does next.
struct LoopStep {
  enum class Kind { observe, act, next_round, finish };
  Kind kind = Kind::observe;
  int cycle = 0;        // the cycle the step belongs to (observe: the one it starts)
  int round = 1;
  Decision decision;    // act: what to do (sort, isolate, look); observe after an empty view: Kind::none and why
  std::string reason;   // next_round, finish: why
};

// How the action the loop asked for went.
struct ActionOutcome {
  bool done = false;       // executed
  bool corrected = false;  // refused by the operator naming the object's category: the track is real
};

class SortingLoop {
 public:
  enum class State { idle, observing, acting, finished };

  // Throws std::invalid_argument for a null policy or options below 1.
  SortingLoop(std::unique_ptr<Policy> policy, LoopOptions options);

  LoopStep start();  // the first observation
  // The tracks on the table in the view the last observe step asked for (their belief and evidence; the loop
  // fills in investigations, looks and leaves out refused ones). Then: act, observe (nothing to act on), next_round
  // or finish. Throws std::logic_error out of order (not observing).
  LoopStep on_view(std::vector<TrackView> tracks, int classes);
  // The result of the act step's action; then observe, or finish at the cycle limit.
  LoopStep on_result(const ActionOutcome& outcome);
  // After next_round: the new table's first observation (the driver laid it). Track ids start again.
  LoopStep begin_round();

  // For a driver that only decides (a replay): the policy's choice on these tracks without a state change, and
  // the recorded result of an action on a track.
  Decision decide(std::vector<TrackView> tracks, int classes);
  void record(std::uint32_t track_id, Decision::Kind kind, const ActionOutcome& outcome);

  // The open set is known only from the first view's class names: the policy can be replaced then.
  void replace_policy(std::unique_ptr<Policy> policy);

  State state() const { return state_; }
  int cycle() const { return cycle_; }
  int round() const { return round_; }
  int sorted() const { return sorted_; }
  const Decision& pending() const { return pending_; }
  const Policy& policy() const { return *policy_; }
  const std::string& finish_reason() const { return finish_reason_; }
  // Per track of this round.
  int isolations(std::uint32_t track_id) const;
  int looks(std::uint32_t track_id) const;
  bool refused(std::uint32_t track_id) const;  // refused max_refusals times without a correction: not offered again

 private:
  LoopStep observe();
  LoopStep finish(std::string reason);
  LoopStep step(LoopStep::Kind kind, Decision decision = {}, std::string reason = {}) const;
  static int count(const std::map<std::uint32_t, int>& counts, std::uint32_t id);

  std::unique_ptr<Policy> policy_;
  LoopOptions options_;
  State state_ = State::idle;
  int cycle_ = 0, round_ = 1, round_first_cycle_ = 0, empty_in_a_row_ = 0, sorted_ = 0;
  Decision pending_;
  std::string finish_reason_;
  std::map<std::uint32_t, int> isolations_, looks_, refusals_;
};

}  // namespace gpipm::sorting
