#include "gpipm_learning/open_set_classifier.hpp"

#include "gpipm_learning/errors.hpp"

#include <cstdio>

namespace gpipm::learning {

namespace {
std::vector<std::string> with_unknown(std::vector<std::string> names) {
  names.emplace_back(kUnknownClass);
  return names;
}
}  // namespace

OpenSetGpClassifier::OpenSetGpClassifier(OpenSetOptions options, FitOptions fit_options)
    : options_(options), gp_(std::move(fit_options)) {}

OpenSetGpClassifier::OpenSetGpClassifier(GpClassifier model, OpenSetCalibration calibration)
    : gp_(GpClassifierModel::from_trained(std::move(model))), calibration_(calibration) {
  unknown_probability(1.0, calibration);  // refuses a threshold that is not > 0
  names_ = with_unknown(gp_.class_names());
}

void OpenSetGpClassifier::fit(const Dataset& train) {
  calibration_.reset();
  names_.clear();
  for (const std::string& c : train.class_names)
    if (c == kUnknownClass)
      throw DataError((train.source.empty() ? std::string("training data") : train.source) + ": class '" + c +
                      "' is the open set's own name for objects of no known class; rename it");
  gp_.fit(train);
  calibration_ = calibrate_open_set(train, gp_.model(), options_);
  names_ = with_unknown(gp_.class_names());
}

const OpenSetCalibration& OpenSetGpClassifier::calibration() const {
  if (!calibration_) throw LearningError("OpenSetGpClassifier: used before fit()");
  return *calibration_;
}

Eigen::MatrixXd OpenSetGpClassifier::predict_proba(const Eigen::MatrixXd& features) const {
  Eigen::VectorXd novelty;
  return predict_with_novelty(features, novelty);
}

Eigen::MatrixXd OpenSetGpClassifier::predict_with_novelty(const Eigen::MatrixXd& features,
                                                          Eigen::VectorXd& novelty) const {
  const OpenSetCalibration& c = calibration();
  const Prediction p = gp_.model().predict(features);
  novelty = novelty_scores(gp_.model(), p.latent);
  return open_set_probabilities(p.probabilities, novelty, c);
}

std::string OpenSetGpClassifier::fit_summary() const {
  if (!fitted()) return {};
  char line[200];
  std::snprintf(line, sizeof line, "; novelty threshold %.4f (%s)", calibration_->threshold,
                calibration_->plan.c_str());
  return gp_.fit_summary() + line;
}

}  // namespace gpipm::learning
