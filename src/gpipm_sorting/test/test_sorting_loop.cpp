#include <gtest/gtest.h>

#include "gpipm_sorting/sorting_loop.hpp"
#include "test_tracks.hpp"

using namespace gpipm::sorting;
using gpipm::sorting::test_data::track;

namespace {

// The interactive policy without looks unless asked: the loop's counts are the subject here, not the policy's choice.
PolicyOptions isolating() {
  PolicyOptions po;
  po.max_looks = 0;
  return po;
}

SortingLoop loop(LoopOptions o = {}, PolicyOptions po = isolating()) { return SortingLoop(make_policy("gp_ipm", po), o); }

}  // namespace

TEST(SortingLoop, ObservesActsAndFinishesWhenTheTableIsSeenEmptyTwice) {
  SortingLoop l = loop();
  LoopStep s = l.start();
  ASSERT_EQ(s.kind, LoopStep::Kind::observe);
  EXPECT_EQ(s.cycle, 1);
  s = l.on_view({track(1, 0.95)}, 2);
  ASSERT_EQ(s.kind, LoopStep::Kind::act);
  EXPECT_EQ(s.decision.kind, Decision::Kind::sort);
  EXPECT_EQ(s.decision.bin, 0);
  s = l.on_result({true, false});
  EXPECT_EQ(s.kind, LoopStep::Kind::observe);
  EXPECT_EQ(s.cycle, 2);
  EXPECT_EQ(l.sorted(), 1);
  // One empty view may be a missed one: look again; the second in a row ends the session.
  s = l.on_view({}, 2);
  EXPECT_EQ(s.kind, LoopStep::Kind::observe);
  EXPECT_EQ(s.decision.kind, Decision::Kind::none);
  s = l.on_view({}, 2);
  EXPECT_EQ(s.kind, LoopStep::Kind::finish);
  EXPECT_EQ(l.state(), SortingLoop::State::finished);
  EXPECT_NE(l.finish_reason().find("empty"), std::string::npos);
}

TEST(SortingLoop, AnEmptyViewBetweenTwoFullOnesDoesNotEndTheSession) {
  SortingLoop l = loop();
  l.start();
  EXPECT_EQ(l.on_view({}, 2).kind, LoopStep::Kind::observe);
  EXPECT_EQ(l.on_view({track(1, 0.9)}, 2).kind, LoopStep::Kind::act);
  EXPECT_EQ(l.on_result({true, false}).kind, LoopStep::Kind::observe);
  EXPECT_EQ(l.on_view({}, 2).kind, LoopStep::Kind::observe);  // the count started again
}

TEST(SortingLoop, StopsAtTheCycleLimit) {
  LoopOptions o;
  o.max_cycles = 2;
  SortingLoop l = loop(o);
  l.start();
  l.on_view({track(1, 0.9)}, 2);
  l.on_result({true, false});
  l.on_view({track(2, 0.9)}, 2);
  const LoopStep s = l.on_result({true, false});
  EXPECT_EQ(s.kind, LoopStep::Kind::finish);
  EXPECT_NE(s.reason.find("cycle limit 2"), std::string::npos);
}

TEST(SortingLoop, ATrackRefusedTwiceIsNotOfferedAgainUnlessTheOperatorNamedIt) {
  SortingLoop l = loop();
  l.start();
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(l.on_view({track(7, 0.9), track(8, 0.85)}, 2).decision.track_id, 7u);
    l.on_result({false, false});  // nothing there to grasp
  }
  EXPECT_TRUE(l.refused(7));  // a driver leaves it out of what it reports as seen, too
  EXPECT_FALSE(l.refused(8));
  EXPECT_EQ(l.on_view({track(7, 0.9), track(8, 0.85)}, 2).decision.track_id, 8u);
  l.on_result({false, true});  // refused, but the operator said what it is: it is real
  EXPECT_EQ(l.on_view({track(8, 0.85)}, 2).decision.track_id, 8u);
}

TEST(SortingLoop, CountsLooksForThePolicy) {
  PolicyOptions po;
  po.max_investigations = 0;
  po.max_looks = 1;
  SortingLoop l = loop({}, po);
  l.start();
  ASSERT_EQ(l.on_view({track(3, 0.6)}, 2).decision.kind, Decision::Kind::look);
  l.on_result({true, false});
  EXPECT_EQ(l.looks(3), 1);
  EXPECT_EQ(l.isolations(3), 0);
  EXPECT_EQ(l.on_view({track(3, 0.6)}, 2).decision.kind, Decision::Kind::sort);
}

TEST(SortingLoop, CountsIsolationsForThePolicy) {
  PolicyOptions po = isolating();
  po.max_investigations = 1;
  SortingLoop l = loop({}, po);
  l.start();
  LoopStep s = l.on_view({track(3, 0.6)}, 2);
  ASSERT_EQ(s.decision.kind, Decision::Kind::isolate);
  l.on_result({true, false});
  EXPECT_EQ(l.isolations(3), 1);
  // Isolated as often as allowed: now it is sorted, however unsure.
  s = l.on_view({track(3, 0.6)}, 2);
  EXPECT_EQ(s.decision.kind, Decision::Kind::sort);
}

TEST(SortingLoop, RoundsStartAfreshAndRefuseCallsOutOfOrder) {
  LoopOptions o;
  o.rounds = 2;
  o.empty_views = 1;
  SortingLoop l = loop(o);
  EXPECT_THROW(l.on_view({}, 2), std::logic_error);
  l.start();
  EXPECT_THROW(l.on_result({true, false}), std::logic_error);
  l.on_view({track(3, 0.6)}, 2);
  l.on_result({true, false});
  EXPECT_EQ(l.isolations(3), 1);
  LoopStep s = l.on_view({}, 2);
  ASSERT_EQ(s.kind, LoopStep::Kind::next_round);
  s = l.begin_round();
  EXPECT_EQ(s.kind, LoopStep::Kind::observe);
  EXPECT_EQ(s.round, 2);
  EXPECT_EQ(l.isolations(3), 0);
  EXPECT_EQ(l.on_view({}, 2).kind, LoopStep::Kind::finish);
  EXPECT_THROW(SortingLoop(nullptr, {}), std::invalid_argument);
}
