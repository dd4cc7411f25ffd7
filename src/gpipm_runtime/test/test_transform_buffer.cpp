#include "gpipm/transform_buffer.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

namespace {

using gpipm::StampedTransform;
using gpipm::Time;
using gpipm::TransformBuffer;
using gpipm::TransformError;
using Reason = gpipm::TransformError::Reason;

constexpr double kPi = 3.14159265358979323846;

Time at(double s) { return Time::from_seconds(s); }

StampedTransform make(const std::string& parent, const std::string& child, double stamp_s,
                      const Eigen::Vector3d& translation, double yaw = 0.0) {
  StampedTransform t;
  t.parent = parent;
  t.child = child;
  t.stamp = at(stamp_s);
  t.transform = Eigen::Translation3d(translation) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  return t;
}

double yaw_of(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d r = t.linear();
  return std::atan2(r(1, 0), r(0, 0));
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

template <typename F>
TransformError expect_transform_error(F&& f) {
  try {
    f();
  } catch (const TransformError& e) {
    return e;
  }
  ADD_FAILURE() << "expected TransformError";
  return TransformError(Reason::InvalidTransform, "none");
}

// world --static(1,0,0)--> a --dynamic [1 s: 0, yaw 0 .. 3 s: (2,0,0), yaw 90°]--> b --static(0,1,0)--> c
// world --static(0,0,5)--> d
class ChainTest : public ::testing::Test {
 protected:
  void SetUp() override {
    buffer.set_transform(make("world", "a", 0, {1, 0, 0}), "static_pub", true);
    buffer.set_transform(make("a", "b", 1, {0, 0, 0}, 0.0), "odom", false);
    buffer.set_transform(make("a", "b", 3, {2, 0, 0}, kPi / 2), "odom", false);
    buffer.set_transform(make("b", "c", 0, {0, 1, 0}), "static_pub", true);
    buffer.set_transform(make("world", "d", 0, {0, 0, 5}), "static_pub", true);
  }
  TransformBuffer buffer;
};

TEST_F(ChainTest, InterpolatesHalfway) {
  const StampedTransform t = buffer.lookup("a", "b", at(2));
  EXPECT_EQ(t.parent, "a");
  EXPECT_EQ(t.child, "b");
  EXPECT_EQ(t.stamp, at(2));
  EXPECT_NEAR(t.transform.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(t.transform.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(yaw_of(t.transform), kPi / 4, 1e-12);

  // A quarter of the way: translation and angle scale linearly (slerp about a fixed axis).
  const StampedTransform q = buffer.lookup("a", "b", at(1.5));
  EXPECT_NEAR(q.transform.translation().x(), 0.5, 1e-12);
  EXPECT_NEAR(yaw_of(q.transform), kPi / 8, 1e-12);
}

TEST_F(ChainTest, ExactlyAtAStampReturnsThatSample) {
  const StampedTransform t = buffer.lookup("a", "b", at(3));
  EXPECT_NEAR(t.transform.translation().x(), 2.0, 1e-15);
  EXPECT_NEAR(yaw_of(t.transform), kPi / 2, 1e-15);
  const StampedTransform first = buffer.lookup("a", "b", at(1));
  EXPECT_TRUE(first.transform.isApprox(Eigen::Isometry3d::Identity(), 1e-15));
}

TEST_F(ChainTest, ComposesStaticAndDynamicLinks) {
  const StampedTransform t = buffer.lookup("world", "c", at(2));
  // c's origin: world->a (1,0,0), a->b (1,0,0) rotated 45°, b->c (0,1,0) seen through that rotation.
  const Eigen::Vector3d origin = t.transform * Eigen::Vector3d::Zero();
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(origin.x(), 2.0 - s, 1e-12);
  EXPECT_NEAR(origin.y(), s, 1e-12);
  EXPECT_NEAR(origin.z(), 0.0, 1e-12);
  EXPECT_NEAR(yaw_of(t.transform), kPi / 4, 1e-12);
}

TEST_F(ChainTest, InverseDirection) {
  const StampedTransform down = buffer.lookup("world", "c", at(2));
  const StampedTransform up = buffer.lookup("c", "world", at(2));
  EXPECT_EQ(up.parent, "c");
  EXPECT_EQ(up.child, "world");
  EXPECT_TRUE((up.transform * down.transform).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
  // The world origin seen from c.
  const Eigen::Vector3d p = up.transform * Eigen::Vector3d::Zero();
  const Eigen::Vector3d expected = down.transform.inverse() * Eigen::Vector3d::Zero();
  EXPECT_TRUE(p.isApprox(expected, 1e-12));
}

TEST_F(ChainTest, BetweenTwoBranches) {
  const StampedTransform t = buffer.lookup("d", "c", at(2));
  const Eigen::Vector3d origin = t.transform * Eigen::Vector3d::Zero();
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(origin.x(), 2.0 - s, 1e-12);
  EXPECT_NEAR(origin.y(), s, 1e-12);
  EXPECT_NEAR(origin.z(), -5.0, 1e-12);
  // And the other way round.
  const StampedTransform back = buffer.lookup("c", "d", at(2));
  EXPECT_TRUE((back.transform * t.transform).isApprox(Eigen::Isometry3d::Identity(), 1e-12));
}

TEST_F(ChainTest, SameFrameIsIdentity) {
  const StampedTransform t = buffer.lookup("c", "c", at(7));
  EXPECT_TRUE(t.transform.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_EQ(t.stamp, at(7));
}

TEST_F(ChainTest, StaticOnlyPathsWorkAtAnyTime) {
  EXPECT_NO_THROW(buffer.lookup("world", "d", at(-100)));
  EXPECT_NO_THROW(buffer.lookup("b", "c", at(1e6)));
  const StampedTransform latest = buffer.lookup("world", "d", Time{});
  EXPECT_EQ(latest.stamp, Time{});  // all static: no time involved
  EXPECT_NEAR(latest.transform.translation().z(), 5.0, 1e-15);
}

TEST_F(ChainTest, LatestCommonTime) {
  EXPECT_EQ(buffer.lookup("world", "c", Time{}).stamp, at(3));
  // A second dynamic link that lags behind: its newest stamp bounds the common time.
  buffer.set_transform(make("world", "e", 0.5, {0, 0, 0}), "slow", false);
  buffer.set_transform(make("world", "e", 2.5, {0, 0, 1}), "slow", false);
  const StampedTransform t = buffer.lookup("e", "c", Time{});
  EXPECT_EQ(t.stamp, at(2.5));
  // At 2.5 s a->b is 3/4 of the way: x = 1.5, yaw 67.5°.
  const StampedTransform ab = buffer.lookup("a", "b", at(2.5));
  EXPECT_NEAR(ab.transform.translation().x(), 1.5, 1e-12);
  const Eigen::Vector3d expected = buffer.lookup("e", "c", at(2.5)).transform * Eigen::Vector3d::Zero();
  EXPECT_TRUE((t.transform * Eigen::Vector3d::Zero()).isApprox(expected, 1e-12));
  // Links that are not on the path do not matter.
  EXPECT_EQ(buffer.lookup("a", "b", Time{}).stamp, at(3));
}

TEST_F(ChainTest, ExtrapolationIntoTheFuture) {
  const TransformError e = expect_transform_error([&] { buffer.lookup("world", "c", at(4)); });
  EXPECT_EQ(e.reason(), Reason::ExtrapolationFuture);
  const std::string msg = e.what();
  EXPECT_TRUE(contains(msg, "'world'")) << msg;
  EXPECT_TRUE(contains(msg, "'c'")) << msg;
  EXPECT_TRUE(contains(msg, "4.000000000")) << msg;
  EXPECT_TRUE(contains(msg, "extrapolation into the future")) << msg;
  EXPECT_TRUE(contains(msg, "from 1.000000000 to 3.000000000")) << msg;
  EXPECT_TRUE(contains(msg, "'odom'")) << msg;
}

TEST_F(ChainTest, ExtrapolationIntoThePast) {
  const TransformError e = expect_transform_error([&] { buffer.lookup("c", "world", at(0.5)); });
  EXPECT_EQ(e.reason(), Reason::ExtrapolationPast);
  const std::string msg = e.what();
  EXPECT_TRUE(contains(msg, "extrapolation into the past")) << msg;
  EXPECT_TRUE(contains(msg, "0.500000000")) << msg;
  EXPECT_TRUE(contains(msg, "from 1.000000000 to 3.000000000")) << msg;
}

TEST_F(ChainTest, ErrorAboveTheCommonAncestorDoesNotMatter) {
  // c -> b -> a: the dynamic a->b link is below the common ancestor b, so any time works for b <- c.
  buffer.set_transform(make("c", "e", 0, {1, 0, 0}), "static_pub", true);
  EXPECT_NO_THROW(buffer.lookup("b", "e", at(100)));
  EXPECT_NO_THROW(buffer.lookup("e", "b", at(100)));
}

TEST_F(ChainTest, NoPathNamesBothRoots) {
  buffer.set_transform(make("island", "rock", 0, {0, 0, 0}), "other", true);
  const TransformError e = expect_transform_error([&] { buffer.lookup("rock", "c", at(2)); });
  EXPECT_EQ(e.reason(), Reason::NoPath);
  const std::string msg = e.what();
  EXPECT_TRUE(contains(msg, "rooted at 'world'")) << msg;
  EXPECT_TRUE(contains(msg, "rooted at 'island'")) << msg;
  const TransformError latest = expect_transform_error([&] { buffer.lookup("rock", "c", Time{}); });
  EXPECT_EQ(latest.reason(), Reason::NoPath);
  EXPECT_TRUE(contains(latest.what(), "'island'")) << latest.what();
}

TEST_F(ChainTest, UnknownFrameListsKnownFrames) {
  const TransformError e = expect_transform_error([&] { buffer.lookup("map", "c", at(2)); });
  EXPECT_EQ(e.reason(), Reason::UnknownFrame);
  const std::string msg = e.what();
  EXPECT_TRUE(contains(msg, "unknown frame 'map'")) << msg;
  EXPECT_TRUE(contains(msg, "'a', 'b', 'c', 'd', 'world'")) << msg;
  std::string why;
  EXPECT_FALSE(buffer.can_transform("c", "nowhere", at(2), &why));
  EXPECT_TRUE(contains(why, "unknown frame 'nowhere'")) << why;
}

TEST_F(ChainTest, CanTransform) {
  std::string why = "stale";
  EXPECT_TRUE(buffer.can_transform("world", "c", at(2), &why));
  EXPECT_TRUE(why.empty());
  EXPECT_TRUE(buffer.can_transform("world", "c", Time{}));
  EXPECT_FALSE(buffer.can_transform("world", "c", at(10), &why));
  EXPECT_TRUE(contains(why, "future")) << why;
}

TEST_F(ChainTest, FramesAndYaml) {
  EXPECT_EQ(buffer.frames(), (std::vector<std::string>{"a", "b", "c", "d", "world"}));
  const std::string yaml = buffer.to_yaml();
  EXPECT_TRUE(contains(yaml, "cache_time: 10.000000000\n")) << yaml;
  EXPECT_TRUE(contains(yaml, "  - name: \"b\"\n    parent: \"a\"\n    authority: \"odom\"\n    static: false\n"
                             "    samples: 2\n    oldest_stamp: 1.000000000\n    latest_stamp: 3.000000000\n"))
      << yaml;
  EXPECT_TRUE(contains(yaml, "  - name: \"world\"\n    parent: null\n")) << yaml;
  EXPECT_TRUE(contains(yaml, "  - name: \"c\"\n    parent: \"b\"\n    authority: \"static_pub\"\n    static: true\n"))
      << yaml;
}

TEST_F(ChainTest, ClearForgetsEverything) {
  buffer.clear();
  EXPECT_TRUE(buffer.frames().empty());
  EXPECT_EQ(buffer.to_yaml(), "cache_time: 10.000000000\nframes: []\n");
  const TransformError e = expect_transform_error([&] { buffer.lookup("a", "b", at(2)); });
  EXPECT_TRUE(contains(e.what(), "known frames: none")) << e.what();
}

TEST(TransformBuffer, RejectsBadTransforms) {
  TransformBuffer buffer;
  auto e = expect_transform_error([&] { buffer.set_transform(make("", "b", 0, {0, 0, 0}), "pub1", false); });
  EXPECT_EQ(e.reason(), Reason::InvalidTransform);
  EXPECT_TRUE(contains(e.what(), "empty parent")) << e.what();
  EXPECT_TRUE(contains(e.what(), "'pub1'")) << e.what();
  e = expect_transform_error([&] { buffer.set_transform(make("a", "", 0, {0, 0, 0}), "pub1", false); });
  EXPECT_TRUE(contains(e.what(), "empty child")) << e.what();
  e = expect_transform_error([&] { buffer.set_transform(make("a", "a", 0, {0, 0, 0}), "pub1", false); });
  EXPECT_TRUE(contains(e.what(), "same frame")) << e.what();

  const double nan = std::numeric_limits<double>::quiet_NaN();
  e = expect_transform_error([&] { buffer.set_transform(make("a", "b", 0, {nan, 0, 0}), "pub1", false); });
  EXPECT_TRUE(contains(e.what(), "non-finite")) << e.what();
  e = expect_transform_error([&] {
    buffer.set_transform(make("a", "b", 0, {std::numeric_limits<double>::infinity(), 0, 0}), "pub1", true);
  });
  EXPECT_TRUE(contains(e.what(), "non-finite")) << e.what();

  StampedTransform scaled = make("a", "b", 0, {0, 0, 0});
  scaled.transform.linear() *= 2.0;
  e = expect_transform_error([&] { buffer.set_transform(scaled, "pub1", false); });
  EXPECT_TRUE(contains(e.what(), "not a rotation")) << e.what();
  StampedTransform mirrored = make("a", "b", 0, {0, 0, 0});
  mirrored.transform.linear()(2, 2) = -1.0;
  e = expect_transform_error([&] { buffer.set_transform(mirrored, "pub1", false); });
  EXPECT_TRUE(contains(e.what(), "not a rotation")) << e.what();

  // Nothing of the rejected transforms was stored.
  EXPECT_TRUE(buffer.frames().empty());
}

TEST(TransformBuffer, StaticAndDynamicDoNotMixForOneFrame) {
  TransformBuffer buffer;
  buffer.set_transform(make("a", "b", 0, {0, 0, 0}), "urdf", true);
  auto e = expect_transform_error([&] { buffer.set_transform(make("a", "b", 1, {0, 0, 0}), "odom", false); });
  EXPECT_TRUE(contains(e.what(), "already has a static transform from authority 'urdf'")) << e.what();
  EXPECT_TRUE(contains(e.what(), "'odom'")) << e.what();
}

TEST(TransformBuffer, RepublishedStampReplacesTheSample) {
  TransformBuffer buffer;
  buffer.set_transform(make("a", "b", 1, {1, 0, 0}), "odom", false);
  buffer.set_transform(make("a", "b", 1, {7, 0, 0}), "odom", false);
  EXPECT_NEAR(buffer.lookup("a", "b", at(1)).transform.translation().x(), 7.0, 1e-15);
  EXPECT_TRUE(contains(buffer.to_yaml(), "samples: 1\n"));
}

TEST(TransformBuffer, OutOfOrderSamplesAreSorted) {
  TransformBuffer buffer;
  buffer.set_transform(make("a", "b", 3, {3, 0, 0}), "odom", false);
  buffer.set_transform(make("a", "b", 1, {1, 0, 0}), "odom", false);
  buffer.set_transform(make("a", "b", 2, {2, 0, 0}), "odom", false);
  EXPECT_NEAR(buffer.lookup("a", "b", at(1.5)).transform.translation().x(), 1.5, 1e-12);
  EXPECT_NEAR(buffer.lookup("a", "b", at(2.5)).transform.translation().x(), 2.5, 1e-12);
}

TEST(TransformBuffer, PrunesRelativeToTheNewestStampPerLink) {
  TransformBuffer buffer(gpipm::seconds(1));
  for (double s : {0.0, 0.5, 1.0, 1.5, 2.0}) buffer.set_transform(make("a", "b", s, {s, 0, 0}), "odom", false);
  // A second link far behind in time keeps its own history.
  for (double s : {0.0, 0.25}) buffer.set_transform(make("a", "slow", s, {0, 0, 0}), "slow_pub", false);

  const std::string yaml = buffer.to_yaml();
  EXPECT_TRUE(contains(yaml, "samples: 3\n    oldest_stamp: 1.000000000\n    latest_stamp: 2.000000000")) << yaml;
  EXPECT_TRUE(contains(yaml, "samples: 2\n    oldest_stamp: 0.000000000\n    latest_stamp: 0.250000000")) << yaml;

  const TransformError e = expect_transform_error([&] { buffer.lookup("a", "b", at(0.5)); });
  EXPECT_EQ(e.reason(), Reason::ExtrapolationPast);
  EXPECT_TRUE(contains(e.what(), "from 1.000000000 to 2.000000000")) << e.what();
  EXPECT_NEAR(buffer.lookup("a", "b", at(1.25)).transform.translation().x(), 1.25, 1e-12);

  // Data older than the window is refused, not silently dropped.
  const TransformError old =
      expect_transform_error([&] { buffer.set_transform(make("a", "b", 0.5, {0, 0, 0}), "odom", false); });
  EXPECT_EQ(old.reason(), Reason::InvalidTransform);
  EXPECT_TRUE(contains(old.what(), "older than the cache window")) << old.what();
}

TEST(TransformBuffer, DynamicReparenting) {
  TransformBuffer buffer;
  buffer.set_transform(make("hand", "cup", 1, {0, 0, 0}), "grasp", false);
  buffer.set_transform(make("hand", "cup", 2, {0, 0, 1}), "grasp", false);
  buffer.set_transform(make("table", "cup", 3, {5, 0, 0}), "grasp", false);
  buffer.set_transform(make("table", "cup", 4, {6, 0, 0}), "grasp", false);

  EXPECT_NEAR(buffer.lookup("hand", "cup", at(1.5)).transform.translation().z(), 0.5, 1e-12);
  EXPECT_NEAR(buffer.lookup("table", "cup", at(3.5)).transform.translation().x(), 5.5, 1e-12);
  // Between the last sample under "hand" and the first under "table" the old parent holds.
  EXPECT_NEAR(buffer.lookup("hand", "cup", at(2.5)).transform.translation().z(), 1.0, 1e-12);
  EXPECT_EQ(expect_transform_error([&] { buffer.lookup("table", "cup", at(2.5)); }).reason(), Reason::NoPath);
  // Latest lookups follow the newest parent.
  EXPECT_EQ(buffer.lookup("table", "cup", Time{}).stamp, at(4));
  EXPECT_TRUE(contains(buffer.to_yaml(), "  - name: \"cup\"\n    parent: \"table\"\n")) << buffer.to_yaml();
}

TEST(TransformBuffer, StaticReparenting) {
  TransformBuffer buffer;
  buffer.set_transform(make("base", "camera", 0, {0, 0, 1}), "urdf", true);
  buffer.set_transform(make("mast", "camera", 0, {0, 0, 2}), "calibration", true);
  EXPECT_NEAR(buffer.lookup("mast", "camera", Time{}).transform.translation().z(), 2.0, 1e-15);
  EXPECT_EQ(expect_transform_error([&] { buffer.lookup("base", "camera", Time{}); }).reason(), Reason::NoPath);
}

TEST(TransformBuffer, LoopIsReportedNotFollowedForever) {
  TransformBuffer buffer;
  buffer.set_transform(make("world", "a", 0, {0, 0, 0}), "x", true);
  buffer.set_transform(make("a", "b", 0, {0, 0, 0}), "x", true);
  buffer.set_transform(make("b", "a", 0, {0, 0, 0}), "x", true);  // re-parents a under b: a <-> b
  auto e = expect_transform_error([&] { buffer.lookup("world", "a", at(1)); });
  EXPECT_EQ(e.reason(), Reason::Loop);
  EXPECT_TRUE(contains(e.what(), "loop")) << e.what();
  e = expect_transform_error([&] { buffer.lookup("world", "a", Time{}); });
  EXPECT_EQ(e.reason(), Reason::Loop);
}

TEST(TransformBuffer, SlerpTakesTheShortWay) {
  TransformBuffer buffer;
  // +170° and -170° are 20° apart; halfway is 180°, not 0°.
  buffer.set_transform(make("a", "b", 0, {0, 0, 0}, 170.0 * kPi / 180.0), "odom", false);
  buffer.set_transform(make("a", "b", 2, {0, 0, 0}, -170.0 * kPi / 180.0), "odom", false);
  EXPECT_NEAR(std::abs(yaw_of(buffer.lookup("a", "b", at(1)).transform)), kPi, 1e-9);
}

TEST(TransformBuffer, ConcurrentWritersAndReaders) {
  TransformBuffer buffer(gpipm::seconds(100));
  buffer.set_transform(make("world", "base", 0, {0, 0, 0}), "urdf", true);
  buffer.set_transform(make("base", "arm", 0, {0, 0, 0}), "odom", false);
  std::atomic<int> failures{0};
  std::thread writer([&] {
    for (int i = 1; i <= 2000; ++i) {
      buffer.set_transform(make("base", "arm", i * 0.01, {i * 0.01, 0, 0}), "odom", false);
    }
  });
  std::thread reader([&] {
    for (int i = 0; i < 2000; ++i) {
      const StampedTransform t = buffer.lookup("world", "arm", Time{});
      // Every link was published with x == stamp, so any consistent snapshot satisfies this.
      if (std::abs(t.transform.translation().x() - t.stamp.seconds()) > 1e-9) ++failures;
    }
  });
  writer.join();
  reader.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(buffer.lookup("world", "arm", Time{}).stamp, at(20));
}

TEST(TransformBuffer, RejectsNegativeCacheTime) {
  EXPECT_THROW(TransformBuffer(gpipm::Duration{-1}), std::invalid_argument);
}

}  // namespace
