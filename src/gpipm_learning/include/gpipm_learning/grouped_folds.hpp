#pragma once

#include "gpipm_learning/cross_validation.hpp"
#include "gpipm_learning/dataset.hpp"

namespace gpipm::learning {

// k folds of whole groups (data.groups), so that no group is ever split: the largest groups first, each to the
// fold that holds the fewest examples of the group's classes so far (then the fewest rows), so that every class
// is spread over the folds and they are about equal. With fewer groups than k, one fold per group. Throws DataError naming the source when it has no group ids, a group id is empty, there are fewer
// than two groups, or k < 2.
FoldPlan grouped_k_fold_plan(const Dataset& data, int k);

}  // namespace gpipm::learning
