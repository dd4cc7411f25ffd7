#include <gtest/gtest.h>

#include <set>

#include "gpipm_sorting/interactive_policy.hpp"
#include "gpipm_sorting/policy.hpp"

using namespace gpipm::sorting;

namespace {

TrackView track(std::uint32_t id, std::vector<double> p, int investigations = 0) {
  TrackView t;
  t.track_id = id;
  t.belief = Eigen::Map<Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  t.investigations = investigations;
  return t;
}

}  // namespace

TEST(Policies, InteractiveSortsTheSurestWhenItPassesTheThreshold) {
  auto p = make_policy("gp_ipm");
  const Decision d = p->choose({track(1, {0.5, 0.5}), track(2, {0.1, 0.9}), track(3, {0.85, 0.15})}, 2);
  EXPECT_EQ(d.kind, Decision::Kind::sort);
  EXPECT_EQ(d.track_id, 2u);
  EXPECT_EQ(d.bin, 1);
}

TEST(Policies, InteractiveInvestigatesTheUncertainByGainPerCost) {
  // Nothing but the belief says anything: looking (cheap) comes first, then isolating, then it is sorted anyway.
  auto p = make_policy("gp_ipm");
  const Decision d = p->choose({track(1, {0.55, 0.45}), track(2, {0.3, 0.7}), track(3, {0.65, 0.35})}, 2);
  EXPECT_EQ(d.kind, Decision::Kind::look);
  EXPECT_EQ(d.track_id, 1u);  // the least certain gains most
  TrackView looked = track(1, {0.55, 0.45});
  looked.looks = 1;
  const Decision next = p->choose({looked}, 2);
  EXPECT_EQ(next.kind, Decision::Kind::isolate);
  looked.investigations = 2;
  TrackView spent = track(2, {0.3, 0.7}, 2);
  spent.looks = 1;
  const Decision last = p->choose({looked, spent}, 2);
  EXPECT_EQ(last.kind, Decision::Kind::sort);
  EXPECT_EQ(last.track_id, 2u);  // every budget spent: the surest is sorted
  // An investigation that is not worth its cost is not made.
  PolicyOptions o;
  o.min_gain_per_cost = 10;
  EXPECT_EQ(make_policy("gp_ipm", o)->choose({track(1, {0.55, 0.45})}, 2).kind, Decision::Kind::sort);
}

namespace {

PolicyOptions with_sizes() {
  auto sizes = std::make_shared<CategorySizes>();
  sizes->add("mug", {0.12, 0.09, 0.08});
  sizes->add("mug", {0.10, 0.08, 0.07});
  sizes->add("bottle", {0.30, 0.08, 0.08});
  PolicyOptions o;
  o.sizes = sizes;
  o.class_names = {"mug", "bottle"};
  return o;
}

}  // namespace

TEST(Policies, ASegmentTooBigForItsCategoryIsIsolatedNotSorted) {
  const PolicyOptions o = with_sizes();
  TrackView merged = track(1, {0.9, 0.1});  // "mug 0.9" but as long as a mug and a bottle side by side
  merged.extents = {0.22, 0.10, 0.12};
  const TrackAssessment a = assess(merged, o);
  EXPECT_GT(a.merged, 0.5);
  EXPECT_LT(a.right_bin, 0.5);
  EXPECT_NE(a.evidence.find("mug"), std::string::npos) << a.evidence;
  const Decision d = make_policy("gp_ipm", o)->choose({merged}, 2);
  EXPECT_EQ(d.kind, Decision::Kind::isolate);
  EXPECT_NE(d.reason.find("size"), std::string::npos) << d.reason;
  // The same belief on a segment of a mug's size is sorted.
  TrackView whole = merged;
  whole.extents = {0.11, 0.09, 0.08};
  EXPECT_EQ(make_policy("gp_ipm", o)->choose({whole}, 2).kind, Decision::Kind::sort);
  // Greedy never asks.
  EXPECT_EQ(make_policy("greedy", o)->choose({merged}, 2).kind, Decision::Kind::sort);
}

TEST(Policies, ASegmentTooSmallForItsCategoryIsLookedAtAgain) {
  const PolicyOptions o = with_sizes();
  TrackView part = track(1, {0.1, 0.9});  // "bottle 0.9", but only its top shows
  part.extents = {0.09, 0.07, 0.05};
  const TrackAssessment a = assess(part, o);
  EXPECT_GT(a.partial, 0.5);
  EXPECT_GT(a.look_gain / o.look_cost, a.isolate_gain / o.isolate_cost);
  EXPECT_EQ(make_policy("gp_ipm", o)->choose({part}, 2).kind, Decision::Kind::look);
}

TEST(Policies, TracksThatRanIntoEachOtherAreDoubted) {
  TrackView t = track(1, {0.95, 0.05});
  EXPECT_EQ(make_policy("gp_ipm")->choose({t}, 2).kind, Decision::Kind::sort);
  t.merges = 1;
  const TrackAssessment a = assess(t, {});
  EXPECT_NE(a.evidence.find("overlaps another track"), std::string::npos);
  EXPECT_EQ(make_policy("gp_ipm")->choose({t}, 2).kind, Decision::Kind::isolate);
}

TEST(Policies, GreedyNeverInvestigatesAndRandomUsesEveryBin) {
  auto g = make_policy("greedy");
  const Decision d = g->choose({track(1, {0.55, 0.45}), track(2, {0.4, 0.6})}, 2);
  EXPECT_EQ(d.kind, Decision::Kind::sort);
  EXPECT_EQ(d.track_id, 2u);
  PolicyOptions o;
  o.seed = 3;
  auto r = make_policy("random", o);
  std::set<int> bins;
  std::set<std::uint32_t> tracks;
  for (int i = 0; i < 200; ++i) {
    const Decision x = r->choose({track(1, {1, 0, 0}), track(2, {1, 0, 0})}, 3);
    bins.insert(x.bin);
    tracks.insert(x.track_id);
  }
  EXPECT_EQ(bins.size(), 3u);
  EXPECT_EQ(tracks.size(), 2u);
}

TEST(Policies, EmptyTableAndUnknownNames) {
  EXPECT_EQ(make_policy("gp_ipm")->choose({}, 3).kind, Decision::Kind::none);
  try {
    make_policy("clever");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gp_ipm, svm, greedy, random"), std::string::npos);
  }
}

// Open set: the classifier appends an "unknown" class (index 2 here), fused over views like the others.
TEST(Policies, AnObjectMostLikelyUnknownIsSetAsideNotSortedIntoAKnownBin) {
  PolicyOptions o;
  o.unknown_bin = 2;
  auto p = make_policy("gp_ipm", o);
  const Decision d = p->choose({track(1, {0.05, 0.05, 0.9}), track(2, {0.5, 0.2, 0.3})}, 3);
  EXPECT_EQ(d.kind, Decision::Kind::sort);
  EXPECT_EQ(d.track_id, 1u);
  EXPECT_EQ(d.bin, 2);
  EXPECT_NE(d.reason.find("set aside"), std::string::npos) << d.reason;
  // Unsure whether it is unknown: look again first; investigated enough, it goes where its belief points.
  const Decision look = p->choose({track(1, {0.3, 0.1, 0.6})}, 3);
  EXPECT_EQ(look.kind, Decision::Kind::look);
  TrackView spent = track(1, {0.3, 0.1, 0.6}, 2);
  spent.looks = 1;
  const Decision after = p->choose({spent}, 3);
  EXPECT_EQ(after.kind, Decision::Kind::sort);
  EXPECT_EQ(after.bin, 2);
  auto g = make_policy("greedy", o);
  EXPECT_EQ(g->choose({track(1, {0.3, 0.1, 0.6})}, 3).bin, 2);
  // A known object is sorted into its bin as before, and a closed-set policy never says "set aside".
  EXPECT_EQ(p->choose({track(3, {0.9, 0.05, 0.05})}, 3).bin, 0);
  const Decision closed = make_policy("gp_ipm")->choose({track(1, {0.05, 0.05, 0.9})}, 3);
  EXPECT_EQ(closed.reason.find("set aside"), std::string::npos) << closed.reason;
}
