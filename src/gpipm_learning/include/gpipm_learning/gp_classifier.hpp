#pragma once

#include "gpipm_learning/class_probabilities.hpp"
#include "gpipm_learning/dataset.hpp"
#include "gpipm_learning/hyperparameter_search.hpp"
#include "gpipm_learning/laplace_mode.hpp"
#include "gpipm_learning/latent_prediction.hpp"
#include "gpipm_learning/rbf_kernel.hpp"
#include "gpipm_learning/standardizer.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gpipm::learning {

struct FitOptions {
  LaplaceOptions laplace;
  bool standardize = true;            // fit a Standardizer on the training features
  bool optimise = true;               // maximise the marginal likelihood; else use `theta` as given
  RbfHyperparameters theta;           // used when optimise == false
  HyperparameterSearchOptions search;
};

struct FitReport {
  RbfHyperparameters theta;
  double log_marginal_likelihood = 0.0;
  int evaluations = 0;                // marginal likelihood evaluations
  int newton_iterations = 0;          // of the final mode search
  double seconds = 0.0;
  std::vector<std::string> warnings;  // e.g. classes with a single example, constant features
};

struct Prediction {
  Eigen::MatrixXd probabilities;  // m x C, rows sum to 1
  std::vector<int> labels;        // argmax of each row
  Eigen::VectorXd confidence;     // the highest probability of each row
  LatentPrediction latent;        // latent mean (m x C) and covariances (C x C each)
};

// A trained multi-class GP classifier (softmax likelihood, Laplace approximation, shared RBF kernel).
class GpClassifier {
 public:
  // Validates `train` (DataError on empty data, NaN/inf, labels out of range, a declared class without
  // examples, fewer than two classes), standardises, optimises theta (or uses options.theta) and finds
  // the posterior mode. `progress` sees every optimiser iteration.
  static GpClassifier fit(const Dataset& train, const FitOptions& options = {},
                          const HyperparameterProgressCallback& progress = {});

  // Rebuilds a classifier from what a model file stores; the factors are recomputed at `latent_mode`,
  // which reproduces the trained model's predictions exactly.
  GpClassifier(Standardizer standardizer, Eigen::MatrixXd standardized_inputs, std::vector<int> labels,
               std::vector<std::string> class_names, RbfHyperparameters theta, double jitter,
               Eigen::MatrixXd latent_mode);
  // The same from a mode search's result on these inputs (its f and the factors at f), which saves the
  // refactorisation; the report records the search's Newton iterations and log marginal likelihood. A mode
  // without factors (empty E) is factorised here, as above.
  GpClassifier(Standardizer standardizer, Eigen::MatrixXd standardized_inputs, std::vector<int> labels,
               std::vector<std::string> class_names, RbfHyperparameters theta, double jitter, LaplaceMode mode);

  // Predictions for raw (unstandardised) features, m x d. Throws DataError on a dimension mismatch or
  // non-finite features.
  Prediction predict(const Eigen::MatrixXd& features, const ProbabilityOptions& options = {}) const;
  LatentPrediction predict_latent(const Eigen::MatrixXd& features) const;

  // Labels of `data` translated to this model's class indices by class name. Throws DataError naming the
  // class if `data` has examples of a class the model was not trained on.
  std::vector<int> model_labels(const Dataset& data) const;

  int num_classes() const { return static_cast<int>(class_names_.size()); }
  int dimension() const { return static_cast<int>(inputs_.cols()); }
  const std::vector<std::string>& class_names() const { return class_names_; }
  const RbfHyperparameters& theta() const { return theta_; }
  double jitter() const { return jitter_; }
  const Standardizer& standardizer() const { return standardizer_; }
  const Eigen::MatrixXd& standardized_inputs() const { return inputs_; }
  const std::vector<int>& labels() const { return labels_; }
  const Eigen::MatrixXd& latent_mode() const { return mode_f_; }
  const FitReport& report() const { return report_; }

 private:
  GpClassifier() = default;
  void check_features(const Eigen::MatrixXd& features) const;
  void check_parts() const;  // sizes and finiteness of what the constructors were given

  Standardizer standardizer_;
  Eigen::MatrixXd inputs_;  // standardised training inputs, n x d
  std::vector<int> labels_;
  std::vector<std::string> class_names_;
  RbfHyperparameters theta_;
  double jitter_ = 1e-8;
  Eigen::MatrixXd mode_f_;  // n x C
  Eigen::MatrixXd targets_;
  LaplaceFactors factors_;
  FitReport report_;
};

}  // namespace gpipm::learning
