#pragma once

#include "gpipm_learning/svm_classifier.hpp"

#include <string>

namespace gpipm::learning {

// Version written by save_svm_model and the only one load_svm_model accepts.
constexpr int kSvmModelFormatVersion = 1;

// Writes a self-describing text file: the magic line "gpipm_learning svm_classifier", "format_version 1",
// the SVM type and kernel, C, gamma, the inner accuracy, class names, standardiser, then libsvm's model (its
// class order, support vector counts, rho, the Platt parameters probA and probB, and every support vector
// with its dual coefficients). Doubles are written with 17 significant digits, so loading reproduces
// predict_proba exactly. Throws LearningError if `model` is not fitted, FileFormatError if the file cannot
// be written or a class name contains a line break.
void save_svm_model(const SvmClassifier& model, const std::string& path);

// Reads a file written by save_svm_model. Throws FileFormatError naming the file, line and problem for a
// missing file, another format (a GP model file included) or version, a truncated file, an unreadable value
// or contents that do not fit together.
SvmClassifier load_svm_model(const std::string& path);

}  // namespace gpipm::learning
