#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace gpipm::learning {

// Probabilities below this are raised to it before taking the log, so one confidently wrong prediction
// gives a large but finite negative log predictive probability (-log 1e-15 = 34.5), as scikit-learn's
// log_loss does.
constexpr double kMinimumLogProbability = 1e-15;

// One confidence bin of a reliability diagram: the examples whose highest class probability lies in
// [lower, upper) (the last bin also holds confidence 1). For an empty bin count is 0 and the means are 0.
struct ReliabilityBin {
  double lower = 0.0;
  double upper = 0.0;
  std::size_t count = 0;
  double mean_confidence = 0.0;  // mean highest probability of the examples in the bin
  double accuracy = 0.0;         // fraction of them whose most probable class is the true one
};

struct ClassificationMetrics {
  std::vector<std::string> class_names;
  std::size_t examples = 0;
  double accuracy = 0.0;
  Eigen::MatrixXi confusion;               // C x C: row = true class, column = predicted class
  std::vector<double> true_positive_rate;  // per class (recall); NaN for a class without examples
  double negative_log_predictive_probability = 0.0;  // mean of -log p(true class)
  std::vector<ReliabilityBin> reliability;
  double expected_calibration_error = 0.0;
};

// Index of the largest entry of each row (the lowest index among equal maxima).
std::vector<int> most_probable_classes(const Eigen::MatrixXd& probabilities);

// Counts of (true, predicted) pairs. Throws DataError if the sizes differ, num_classes < 1 or a label is
// outside [0, num_classes) (naming the example).
Eigen::MatrixXi confusion_matrix(const std::vector<int>& truth, const std::vector<int>& predicted, int num_classes);

// Diagonal over row sum of a square confusion matrix; NaN for a row without examples.
std::vector<double> true_positive_rates(const Eigen::MatrixXi& confusion);

// Mean over examples of -log max(p(true class), kMinimumLogProbability).
double negative_log_predictive_probability(const Eigen::MatrixXd& probabilities, const std::vector<int>& truth);

// `bins` equal-width bins of the highest probability of each row over [0, 1].
std::vector<ReliabilityBin> reliability_bins(const Eigen::MatrixXd& probabilities, const std::vector<int>& truth,
                                             int bins = 10);

// sum over bins of (count / total) * |accuracy - mean_confidence|; 0 when all bins are empty.
double expected_calibration_error(const std::vector<ReliabilityBin>& bins);

// All of the above for an m x C probability matrix. Throws DataError naming the row and value when the
// shape disagrees with `truth` or `class_names`, a probability is not finite or outside [0, 1], a row does
// not sum to 1 (tolerance 1e-6), or a label is out of range.
ClassificationMetrics evaluate_probabilities(const Eigen::MatrixXd& probabilities, const std::vector<int>& truth,
                                             const std::vector<std::string>& class_names, int bins = 10);

// Throws DataError as described for evaluate_probabilities; `what` starts the message.
void check_probabilities(const Eigen::MatrixXd& probabilities, const std::vector<int>& truth, int num_classes,
                         const std::string& what);

}  // namespace gpipm::learning
