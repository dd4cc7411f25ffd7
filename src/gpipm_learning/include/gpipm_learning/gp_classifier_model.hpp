#pragma once

#include "gpipm_learning/class_probabilities.hpp"
#include "gpipm_learning/classifier.hpp"
#include "gpipm_learning/gp_classifier.hpp"

#include <optional>

namespace gpipm::learning {

// The multi-class GP classifier behind the Classifier interface: fit() calls GpClassifier::fit with
// `fit_options`, predict_proba() returns GpClassifier::predict(...).probabilities.
class GpClassifierModel : public Classifier {
 public:
  explicit GpClassifierModel(FitOptions fit_options = {}, ProbabilityOptions probability_options = {});
  // An already trained classifier (e.g. from load_model); a later fit() replaces it using default FitOptions.
  static GpClassifierModel from_trained(GpClassifier model, ProbabilityOptions probability_options = {});

  std::string name() const override { return "GP (Laplace)"; }
  void fit(const Dataset& train) override;
  Eigen::MatrixXd predict_proba(const Eigen::MatrixXd& features) const override;
  Eigen::MatrixXd predict_with_novelty(const Eigen::MatrixXd& features, Eigen::VectorXd& novelty) const override;
  bool fitted() const override { return model_.has_value(); }
  std::string fit_summary() const override;
  int dimension() const override { return model_ ? model_->dimension() : 0; }
  const std::vector<std::string>& class_names() const override;

  // The trained classifier; throws LearningError before fit().
  const GpClassifier& model() const;
  const ProbabilityOptions& probability_options() const { return probability_options_; }

 private:
  FitOptions fit_options_;
  ProbabilityOptions probability_options_;
  std::optional<GpClassifier> model_;
};

}  // namespace gpipm::learning
