#include "gpipm/time.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>

namespace {

using gpipm::Duration;
using gpipm::Time;

TEST(Time, DefaultIsZero) {
  EXPECT_EQ(Time{}.nanoseconds, 0);
  EXPECT_TRUE(Time{}.is_zero());
  EXPECT_EQ(Duration{}.nanoseconds, 0);
}

TEST(Time, FromSecondsRoundsToNearestNanosecond) {
  EXPECT_EQ(Time::from_seconds(1.5).nanoseconds, 1'500'000'000);
  EXPECT_EQ(Time::from_seconds(-0.25).nanoseconds, -250'000'000);
  // 0.1 is not exact in binary; rounding (not truncation) must still give 100 ms.
  EXPECT_EQ(Time::from_seconds(0.1).nanoseconds, 100'000'000);
  EXPECT_DOUBLE_EQ(Time{2'250'000'000}.seconds(), 2.25);
  EXPECT_EQ(gpipm::seconds(10).nanoseconds, 10'000'000'000);
  EXPECT_EQ(gpipm::milliseconds(7).nanoseconds, 7'000'000);
}

TEST(Time, FromSecondsRejectsNonFiniteAndHugeValues) {
  EXPECT_THROW(Time::from_seconds(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(Time::from_seconds(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(Duration::from_seconds(1e12), std::invalid_argument);
  try {
    Time::from_seconds(1e300);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("1e+300"), std::string::npos) << e.what();
  }
}

TEST(Time, ArithmeticAndComparisons) {
  const Time t{1'000};
  const Duration d{250};
  EXPECT_EQ((t + d).nanoseconds, 1'250);
  EXPECT_EQ((d + t).nanoseconds, 1'250);
  EXPECT_EQ((t - d).nanoseconds, 750);
  EXPECT_EQ((Time{5'000} - t).nanoseconds, 4'000);
  EXPECT_EQ((d + d).nanoseconds, 500);
  EXPECT_EQ((d - Duration{1'000}).nanoseconds, -750);
  EXPECT_EQ((-d).nanoseconds, -250);
  EXPECT_EQ((d * 4).nanoseconds, 1'000);
  EXPECT_EQ((3 * d).nanoseconds, 750);
  Time u = t;
  u += d;
  u -= Duration{50};
  EXPECT_EQ(u.nanoseconds, 1'200);

  EXPECT_LT(t, t + d);
  EXPECT_LE(t, t);
  EXPECT_GT(t + d, t);
  EXPECT_GE(t, t);
  EXPECT_EQ(t, Time{1'000});
  EXPECT_NE(t, Time{1'001});
  EXPECT_LT(Duration{1}, Duration{2});
  EXPECT_EQ(Duration{3}, Duration{3});
}

TEST(Time, OverflowThrowsInsteadOfWrapping) {
  const Time max{std::numeric_limits<int64_t>::max()};
  EXPECT_THROW(max + Duration{1}, std::overflow_error);
  EXPECT_THROW(Time{std::numeric_limits<int64_t>::min()} - Duration{1}, std::overflow_error);
  EXPECT_THROW(Duration{std::numeric_limits<int64_t>::max() / 2 + 1} * 2, std::overflow_error);
  EXPECT_THROW(gpipm::milliseconds(std::numeric_limits<int64_t>::max()), std::overflow_error);
}

TEST(Time, SecNanosecRoundTrip) {
  const auto [sec, nsec] = Time{12'000'000'345}.to_sec_nanosec();
  EXPECT_EQ(sec, 12);
  EXPECT_EQ(nsec, 345u);
  EXPECT_EQ(Time::from_sec_nanosec(12, 345).nanoseconds, 12'000'000'345);

  // Negative times normalise to a non-negative nanosec part, like builtin_interfaces.
  const auto [nsec_sec, nsec_nsec] = Time{-1}.to_sec_nanosec();
  EXPECT_EQ(nsec_sec, -1);
  EXPECT_EQ(nsec_nsec, 999'999'999u);
  EXPECT_EQ(Time::from_sec_nanosec(nsec_sec, nsec_nsec).nanoseconds, -1);

  const auto [dsec, dnsec] = Duration{-1'500'000'000}.to_sec_nanosec();
  EXPECT_EQ(dsec, -2);
  EXPECT_EQ(dnsec, 500'000'000u);
  EXPECT_EQ(Duration::from_sec_nanosec(dsec, dnsec).nanoseconds, -1'500'000'000);
}

TEST(Time, SecNanosecRejectsOutOfRange) {
  EXPECT_THROW(Time::from_sec_nanosec(0, 1'000'000'000u), std::invalid_argument);
  const Time too_late{int64_t{std::numeric_limits<int32_t>::max()} * 1'000'000'000 + 1'000'000'000};
  EXPECT_THROW(too_late.to_sec_nanosec(), std::out_of_range);
}

TEST(Time, ToStringIsExact) {
  EXPECT_EQ(Time{12'000'000'500}.to_string(), "12.000000500");
  EXPECT_EQ(Time{-250'000'000}.to_string(), "-0.250000000");
  EXPECT_EQ(Duration{1'000'000'000}.to_string(), "1.000000000 s");
  EXPECT_EQ(Time{std::numeric_limits<int64_t>::min()}.to_string(), "-9223372036.854775808");
}

TEST(Time, ClocksAdvance) {
  const Time wall = gpipm::system_now();
  // After 2020-01-01: the realtime clock really is the Unix epoch clock.
  EXPECT_GT(wall.seconds(), 1'577'836'800.0);
  const Time a = gpipm::steady_now();
  const Time b = gpipm::steady_now();
  EXPECT_LE(a, b);
  EXPECT_EQ(Duration{1'500}.to_chrono().count(), 1'500);
}

}  // namespace
