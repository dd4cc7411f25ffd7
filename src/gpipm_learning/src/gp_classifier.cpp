#include "gpipm_learning/gp_classifier.hpp"

#include "gpipm_learning/classifier.hpp"
#include "gpipm_learning/errors.hpp"
#include "gpipm_learning/marginal_likelihood.hpp"

#include <chrono>
#include <cmath>
#include <string>

namespace gpipm::learning {

namespace {
std::string source_of(const Dataset& d) { return d.source.empty() ? std::string("training data") : d.source; }
}  // namespace

GpClassifier GpClassifier::fit(const Dataset& train, const FitOptions& options,
                               const HyperparameterProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  train.validate();
  if (train.num_classes() < 2) {
    throw DataError(source_of(train) + ": need at least two classes, got " + std::to_string(train.num_classes()));
  }
  GpClassifier model;
  const std::vector<std::size_t> counts = train.class_counts();
  for (std::size_t c = 0; c < counts.size(); ++c) {
    if (counts[c] == 0) {
      throw DataError(source_of(train) + ": class '" + train.class_names[c] + "' (index " + std::to_string(c) +
                      ") has no training examples; remove it from the class names or add examples");
    }
    if (counts[c] == 1) {
      model.report_.warnings.push_back("class '" + train.class_names[c] + "' has a single training example");
    }
  }
  if (options.standardize) {
    model.standardizer_ = Standardizer::fit(train.features);
    for (int j : model.standardizer_.constant_features()) {
      const std::string name = train.feature_names.empty() ? std::to_string(j) : train.feature_names[static_cast<std::size_t>(j)];
      model.report_.warnings.push_back("feature " + name + " is constant in the training data (centred, not scaled)");
    }
  } else {
    model.standardizer_ = Standardizer(Eigen::VectorXd::Zero(train.dimension()), Eigen::VectorXd::Ones(train.dimension()));
  }
  model.inputs_ = model.standardizer_.transform(train.features);
  model.labels_ = train.labels;
  model.class_names_ = train.class_names;
  model.jitter_ = options.laplace.jitter;

  LaplaceMarginalLikelihood objective(model.inputs_, model.labels_, train.num_classes(), options.laplace);
  if (options.optimise) {
    const HyperparameterSearchResult found = optimise_hyperparameters(objective, options.search, progress);
    model.theta_ = found.theta;
    model.report_.evaluations = found.evaluations;
  } else {
    model.theta_ = options.theta;
    objective.evaluate(model.theta_, false);
    model.report_.evaluations = 1;
  }
  const LaplaceMode& mode = objective.mode();
  model.mode_f_ = mode.f;
  model.targets_ = objective.targets();
  model.factors_ = mode.factors;
  model.report_.theta = model.theta_;
  model.report_.log_marginal_likelihood = mode.log_marginal_likelihood();
  model.report_.newton_iterations = mode.iterations;
  model.report_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return model;
}

namespace {
LaplaceMode mode_without_factors(Eigen::MatrixXd f) {
  LaplaceMode mode;
  mode.f = std::move(f);
  return mode;
}
}  // namespace

GpClassifier::GpClassifier(Standardizer standardizer, Eigen::MatrixXd standardized_inputs, std::vector<int> labels,
                           std::vector<std::string> class_names, RbfHyperparameters theta, double jitter,
                           Eigen::MatrixXd latent_mode)
    : GpClassifier(std::move(standardizer), std::move(standardized_inputs), std::move(labels), std::move(class_names),
                   theta, jitter, mode_without_factors(std::move(latent_mode))) {}

GpClassifier::GpClassifier(Standardizer standardizer, Eigen::MatrixXd standardized_inputs, std::vector<int> labels,
                           std::vector<std::string> class_names, RbfHyperparameters theta, double jitter,
                           LaplaceMode mode)
    : standardizer_(std::move(standardizer)),
      inputs_(std::move(standardized_inputs)),
      labels_(std::move(labels)),
      class_names_(std::move(class_names)),
      theta_(theta),
      jitter_(jitter),
      mode_f_(std::move(mode.f)) {
  check_parts();
  targets_ = one_hot(labels_, num_classes());
  report_.theta = theta_;
  if (mode.factors.E.empty()) {  // a model file's mode: the factors are recomputed
    Eigen::MatrixXd k = rbf_kernel(squared_distances(inputs_), theta_);
    k.diagonal().array() += jitter_;
    factors_ = factorize_laplace(k, mode_f_);
    return;
  }
  if (mode.factors.pi.rows() != mode_f_.rows() || mode.factors.pi.cols() != mode_f_.cols() ||
      static_cast<Eigen::Index>(mode.factors.E.size()) != mode_f_.cols()) {
    throw DataError("GpClassifier: the mode's factors do not match its latent values");
  }
  factors_ = std::move(mode.factors);
  report_.log_marginal_likelihood = mode.log_marginal_likelihood();
  report_.newton_iterations = mode.iterations;
}

void GpClassifier::check_parts() const {
  const Eigen::Index n = inputs_.rows();
  if (n == 0 || class_names_.size() < 2 || static_cast<Eigen::Index>(labels_.size()) != n || mode_f_.rows() != n ||
      mode_f_.cols() != static_cast<Eigen::Index>(class_names_.size()) || standardizer_.dimension() != inputs_.cols()) {
    throw DataError("GpClassifier: inconsistent model parts (" + std::to_string(n) + " inputs, " +
                    std::to_string(labels_.size()) + " labels, " + std::to_string(class_names_.size()) + " classes, mode " +
                    std::to_string(mode_f_.rows()) + "x" + std::to_string(mode_f_.cols()) + ")");
  }
  if (!inputs_.allFinite() || !mode_f_.allFinite() || !std::isfinite(jitter_) || jitter_ < 0.0) {
    throw DataError("GpClassifier: non-finite inputs, latent mode or jitter");
  }
}

void GpClassifier::check_features(const Eigen::MatrixXd& features) const {
  if (features.cols() != dimension()) {
    throw DataError("GpClassifier::predict: test points have " + std::to_string(features.cols()) +
                    " features, the model was trained on " + std::to_string(dimension()));
  }
  for (Eigen::Index i = 0; i < features.rows(); ++i)
    for (Eigen::Index j = 0; j < features.cols(); ++j)
      if (!std::isfinite(features(i, j))) {
        throw DataError("GpClassifier::predict: feature " + std::to_string(j) + " of test point " + std::to_string(i) +
                        " is not finite");
      }
}

LatentPrediction GpClassifier::predict_latent(const Eigen::MatrixXd& features) const {
  check_features(features);
  const Eigen::MatrixXd x = standardizer_.transform(features);
  const Eigen::MatrixXd cross = rbf_kernel(squared_distances(inputs_, x), theta_);
  const Eigen::VectorXd self = Eigen::VectorXd::Constant(x.rows(), std::exp(theta_.log_signal_variance));
  return gpipm::learning::predict_latent(factors_, targets_, cross, self);
}

Prediction GpClassifier::predict(const Eigen::MatrixXd& features, const ProbabilityOptions& options) const {
  Prediction p;
  p.latent = predict_latent(features);
  p.probabilities = class_probabilities(p.latent, options);
  p.labels.resize(static_cast<std::size_t>(features.rows()));
  p.confidence.resize(features.rows());
  for (Eigen::Index i = 0; i < features.rows(); ++i) {
    Eigen::Index best = 0;
    p.confidence(i) = p.probabilities.row(i).maxCoeff(&best);
    p.labels[static_cast<std::size_t>(i)] = static_cast<int>(best);
  }
  return p;
}

std::vector<int> GpClassifier::model_labels(const Dataset& data) const {
  return labels_in_model_order(data, class_names_);
}

}  // namespace gpipm::learning
