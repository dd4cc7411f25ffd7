#pragma once
// Learning from the operator: a trained GP classifier extended by a few labelled examples without a new
// hyper-parameter search. The standardiser, theta and jitter are kept; only the posterior mode is searched
// again on the union, warm-started from the old mode, so an update costs a few factorisations instead of a
// full fit.

#include "gpipm_learning/gp_classifier.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gpipm::learning {

struct UpdateReport {
  int added = 0;              // examples appended
  int newton_iterations = 0;  // of the warm-started mode search
  int factorizations = 0;
  double seconds = 0.0;
};

// `model` trained further on `features` (m x d, raw, as given to predict) labelled `classes` (m names, each
// one of model.class_names()). The new rows start at the latent mean the old model predicts for them and the
// old rows at the old mode (initial a = [a_old; 0], since f = K a), so the result equals a fit with theta fixed
// on the union, standardised by the old standardiser. options.jitter is ignored (the model's is kept).
// Throws DataError for a size mismatch, a non-finite feature (naming its row) or a class the model does not
// know (naming it and listing the known ones: the bins of a session are fixed, so a new class is refused
// rather than added); NumericalError if the mode search fails. `report`, if given, is filled in.
GpClassifier update_classifier(const GpClassifier& model, const Eigen::MatrixXd& features,
                               const std::vector<std::string>& classes, const LaplaceOptions& options = {},
                               UpdateReport* report = nullptr);

}  // namespace gpipm::learning
