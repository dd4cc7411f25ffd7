#include "gpipm_learning/grouped_folds.hpp"

#include "gpipm_learning/errors.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <numeric>

namespace gpipm::learning {

FoldPlan grouped_k_fold_plan(const Dataset& data, int k) {
  const FoldPlan per_group = grouped_fold_plan(data);  // checks the group ids
  if (k < 2) {
    throw DataError((data.source.empty() ? std::string("data set") : data.source) +
                    ": grouped cross-validation needs at least 2 folds, got " + std::to_string(k));
  }
  if (per_group.size() <= static_cast<std::size_t>(k)) return per_group;
  // Largest groups first (ties: first appearance).
  std::vector<std::size_t> order(per_group.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return per_group.test_rows[a].size() > per_group.test_rows[b].size();
  });
  FoldPlan plan;
  plan.examples = per_group.examples;
  plan.test_rows.resize(static_cast<std::size_t>(k));
  plan.fold_names.resize(static_cast<std::size_t>(k));
  std::vector<Eigen::VectorXd> fold_classes(plan.test_rows.size(), Eigen::VectorXd::Zero(data.num_classes()));
  for (std::size_t g : order) {
    Eigen::VectorXd group_classes = Eigen::VectorXd::Zero(data.num_classes());
    for (std::size_t r : per_group.test_rows[g]) group_classes(data.labels[r]) += 1;
    // The fold that has least of this group's classes, then the fewest rows: classes spread over the folds.
    std::size_t f = 0;
    for (std::size_t c = 1; c < plan.test_rows.size(); ++c) {
      const double overlap = fold_classes[c].dot(group_classes), best = fold_classes[f].dot(group_classes);
      if (overlap < best || (overlap == best && plan.test_rows[c].size() < plan.test_rows[f].size())) f = c;
    }
    fold_classes[f] += group_classes;
    plan.test_rows[f].insert(plan.test_rows[f].end(), per_group.test_rows[g].begin(), per_group.test_rows[g].end());
    plan.fold_names[f] += (plan.fold_names[f].empty() ? "" : "+") + per_group.fold_names[g];
  }
  for (auto& rows : plan.test_rows) std::sort(rows.begin(), rows.end());
  plan.description = "grouped " + std::to_string(k) + "-fold (" + std::to_string(per_group.size()) + " groups)";
  return plan;
}

}  // namespace gpipm::learning
