#include "gpipm_learning/stratified_folds.hpp"

#include "gpipm_learning/errors.hpp"

#include <algorithm>
#include <map>
#include <random>
#include <string>

namespace gpipm::learning {

std::vector<std::vector<std::size_t>> stratified_folds(const std::vector<int>& labels, int k, std::uint64_t seed) {
  if (k < 2) throw DataError("stratified_folds: need at least 2 folds, got " + std::to_string(k));
  if (static_cast<std::size_t>(k) > labels.size()) {
    throw DataError("stratified_folds: " + std::to_string(k) + " folds for " + std::to_string(labels.size()) + " examples");
  }
  std::map<int, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < labels.size(); ++i) by_class[labels[i]].push_back(i);
  std::mt19937_64 engine(seed);
  std::vector<std::vector<std::size_t>> folds(static_cast<std::size_t>(k));
  std::size_t next = 0;  // continue dealing where the previous class stopped, to balance fold sizes
  for (auto& [label, members] : by_class) {
    // Fisher-Yates with the engine's raw output, so the split does not depend on the library's distributions.
    for (std::size_t i = members.size(); i > 1; --i) std::swap(members[i - 1], members[engine() % i]);
    for (std::size_t idx : members) folds[next++ % static_cast<std::size_t>(k)].push_back(idx);
  }
  for (auto& f : folds) std::sort(f.begin(), f.end());
  return folds;
}

std::vector<std::size_t> complement_indices(std::size_t n, const std::vector<std::size_t>& fold) {
  std::vector<bool> in_fold(n, false);
  for (std::size_t i : fold)
    if (i < n) in_fold[i] = true;
  std::vector<std::size_t> rest;
  for (std::size_t i = 0; i < n; ++i)
    if (!in_fold[i]) rest.push_back(i);
  return rest;
}

}  // namespace gpipm::learning
