#pragma once
// A policy that looks before it pushes: where the wrapped policy would isolate a track, it first looks at that
// track again from another side (Decision::Kind::look), up to `max_looks` times per track; then it isolates as
// the wrapped policy said. Looking is cheaper than pushing for a camera on the arm, and touches nothing.
#include <memory>

#include "gpipm_sorting/policy.hpp"

namespace gpipm::sorting {

// Throws std::invalid_argument for a null policy or max_looks below 0 (0: the wrapped policy's choices unchanged).
std::unique_ptr<Policy> look_before_isolating(std::unique_ptr<Policy> inner, int max_looks);

}  // namespace gpipm::sorting
