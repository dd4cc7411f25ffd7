#pragma once
// Open set: telling "unlike everything the model was trained on" from "one of the known classes".
//
// The novelty of a test point is its latent predictive variance relative to the prior's, averaged over the
// classes: (1/C) sum_c Sigma_cc(x*) / a^2. It is 1 where the training inputs say nothing about the latent
// functions (far from all of them) and small where they pin them down. Measured on the simulator's 11
// categories with 3 left out (per view, unseen views against held-out views of known objects) it separated
// them better than the softmax confidence or entropy (AUROC 0.93 against 0.65-0.69 for bowl, mug, banana left
// out; README of issue 25 for the figures).
//
// The threshold is calibrated on known data only: the score's quantile over held-out views of known objects,
// from folds that leave whole objects (groups) out, with the hyper-parameters kept (one mode search a fold).
#include "gpipm_learning/dataset.hpp"
#include "gpipm_learning/gp_classifier.hpp"

#include <Eigen/Core>

#include <string>

namespace gpipm::learning {

// The name of the extra class an open-set prediction appends after the model's classes.
extern const char* const kUnknownClass;

// Novelty of every test point of `latent` (a prediction of `model`), m values, each >= 0.
Eigen::VectorXd novelty_scores(const GpClassifier& model, const LatentPrediction& latent);

struct OpenSetOptions {
  double quantile = 0.95;  // the threshold is this quantile of held-out known views' novelty
  int folds = 5;           // calibration folds (whole groups held out)
  double sharpness = 8.0;  // of the per-view unknown probability around the threshold (see unknown_probability)
};

struct OpenSetCalibration {
  double threshold = 0.0;  // novelty above which a view is more likely unknown than known
  double sharpness = 8.0;
  std::size_t held_out = 0;  // views the quantile was taken over
  std::string plan;          // how it was made, for logs ("95 % quantile of 530 held-out views, 5 folds of ...")
};

// Calibrates on `train` (the data `model` was fitted on: same classes, features and hyper-parameters). The folds
// hold out whole groups, a class's groups spread over the folds; without groups they are stratified by view and
// `plan` says so (sibling views then stay in training: the threshold comes out lower). Throws DataError naming
// the option for quantile outside (0, 1), folds < 2, sharpness <= 0, or fewer examples than folds.
OpenSetCalibration calibrate_open_set(const Dataset& train, const GpClassifier& model, const OpenSetOptions& options = {});

// The probability that a view of novelty `novelty` is of no known class: 1 / (1 + (threshold / novelty)^sharpness),
// 0.5 at the threshold, towards 0 below it and 1 above it. Throws DataError if threshold <= 0.
double unknown_probability(double novelty, const OpenSetCalibration& calibration);

// m x (C+1): the known classes' probabilities times (1 - u), then u = unknown_probability(novelty). Rows still
// sum to 1, so the scene model fuses "unknown" over views like any class.
Eigen::MatrixXd open_set_probabilities(const Eigen::MatrixXd& probabilities, const Eigen::VectorXd& novelty,
                                       const OpenSetCalibration& calibration);

}  // namespace gpipm::learning
