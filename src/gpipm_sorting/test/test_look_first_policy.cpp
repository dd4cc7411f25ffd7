#include <gtest/gtest.h>

#include <stdexcept>

#include "gpipm_sorting/look_first_policy.hpp"
#include "gpipm_sorting/sorting_loop.hpp"
#include "test_tracks.hpp"

using namespace gpipm::sorting;
using gpipm::sorting::test_data::track;

namespace {

// Sorts the first track when it is sure of it, else isolates it: the wrapper's behaviour alone, whatever the
// project's policies choose.
class SortOrIsolate : public Policy {
 public:
  std::string name() const override { return "sort_or_isolate"; }
  Decision choose(const std::vector<TrackView>& tracks, int) override {
    Decision d;
    if (tracks.empty()) return d;
    d.track_id = tracks.front().track_id;
    d.kind = tracks.front().confidence() > 0.9 ? Decision::Kind::sort : Decision::Kind::isolate;
    d.bin = d.kind == Decision::Kind::sort ? tracks.front().label() : -1;
    d.reason = "test";
    return d;
  }
};

std::unique_ptr<Policy> looking(int max_looks) {
  return look_before_isolating(std::make_unique<SortOrIsolate>(), max_looks);
}

}  // namespace

TEST(LookFirstPolicy, LooksAtAnUncertainTrackBeforeIsolatingIt) {
  // Driven by the loop, which counts the looks: one look, then the wrapped policy's isolation.
  SortingLoop loop(looking(1), LoopOptions{});
  loop.start();
  LoopStep s = loop.on_view({track(4, 0.55)}, 2);
  ASSERT_EQ(s.kind, LoopStep::Kind::act);
  EXPECT_EQ(s.decision.kind, Decision::Kind::look);
  EXPECT_EQ(s.decision.track_id, 4u);
  loop.on_result({true, false});
  EXPECT_EQ(loop.looks(4), 1);
  s = loop.on_view({track(4, 0.55)}, 2);
  ASSERT_EQ(s.kind, LoopStep::Kind::act);
  EXPECT_EQ(s.decision.kind, Decision::Kind::isolate);
}

TEST(LookFirstPolicy, LeavesSortingAndZeroLooksAlone) {
  auto sure = looking(2);
  EXPECT_EQ(sure->choose({track(1, 0.95)}, 2).kind, Decision::Kind::sort);
  EXPECT_EQ(sure->name(), "sort_or_isolate");
  EXPECT_EQ(looking(0)->choose({track(1, 0.55)}, 2).kind, Decision::Kind::isolate);
}

TEST(LookFirstPolicy, RefusesNoPolicyAndNegativeLooks) {
  EXPECT_THROW(look_before_isolating(nullptr, 1), std::invalid_argument);
  EXPECT_THROW(looking(-1), std::invalid_argument);
}
