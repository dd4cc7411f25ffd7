#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace gpipm::learning {

// Splits example indices into k folds with each class spread as evenly as possible over the folds
// (examples of a class are shuffled with `seed`, then dealt round-robin). Returns the test indices of
// each fold, ascending. Throws DataError if k < 2 or k exceeds the number of examples.
std::vector<std::vector<std::size_t>> stratified_folds(const std::vector<int>& labels, int k, std::uint64_t seed = 1);

// The indices in [0, n) that are not in `fold` (the training part of a fold).
std::vector<std::size_t> complement_indices(std::size_t n, const std::vector<std::size_t>& fold);

}  // namespace gpipm::learning
