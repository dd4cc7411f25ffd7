#include "gpipm_learning/cross_validation.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/stratified_folds.hpp"

#include <chrono>
#include <fstream>
#include <map>

namespace gpipm::learning {

namespace {

std::string where(const Dataset& d) { return d.source.empty() ? std::string("data set") : d.source; }

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs `step`, putting `context` in front of the message of any library error, keeping its type.
template <typename Step>
auto with_context(const std::string& context, Step&& step) -> decltype(step()) {
  try {
    return step();
  } catch (const DataError& e) {
    throw DataError(context + ": " + e.what());
  } catch (const NumericalError& e) {
    throw NumericalError(context + ": " + e.what());
  } catch (const FileFormatError& e) {
    throw FileFormatError(context + ": " + e.what());
  } catch (const LearningError& e) {
    throw LearningError(context + ": " + e.what());
  }
}

}  // namespace

std::vector<int> FoldPlan::fold_of_rows() const {
  std::vector<int> fold(examples, -1);
  for (std::size_t f = 0; f < test_rows.size(); ++f)
    for (std::size_t row : test_rows[f])
      if (row < examples) fold[row] = static_cast<int>(f);
  return fold;
}

FoldPlan stratified_fold_plan(const Dataset& data, int k, std::uint64_t seed) {
  data.validate();
  if (k < 2) throw DataError(where(data) + ": stratified cross-validation needs at least 2 folds, got " + std::to_string(k));
  const std::vector<std::size_t> counts = data.class_counts();
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] < static_cast<std::size_t>(k)) {
      throw DataError(where(data) + ": class '" + data.class_names[c] + "' has " + std::to_string(counts[c]) +
                      " examples, fewer than the " + std::to_string(k) +
                      " folds; use at most " + std::to_string(counts[c]) + " folds or drop the class");
    }
  }
  FoldPlan plan;
  plan.description = "stratified " + std::to_string(k) + "-fold (seed " + std::to_string(seed) + ")";
  plan.examples = data.size();
  plan.test_rows = stratified_folds(data.labels, k, seed);
  for (int f = 0; f < k; ++f) plan.fold_names.push_back("fold " + std::to_string(f));
  return plan;
}

FoldPlan grouped_fold_plan(const Dataset& data) {
  data.validate();
  if (data.groups.empty()) {
    throw DataError(where(data) + ": grouped (leave-one-instance-out) cross-validation needs a group id per row, "
                    "but the data set has none (add a 'group' or 'instance' column)");
  }
  FoldPlan plan;
  plan.examples = data.size();
  std::map<std::string, std::size_t> fold_of_group;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const std::string& g = data.groups[i];
    if (g.empty()) throw DataError(where(data) + ": row " + std::to_string(i) + " has an empty group id");
    auto [it, added] = fold_of_group.emplace(g, plan.test_rows.size());
    if (added) {
      plan.test_rows.emplace_back();
      plan.fold_names.push_back(g);
    }
    plan.test_rows[it->second].push_back(i);
  }
  if (plan.test_rows.size() < 2) {
    throw DataError(where(data) + ": grouped cross-validation needs at least two groups, all rows are in group '" +
                    plan.fold_names.front() + "'");
  }
  plan.description = "leave-one-group-out (" + std::to_string(plan.test_rows.size()) + " groups)";
  return plan;
}

void write_fold_assignment(const FoldPlan& plan, const Dataset& data, const std::string& path,
                           const std::vector<std::size_t>& source_rows) {
  if (plan.examples != data.size()) {
    throw DataError("write_fold_assignment: the plan is for " + std::to_string(plan.examples) + " rows, " +
                    where(data) + " has " + std::to_string(data.size()));
  }
  if (!source_rows.empty() && source_rows.size() != data.size()) {
    throw DataError("write_fold_assignment: " + std::to_string(source_rows.size()) + " source rows for " +
                    std::to_string(data.size()) + " rows of " + where(data));
  }
  std::ofstream out(path);
  if (!out) throw FileFormatError(path + ": cannot open for writing");
  out << "# " << plan.description << " of " << where(data) << "\n";
  out << "row,fold,label\n";
  const std::vector<int> fold = plan.fold_of_rows();
  for (std::size_t i = 0; i < data.size(); ++i) {
    out << (source_rows.empty() ? i : source_rows[i]) << ',' << fold[i] << ',' << data.labels[i] << '\n';
  }
  out.flush();
  if (!out) throw FileFormatError(path + ": write failed");
}

CrossValidationResult cross_validate(Classifier& classifier, const Dataset& data, const FoldPlan& plan,
                                     const FoldProgress& progress, int reliability_bins) {
  data.validate();
  if (plan.examples != data.size()) {
    throw DataError(where(data) + ": the fold plan (" + plan.description + ") is for " + std::to_string(plan.examples) +
                    " rows, the data set has " + std::to_string(data.size()));
  }
  std::vector<int> times_held_out(data.size(), 0);
  for (const auto& rows : plan.test_rows)
    for (std::size_t r : rows) {
      if (r >= data.size()) throw DataError(where(data) + ": the fold plan holds out row " + std::to_string(r) + ", out of range");
      ++times_held_out[r];
    }
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (times_held_out[i] != 1) {
      throw DataError(where(data) + ": the fold plan holds out row " + std::to_string(i) + " " +
                      std::to_string(times_held_out[i]) + " times, not once");
    }
  }
  CrossValidationResult result;
  result.classifier = classifier.name();
  result.plan = plan.description;
  result.class_names = data.class_names;
  result.truth = data.labels;
  result.probabilities = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(data.size()), data.num_classes());
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t f = 0; f < plan.size(); ++f) {
    const std::string context = plan.description + ", " + plan.fold_names[f];
    const std::vector<std::size_t>& test_rows = plan.test_rows[f];
    const Dataset train = data.subset(complement_indices(data.size(), test_rows));
    const Dataset test = data.subset(test_rows);
    const std::vector<std::size_t> counts = train.class_counts();
    for (std::size_t c = 0; c < counts.size(); ++c) {
      if (counts[c] == 0) {
        throw DataError(where(data) + ": " + context + ": the training part has no example of class '" +
                        data.class_names[c] + "' (all of them are held out)");
      }
    }
    FoldOutcome outcome;
    outcome.name = plan.fold_names[f];
    outcome.train_size = train.size();
    outcome.test_size = test.size();
    const auto fit_start = std::chrono::steady_clock::now();
    with_context(context, [&] { classifier.fit(train); });
    outcome.fit_seconds = seconds_since(fit_start);
    outcome.fit_summary = classifier.fit_summary();
    const auto predict_start = std::chrono::steady_clock::now();
    const Eigen::MatrixXd p = with_context(context, [&] { return classifier.predict_proba(test.features); });
    outcome.predict_seconds = seconds_since(predict_start);
    check_probabilities(p, test.labels, data.num_classes(), context + ": " + classifier.name() + " predictions");
    std::size_t correct = 0;
    const std::vector<int> predicted = most_probable_classes(p);
    for (std::size_t r = 0; r < test_rows.size(); ++r) {
      result.probabilities.row(static_cast<Eigen::Index>(test_rows[r])) = p.row(static_cast<Eigen::Index>(r));
      correct += predicted[r] == test.labels[r];
    }
    outcome.accuracy = static_cast<double>(correct) / static_cast<double>(test_rows.size());
    if (progress) progress(f, outcome);
    result.folds.push_back(std::move(outcome));
  }
  result.seconds = seconds_since(start);
  result.metrics = evaluate_probabilities(result.probabilities, result.truth, result.class_names, reliability_bins);
  return result;
}

}  // namespace gpipm::learning
