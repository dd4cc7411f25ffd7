#include <gtest/gtest.h>

#include <set>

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

TEST(Policies, InteractiveIsolatesTheLeastCertainOtherwise) {
  auto p = make_policy("gp_ipm");
  const Decision d = p->choose({track(1, {0.55, 0.45}), track(2, {0.3, 0.7}), track(3, {0.65, 0.35})}, 2);
  EXPECT_EQ(d.kind, Decision::Kind::isolate);
  EXPECT_EQ(d.track_id, 1u);
  // Once investigated enough it is no longer picked; when none is left the surest is sorted after all.
  const Decision next = p->choose({track(1, {0.55, 0.45}, 2), track(2, {0.3, 0.7}, 2)}, 2);
  EXPECT_EQ(next.kind, Decision::Kind::sort);
  EXPECT_EQ(next.track_id, 2u);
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
  EXPECT_EQ(look.kind, Decision::Kind::isolate);
  const Decision after = p->choose({track(1, {0.3, 0.1, 0.6}, 2)}, 3);
  EXPECT_EQ(after.kind, Decision::Kind::sort);
  EXPECT_EQ(after.bin, 2);
  auto g = make_policy("greedy", o);
  EXPECT_EQ(g->choose({track(1, {0.3, 0.1, 0.6})}, 3).bin, 2);
  // A known object is sorted into its bin as before, and a closed-set policy never says "set aside".
  EXPECT_EQ(p->choose({track(3, {0.9, 0.05, 0.05})}, 3).bin, 0);
  const Decision closed = make_policy("gp_ipm")->choose({track(1, {0.05, 0.05, 0.9})}, 3);
  EXPECT_EQ(closed.reason.find("set aside"), std::string::npos) << closed.reason;
}
