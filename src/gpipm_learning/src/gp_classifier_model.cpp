#include "gpipm_learning/gp_classifier_model.hpp"

#include "gpipm_learning/open_set.hpp"

#include "gpipm_learning/errors.hpp"

#include <cstdio>

namespace gpipm::learning {

GpClassifierModel::GpClassifierModel(FitOptions fit_options, ProbabilityOptions probability_options)
    : fit_options_(std::move(fit_options)), probability_options_(probability_options) {}

GpClassifierModel GpClassifierModel::from_trained(GpClassifier model, ProbabilityOptions probability_options) {
  GpClassifierModel wrapped({}, probability_options);
  wrapped.model_.emplace(std::move(model));
  return wrapped;
}

void GpClassifierModel::fit(const Dataset& train) {
  model_.reset();  // a failed fit must not leave the previous model in place
  model_.emplace(GpClassifier::fit(train, fit_options_));
}

const GpClassifier& GpClassifierModel::model() const {
  if (!model_) throw LearningError("GpClassifierModel: used before fit()");
  return *model_;
}

Eigen::MatrixXd GpClassifierModel::predict_proba(const Eigen::MatrixXd& features) const {
  return model().predict(features, probability_options_).probabilities;
}

Eigen::MatrixXd GpClassifierModel::predict_with_novelty(const Eigen::MatrixXd& features, Eigen::VectorXd& novelty) const {
  Prediction p = model().predict(features, probability_options_);
  novelty = novelty_scores(model(), p.latent);
  return std::move(p.probabilities);
}

const std::vector<std::string>& GpClassifierModel::class_names() const {
  static const std::vector<std::string> none;
  return model_ ? model_->class_names() : none;
}

std::string GpClassifierModel::fit_summary() const {
  if (!model_) return {};
  const FitReport& r = model_->report();
  char line[160];
  std::snprintf(line, sizeof line, "log a^2 = %.4f, log b = %.4f, log q(y|X) = %.4f, %d evaluations, %.2f s",
                r.theta.log_signal_variance, r.theta.log_length_scale, r.log_marginal_likelihood, r.evaluations,
                r.seconds);
  return line;
}

}  // namespace gpipm::learning
