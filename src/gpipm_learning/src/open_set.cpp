#include "gpipm_learning/open_set.hpp"

#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/stratified_folds.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace gpipm::learning {

const char* const kUnknownClass = "unknown";

Eigen::VectorXd novelty_scores(const GpClassifier& model, const LatentPrediction& latent) {
  const double prior = std::exp(model.theta().log_signal_variance);
  const Eigen::Index m = latent.mean.rows();
  if (static_cast<Eigen::Index>(latent.covariance.size()) != m)
    throw DataError("novelty_scores: " + std::to_string(latent.covariance.size()) + " covariances for " +
                    std::to_string(m) + " test points");
  Eigen::VectorXd s(m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const Eigen::MatrixXd& cov = latent.covariance[static_cast<std::size_t>(i)];
    s(i) = std::max(0.0, cov.diagonal().mean() / prior);  // rounding can leave a tiny negative variance
  }
  return s;
}

namespace {

void check(const OpenSetOptions& o) {
  if (!(o.quantile > 0.0 && o.quantile < 1.0))
    throw DataError("open set: quantile must be in (0, 1), got " + std::to_string(o.quantile));
  if (o.folds < 2) throw DataError("open set: folds must be at least 2, got " + std::to_string(o.folds));
  if (!(o.sharpness > 0.0)) throw DataError("open set: sharpness must be > 0, got " + std::to_string(o.sharpness));
}

// Fold of every row: each class's groups (in order of first appearance) dealt over the folds in turn, so that a
// fold holds out whole objects and every class keeps some in training where it has more than one.
std::vector<int> grouped_folds(const Dataset& data, int k) {
  std::map<std::string, int> fold_of_group;
  std::vector<int> next(static_cast<std::size_t>(data.num_classes()), -1);  // -1: no group of the class yet
  int offset = 0;
  std::vector<int> fold(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    auto it = fold_of_group.find(data.groups[i]);
    if (it == fold_of_group.end()) {
      int& n = next[static_cast<std::size_t>(data.labels[i])];
      if (n < 0) n = offset++;  // classes start on different folds, so the folds come out even
      it = fold_of_group.emplace(data.groups[i], n++ % k).first;
    }
    fold[i] = it->second;
  }
  return fold;
}

// The rows' subset without the classes it has no example of (a fold may hold out a class's only object).
Dataset without_empty_classes(const Dataset& d) {
  const std::vector<std::size_t> counts = d.class_counts();
  std::vector<int> index(counts.size(), -1);
  Dataset out = d;
  out.class_names.clear();
  for (std::size_t c = 0; c < counts.size(); ++c)
    if (counts[c] > 0) {
      index[c] = static_cast<int>(out.class_names.size());
      out.class_names.push_back(d.class_names[c]);
    }
  for (int& l : out.labels) l = index[static_cast<std::size_t>(l)];
  return out;
}

double quantile_of(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace

OpenSetCalibration calibrate_open_set(const Dataset& train, const GpClassifier& model, const OpenSetOptions& options) {
  check(options);
  train.validate();
  if (train.size() < static_cast<std::size_t>(options.folds))
    throw DataError((train.source.empty() ? std::string("training data") : train.source) + ": " +
                    std::to_string(train.size()) + " examples for " + std::to_string(options.folds) +
                    " open-set calibration folds");
  OpenSetCalibration out;
  out.sharpness = options.sharpness;
  std::vector<int> fold;
  if (train.groups.size() == train.size()) {
    fold = grouped_folds(train, options.folds);
    out.plan = std::to_string(options.folds) + " folds of whole groups";
  } else {
    fold.assign(train.size(), 0);
    const auto folds = stratified_folds(train.labels, options.folds);
    for (std::size_t f = 0; f < folds.size(); ++f)
      for (std::size_t i : folds[f]) fold[i] = static_cast<int>(f);
    out.plan = std::to_string(options.folds) + " stratified folds of views (no groups: the threshold is optimistic)";
  }
  FitOptions fixed;
  fixed.optimise = false;
  fixed.theta = model.theta();
  fixed.laplace.jitter = model.jitter();
  std::vector<double> held_out;
  for (int f = 0; f < options.folds; ++f) {
    std::vector<std::size_t> fit_rows, test_rows;
    for (std::size_t i = 0; i < train.size(); ++i) (fold[i] == f ? test_rows : fit_rows).push_back(i);
    const Dataset part = without_empty_classes(train.subset(fit_rows));
    if (test_rows.empty() || part.num_classes() < 2) continue;
    const GpClassifier m = GpClassifier::fit(part, fixed);
    const Eigen::VectorXd s = novelty_scores(m, m.predict_latent(train.subset(test_rows).features));
    held_out.insert(held_out.end(), s.data(), s.data() + s.size());
  }
  if (held_out.empty()) throw DataError("open set: no calibration fold could be trained (too few classes per fold)");
  out.held_out = held_out.size();
  out.threshold = quantile_of(held_out, options.quantile);
  out.plan = std::to_string(static_cast<int>(std::lround(100.0 * options.quantile))) + " % quantile of " +
             std::to_string(out.held_out) + " held-out views, " + out.plan;
  return out;
}

double unknown_probability(double novelty, const OpenSetCalibration& calibration) {
  if (!(calibration.threshold > 0.0))
    throw DataError("open set: the novelty threshold must be > 0, got " + std::to_string(calibration.threshold));
  if (novelty <= 0.0) return 0.0;
  return 1.0 / (1.0 + std::pow(calibration.threshold / novelty, calibration.sharpness));
}

Eigen::MatrixXd open_set_probabilities(const Eigen::MatrixXd& probabilities, const Eigen::VectorXd& novelty,
                                       const OpenSetCalibration& calibration) {
  if (novelty.size() != probabilities.rows())
    throw DataError("open_set_probabilities: " + std::to_string(novelty.size()) + " novelty scores for " +
                    std::to_string(probabilities.rows()) + " predictions");
  Eigen::MatrixXd out(probabilities.rows(), probabilities.cols() + 1);
  for (Eigen::Index i = 0; i < probabilities.rows(); ++i) {
    const double u = unknown_probability(novelty(i), calibration);
    out.row(i).head(probabilities.cols()) = (1.0 - u) * probabilities.row(i);
    out(i, probabilities.cols()) = u;
  }
  return out;
}

}  // namespace gpipm::learning
