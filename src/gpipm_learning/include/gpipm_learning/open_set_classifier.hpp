#pragma once
// The GP classifier with an "unknown" class: its classes are the training set's followed by kUnknownClass, and
// predict_proba() gives every view the probability that it is unlike all of them (open_set.hpp). fit() trains
// the GP and calibrates the novelty threshold on the same data, so the Recogniser and the evaluation run it like
// any classifier.
#include "gpipm_learning/classifier.hpp"
#include "gpipm_learning/gp_classifier_model.hpp"
#include "gpipm_learning/open_set.hpp"

#include <optional>

namespace gpipm::learning {

class OpenSetGpClassifier : public Classifier {
 public:
  explicit OpenSetGpClassifier(OpenSetOptions options = {}, FitOptions fit_options = {});
  // An already trained GP and its calibration (e.g. from a model file and a threshold parameter).
  OpenSetGpClassifier(GpClassifier model, OpenSetCalibration calibration);

  std::string name() const override { return "GP (Laplace), open set"; }
  void fit(const Dataset& train) override;
  Eigen::MatrixXd predict_proba(const Eigen::MatrixXd& features) const override;
  Eigen::MatrixXd predict_with_novelty(const Eigen::MatrixXd& features, Eigen::VectorXd& novelty) const override;
  bool fitted() const override { return gp_.fitted() && calibration_.has_value(); }
  std::string fit_summary() const override;
  const std::vector<std::string>& class_names() const override { return names_; }
  int dimension() const override { return gp_.dimension(); }

  const GpClassifier& model() const { return gp_.model(); }
  // Throws LearningError before fit().
  const OpenSetCalibration& calibration() const;

 private:
  OpenSetOptions options_;
  GpClassifierModel gp_;
  std::optional<OpenSetCalibration> calibration_;
  std::vector<std::string> names_;  // the model's classes, then kUnknownClass
};

}  // namespace gpipm::learning
