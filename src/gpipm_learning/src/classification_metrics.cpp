#include "gpipm_learning/classification_metrics.hpp"

#include "gpipm_learning/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace gpipm::learning {

namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(12);  // enough to show how far off a value is, without binary rounding noise
  s << v;
  return s.str();
}

void check_labels(const std::vector<int>& labels, int num_classes, const std::string& what) {
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || labels[i] >= num_classes) {
      throw DataError(what + ": label of example " + std::to_string(i) + " is " + std::to_string(labels[i]) +
                      ", outside [0, " + std::to_string(num_classes) + ")");
    }
  }
}

}  // namespace

std::vector<int> most_probable_classes(const Eigen::MatrixXd& probabilities) {
  std::vector<int> labels(static_cast<std::size_t>(probabilities.rows()), 0);
  for (Eigen::Index i = 0; i < probabilities.rows(); ++i) {
    Eigen::Index best = 0;
    // maxCoeff's choice among ties is unspecified; the first maximum keeps results reproducible.
    for (Eigen::Index c = 1; c < probabilities.cols(); ++c)
      if (probabilities(i, c) > probabilities(i, best)) best = c;
    labels[static_cast<std::size_t>(i)] = static_cast<int>(best);
  }
  return labels;
}

Eigen::MatrixXi confusion_matrix(const std::vector<int>& truth, const std::vector<int>& predicted, int num_classes) {
  if (num_classes < 1) throw DataError("confusion_matrix: need at least one class, got " + std::to_string(num_classes));
  if (truth.size() != predicted.size()) {
    throw DataError("confusion_matrix: " + std::to_string(truth.size()) + " true labels but " +
                    std::to_string(predicted.size()) + " predicted labels");
  }
  check_labels(truth, num_classes, "confusion_matrix (true labels)");
  check_labels(predicted, num_classes, "confusion_matrix (predicted labels)");
  Eigen::MatrixXi counts = Eigen::MatrixXi::Zero(num_classes, num_classes);
  for (std::size_t i = 0; i < truth.size(); ++i) ++counts(truth[i], predicted[i]);
  return counts;
}

std::vector<double> true_positive_rates(const Eigen::MatrixXi& confusion) {
  if (confusion.rows() != confusion.cols()) {
    throw DataError("true_positive_rates: confusion matrix is " + std::to_string(confusion.rows()) + "x" +
                    std::to_string(confusion.cols()) + ", not square");
  }
  std::vector<double> rates(static_cast<std::size_t>(confusion.rows()));
  for (Eigen::Index c = 0; c < confusion.rows(); ++c) {
    const int total = confusion.row(c).sum();
    rates[static_cast<std::size_t>(c)] =
        total == 0 ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(confusion(c, c)) / total;
  }
  return rates;
}

void check_probabilities(const Eigen::MatrixXd& probabilities, const std::vector<int>& truth, int num_classes,
                         const std::string& what) {
  if (probabilities.rows() != static_cast<Eigen::Index>(truth.size())) {
    throw DataError(what + ": " + std::to_string(probabilities.rows()) + " probability rows for " +
                    std::to_string(truth.size()) + " labels");
  }
  if (probabilities.cols() != num_classes) {
    throw DataError(what + ": " + std::to_string(probabilities.cols()) + " probability columns for " +
                    std::to_string(num_classes) + " classes");
  }
  if (truth.empty()) throw DataError(what + ": no examples");
  check_labels(truth, num_classes, what);
  for (Eigen::Index i = 0; i < probabilities.rows(); ++i) {
    for (Eigen::Index c = 0; c < probabilities.cols(); ++c) {
      const double p = probabilities(i, c);
      if (!std::isfinite(p) || p < 0.0 || p > 1.0) {
        throw DataError(what + ": probability of class " + std::to_string(c) + " for example " + std::to_string(i) +
                        " is " + number(p) + ", not in [0, 1]");
      }
    }
    const double sum = probabilities.row(i).sum();
    if (std::abs(sum - 1.0) > 1e-6) {
      throw DataError(what + ": probabilities of example " + std::to_string(i) + " sum to " + number(sum) +
                      ", not 1");
    }
  }
}

double negative_log_predictive_probability(const Eigen::MatrixXd& probabilities, const std::vector<int>& truth) {
  check_probabilities(probabilities, truth, static_cast<int>(probabilities.cols()),
                      "negative_log_predictive_probability");
  double sum = 0.0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    sum -= std::log(std::max(probabilities(static_cast<Eigen::Index>(i), truth[i]), kMinimumLogProbability));
  }
  return sum / static_cast<double>(truth.size());
}

std::vector<ReliabilityBin> reliability_bins(const Eigen::MatrixXd& probabilities, const std::vector<int>& truth,
                                             int bins) {
  if (bins < 1) throw DataError("reliability_bins: need at least one bin, got " + std::to_string(bins));
  check_probabilities(probabilities, truth, static_cast<int>(probabilities.cols()), "reliability_bins");
  std::vector<ReliabilityBin> out(static_cast<std::size_t>(bins));
  for (int b = 0; b < bins; ++b) {
    out[static_cast<std::size_t>(b)].lower = static_cast<double>(b) / bins;
    out[static_cast<std::size_t>(b)].upper = static_cast<double>(b + 1) / bins;
  }
  const std::vector<int> predicted = most_probable_classes(probabilities);
  std::vector<double> correct(static_cast<std::size_t>(bins), 0.0);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const double confidence = probabilities(static_cast<Eigen::Index>(i), predicted[i]);
    const int b = std::min(bins - 1, static_cast<int>(std::floor(confidence * bins)));
    ReliabilityBin& bin = out[static_cast<std::size_t>(b)];
    ++bin.count;
    bin.mean_confidence += confidence;
    if (predicted[i] == truth[i]) correct[static_cast<std::size_t>(b)] += 1.0;
  }
  for (std::size_t b = 0; b < out.size(); ++b) {
    if (out[b].count == 0) continue;
    out[b].mean_confidence /= static_cast<double>(out[b].count);
    out[b].accuracy = correct[b] / static_cast<double>(out[b].count);
  }
  return out;
}

double expected_calibration_error(const std::vector<ReliabilityBin>& bins) {
  std::size_t total = 0;
  for (const ReliabilityBin& b : bins) total += b.count;
  if (total == 0) return 0.0;
  double ece = 0.0;
  for (const ReliabilityBin& b : bins) {
    ece += static_cast<double>(b.count) / static_cast<double>(total) * std::abs(b.accuracy - b.mean_confidence);
  }
  return ece;
}

ClassificationMetrics evaluate_probabilities(const Eigen::MatrixXd& probabilities, const std::vector<int>& truth,
                                             const std::vector<std::string>& class_names, int bins) {
  const int num_classes = static_cast<int>(class_names.size());
  check_probabilities(probabilities, truth, num_classes, "evaluate_probabilities");
  ClassificationMetrics m;
  m.class_names = class_names;
  m.examples = truth.size();
  const std::vector<int> predicted = most_probable_classes(probabilities);
  m.confusion = confusion_matrix(truth, predicted, num_classes);
  m.accuracy = static_cast<double>(m.confusion.trace()) / static_cast<double>(truth.size());
  m.true_positive_rate = true_positive_rates(m.confusion);
  m.negative_log_predictive_probability = negative_log_predictive_probability(probabilities, truth);
  m.reliability = reliability_bins(probabilities, truth, bins);
  m.expected_calibration_error = expected_calibration_error(m.reliability);
  return m;
}

}  // namespace gpipm::learning
