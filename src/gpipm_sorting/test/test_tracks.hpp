#pragma once
// A made-up track of two classes for the policy and loop tests: belief (p0, 1 - p0).
#include <cstdint>

#include "gpipm_sorting/policy.hpp"

namespace gpipm::sorting::test_data {

inline TrackView track(std::uint32_t id, double p0) {
  TrackView t;
  t.track_id = id;
  t.belief = Eigen::Vector2d(p0, 1.0 - p0);
  return t;
}

}  // namespace gpipm::sorting::test_data
