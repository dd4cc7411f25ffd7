#pragma once
// Time points and durations as signed 64-bit nanosecond counts, the resolution ROS messages carry.
// Arithmetic that would overflow throws instead of wrapping, so a bad stamp never becomes a plausible one.
#include <time.h>

#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace gpipm {

namespace time_detail {

constexpr int64_t kNanosPerSecond = 1'000'000'000;

inline int64_t checked_add(int64_t a, int64_t b, const char* what) {
  int64_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) {
    throw std::overflow_error(std::string(what) + ": " + std::to_string(a) + " + " + std::to_string(b) +
                              " ns overflows int64");
  }
  return r;
}

inline int64_t checked_sub(int64_t a, int64_t b, const char* what) {
  int64_t r = 0;
  if (__builtin_sub_overflow(a, b, &r)) {
    throw std::overflow_error(std::string(what) + ": " + std::to_string(a) + " - " + std::to_string(b) +
                              " ns overflows int64");
  }
  return r;
}

inline int64_t nanos_from_seconds(double s, const char* what) {
  // 9.2e18 ns is the int64 limit; refuse anything that does not fit instead of invoking UB in the cast.
  const double ns = s * 1e9;
  if (!std::isfinite(ns) || ns >= 9.2e18 || ns <= -9.2e18) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", s);
    throw std::invalid_argument(std::string(what) + ": " + buf + " s is not a finite value representable in int64 ns");
  }
  return static_cast<int64_t>(std::llround(ns));
}

// Splits into (sec, nanosec) with 0 <= nanosec < 1e9, the normal form of builtin_interfaces/Time.
inline std::pair<int32_t, uint32_t> split_sec_nanosec(int64_t ns, const char* what) {
  int64_t sec = ns / kNanosPerSecond;
  int64_t rem = ns % kNanosPerSecond;
  if (rem < 0) {
    rem += kNanosPerSecond;
    sec -= 1;
  }
  if (sec < std::numeric_limits<int32_t>::min() || sec > std::numeric_limits<int32_t>::max()) {
    throw std::out_of_range(std::string(what) + ": " + std::to_string(ns) + " ns does not fit int32 seconds");
  }
  return {static_cast<int32_t>(sec), static_cast<uint32_t>(rem)};
}

inline int64_t join_sec_nanosec(int32_t sec, uint32_t nanosec, const char* what) {
  if (nanosec >= static_cast<uint32_t>(kNanosPerSecond)) {
    throw std::invalid_argument(std::string(what) + ": nanosec " + std::to_string(nanosec) +
                                " is not below 1000000000 (sec " + std::to_string(sec) + ")");
  }
  return static_cast<int64_t>(sec) * kNanosPerSecond + static_cast<int64_t>(nanosec);
}

// "12.000000500" / "-0.250000000": exact, no floating point rounding in messages.
inline std::string format_nanos(int64_t ns) {
  const bool negative = ns < 0;
  // Work in unsigned so INT64_MIN has a magnitude.
  const uint64_t mag = negative ? uint64_t{0} - static_cast<uint64_t>(ns) : static_cast<uint64_t>(ns);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s%" PRIu64 ".%09" PRIu64, negative ? "-" : "", mag / kNanosPerSecond,
                mag % kNanosPerSecond);
  return buf;
}

}  // namespace time_detail

struct Duration {
  int64_t nanoseconds = 0;

  static Duration from_seconds(double s) {
    return Duration{time_detail::nanos_from_seconds(s, "Duration::from_seconds")};
  }
  static Duration from_sec_nanosec(int32_t sec, uint32_t nanosec) {
    return Duration{time_detail::join_sec_nanosec(sec, nanosec, "Duration::from_sec_nanosec")};
  }
  double seconds() const { return static_cast<double>(nanoseconds) * 1e-9; }
  std::pair<int32_t, uint32_t> to_sec_nanosec() const {
    return time_detail::split_sec_nanosec(nanoseconds, "Duration::to_sec_nanosec");
  }
  std::chrono::nanoseconds to_chrono() const { return std::chrono::nanoseconds(nanoseconds); }
  std::string to_string() const { return time_detail::format_nanos(nanoseconds) + " s"; }
};

struct Time {
  int64_t nanoseconds = 0;

  static Time from_seconds(double s) { return Time{time_detail::nanos_from_seconds(s, "Time::from_seconds")}; }
  static Time from_sec_nanosec(int32_t sec, uint32_t nanosec) {
    return Time{time_detail::join_sec_nanosec(sec, nanosec, "Time::from_sec_nanosec")};
  }
  double seconds() const { return static_cast<double>(nanoseconds) * 1e-9; }
  std::pair<int32_t, uint32_t> to_sec_nanosec() const {
    return time_detail::split_sec_nanosec(nanoseconds, "Time::to_sec_nanosec");
  }
  bool is_zero() const { return nanoseconds == 0; }
  std::string to_string() const { return time_detail::format_nanos(nanoseconds); }
};

inline Duration seconds(double s) { return Duration::from_seconds(s); }
inline Duration milliseconds(int64_t ms) {
  int64_t ns = 0;
  if (__builtin_mul_overflow(ms, int64_t{1'000'000}, &ns)) {
    throw std::overflow_error("milliseconds: " + std::to_string(ms) + " ms overflows int64 ns");
  }
  return Duration{ns};
}

// Duration arithmetic.
inline Duration operator+(Duration a, Duration b) {
  return Duration{time_detail::checked_add(a.nanoseconds, b.nanoseconds, "Duration + Duration")};
}
inline Duration operator-(Duration a, Duration b) {
  return Duration{time_detail::checked_sub(a.nanoseconds, b.nanoseconds, "Duration - Duration")};
}
inline Duration operator-(Duration a) { return Duration{time_detail::checked_sub(0, a.nanoseconds, "-Duration")}; }
inline Duration operator*(Duration a, int64_t k) {
  int64_t r = 0;
  if (__builtin_mul_overflow(a.nanoseconds, k, &r)) {
    throw std::overflow_error("Duration * " + std::to_string(k) + ": " + std::to_string(a.nanoseconds) +
                              " ns overflows int64");
  }
  return Duration{r};
}
inline Duration operator*(int64_t k, Duration a) { return a * k; }

// Time arithmetic: time + duration = time, time - time = duration.
inline Time operator+(Time t, Duration d) {
  return Time{time_detail::checked_add(t.nanoseconds, d.nanoseconds, "Time + Duration")};
}
inline Time operator+(Duration d, Time t) { return t + d; }
inline Time operator-(Time t, Duration d) {
  return Time{time_detail::checked_sub(t.nanoseconds, d.nanoseconds, "Time - Duration")};
}
inline Duration operator-(Time a, Time b) {
  return Duration{time_detail::checked_sub(a.nanoseconds, b.nanoseconds, "Time - Time")};
}
inline Time& operator+=(Time& t, Duration d) { return t = t + d; }
inline Time& operator-=(Time& t, Duration d) { return t = t - d; }
inline Duration& operator+=(Duration& a, Duration b) { return a = a + b; }
inline Duration& operator-=(Duration& a, Duration b) { return a = a - b; }

// Comparisons.
inline bool operator==(Time a, Time b) { return a.nanoseconds == b.nanoseconds; }
inline bool operator!=(Time a, Time b) { return a.nanoseconds != b.nanoseconds; }
inline bool operator<(Time a, Time b) { return a.nanoseconds < b.nanoseconds; }
inline bool operator<=(Time a, Time b) { return a.nanoseconds <= b.nanoseconds; }
inline bool operator>(Time a, Time b) { return a.nanoseconds > b.nanoseconds; }
inline bool operator>=(Time a, Time b) { return a.nanoseconds >= b.nanoseconds; }
inline bool operator==(Duration a, Duration b) { return a.nanoseconds == b.nanoseconds; }
inline bool operator!=(Duration a, Duration b) { return a.nanoseconds != b.nanoseconds; }
inline bool operator<(Duration a, Duration b) { return a.nanoseconds < b.nanoseconds; }
inline bool operator<=(Duration a, Duration b) { return a.nanoseconds <= b.nanoseconds; }
inline bool operator>(Duration a, Duration b) { return a.nanoseconds > b.nanoseconds; }
inline bool operator>=(Duration a, Duration b) { return a.nanoseconds >= b.nanoseconds; }

namespace time_detail {
inline int64_t read_clock(clockid_t clock, const char* name) {
  timespec ts{};
  if (clock_gettime(clock, &ts) != 0) {
    throw std::runtime_error(std::string("clock_gettime(") + name + ") failed");
  }
  return static_cast<int64_t>(ts.tv_sec) * kNanosPerSecond + static_cast<int64_t>(ts.tv_nsec);
}
}  // namespace time_detail

// Wall-clock time since the Unix epoch (what stamps in messages use).
inline Time system_now() { return Time{time_detail::read_clock(CLOCK_REALTIME, "CLOCK_REALTIME")}; }
// Monotonic time since an unspecified start; only differences are meaningful.
inline Time steady_now() { return Time{time_detail::read_clock(CLOCK_MONOTONIC, "CLOCK_MONOTONIC")}; }

}  // namespace gpipm
