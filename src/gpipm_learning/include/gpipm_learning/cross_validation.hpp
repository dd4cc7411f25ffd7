#pragma once

#include "gpipm_learning/classification_metrics.hpp"
#include "gpipm_learning/classifier.hpp"
#include "gpipm_learning/dataset.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace gpipm::learning {

// Which rows of a data set are held out in each fold. Every row is in exactly one test fold.
struct FoldPlan {
  std::string description;                      // e.g. "stratified 10-fold (seed 1)"
  std::size_t examples = 0;                     // rows of the data set the plan was made for
  std::vector<std::vector<std::size_t>> test_rows;  // per fold, ascending
  std::vector<std::string> fold_names;          // "fold 0", ... or the held-out group id

  std::size_t size() const { return test_rows.size(); }
  // Fold index of every row (size `examples`).
  std::vector<int> fold_of_rows() const;
};

// k folds with every class spread over them (stratified_folds). Throws DataError for invalid data,
// k < 2, or a class with fewer examples than folds (naming the class and its count).
FoldPlan stratified_fold_plan(const Dataset& data, int k, std::uint64_t seed = 1);

// Leave-one-instance-out: one fold per distinct value of data.groups (in order of first appearance).
// Throws DataError if the data set has no group ids, a group id is empty (naming the row) or there are
// fewer than two groups.
FoldPlan grouped_fold_plan(const Dataset& data);

// Writes the plan as text: a comment line, a header "row,fold,label" and one line per row (label from
// `data`), so another program can evaluate on the same folds. `row` is the row's index in `data`, or
// source_rows[i] if given (the rows' indices in the file `data` was taken from, e.g. after subsampling).
// Throws DataError if source_rows has the wrong size, FileFormatError if the file cannot be written.
void write_fold_assignment(const FoldPlan& plan, const Dataset& data, const std::string& path,
                           const std::vector<std::size_t>& source_rows = {});

struct FoldOutcome {
  std::string name;
  std::size_t train_size = 0;
  std::size_t test_size = 0;
  double accuracy = 0.0;
  double fit_seconds = 0.0;
  double predict_seconds = 0.0;
  std::string fit_summary;  // Classifier::fit_summary() of this fold's model
};

struct CrossValidationResult {
  std::string classifier;
  std::string plan;
  std::vector<std::string> class_names;
  std::vector<int> truth;          // labels of the data set's rows
  Eigen::MatrixXd probabilities;   // out-of-fold probabilities, row i = data row i
  std::vector<FoldOutcome> folds;
  ClassificationMetrics metrics;   // over all out-of-fold predictions
  double seconds = 0.0;            // fitting and predicting, all folds
};

using FoldProgress = std::function<void(std::size_t fold, const FoldOutcome&)>;

// Fits `classifier` on the training part of each fold and predicts the held-out part. Throws DataError if
// the plan does not match the data (row count, a row missing or held out twice), or if a fold's training
// part has no example of some class (naming the fold and class: predictions for it would be impossible).
// Errors from fit/predict are rethrown with the same type and the fold's name in front.
CrossValidationResult cross_validate(Classifier& classifier, const Dataset& data, const FoldPlan& plan,
                                     const FoldProgress& progress = {}, int reliability_bins = 10);

}  // namespace gpipm::learning
