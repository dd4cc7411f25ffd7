#pragma once

#include "gpipm_learning/class_probabilities.hpp"
#include "gpipm_learning/classifier.hpp"

#include <memory>
#include <string>

namespace gpipm::learning {

// The kinds of model file, as named on their first line ("gpipm_learning gp_classifier" / "... svm_classifier").
enum class ModelFileKind { kGpClassifier, kSvmClassifier };

// Reads only the first line. Throws FileFormatError naming the file for a missing file, a file that is not a
// gpipm_learning model file, or a model kind this library does not know.
ModelFileKind model_file_kind(const std::string& path);

// Loads a model file of either kind: a GpClassifierModel (load_model; its predict_proba uses
// `gp_probabilities`) or an SvmClassifier (load_svm_model). Throws FileFormatError like those loaders.
std::shared_ptr<Classifier> load_classifier(const std::string& path, const ProbabilityOptions& gp_probabilities = {});

}  // namespace gpipm::learning
