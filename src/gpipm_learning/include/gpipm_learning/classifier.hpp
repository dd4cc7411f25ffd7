#pragma once

#include "gpipm_learning/dataset.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace gpipm::learning {

// What the evaluation needs from a classifier, so the GP and the SVM baseline are run the same way.
class Classifier {
 public:
  virtual ~Classifier() = default;

  // Short name for tables and plot titles, e.g. "GP (Laplace)".
  virtual std::string name() const = 0;

  // Trains on `train`, replacing any earlier model. The model's classes are train.class_names, in that
  // order; every one of them must have at least one example (DataError otherwise).
  virtual void fit(const Dataset& train) = 0;

  // m x C class probabilities for raw (unstandardised) features, m x d; rows sum to 1 and column c is
  // class c of the training set. Throws LearningError if fit() has not succeeded, DataError on a
  // dimension mismatch or non-finite features.
  virtual Eigen::MatrixXd predict_proba(const Eigen::MatrixXd& features) const = 0;

  virtual bool fitted() const = 0;

  // One line about the last fit (chosen hyper-parameters), for logs; empty before fit().
  virtual std::string fit_summary() const = 0;

  // The model's classes: column c of predict_proba() is class_names()[c]. Empty before fit().
  virtual const std::vector<std::string>& class_names() const = 0;

  // Number of features the model expects; 0 before fit(). (Last, so that the earlier slots keep their places.)
  virtual int dimension() const = 0;

  // predict_proba(features), and in `novelty` how unlike the training data each view is, in one prediction: the
  // GP's latent variance relative to the prior's (open_set.hpp's novelty_scores; 0 like training, 1 unlike any
  // of it). A classifier without such a measure (the SVM) leaves `novelty` empty.
  virtual Eigen::MatrixXd predict_with_novelty(const Eigen::MatrixXd& features, Eigen::VectorXd& novelty) const {
    novelty.resize(0);
    return predict_proba(features);
  }
};

// Labels of `data` translated to the indices of `model_classes` by class name (for evaluating a trained model
// on another file, whose classes may be listed in another order). Throws DataError naming the source, example
// and class if `data` has a label out of range or an example of a class not in `model_classes`.
std::vector<int> labels_in_model_order(const Dataset& data, const std::vector<std::string>& model_classes);

}  // namespace gpipm::learning
