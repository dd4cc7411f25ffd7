#pragma once

#include "gpipm_learning/classification_metrics.hpp"
#include "gpipm_learning/cross_validation.hpp"

#include <string>

namespace gpipm::learning {

// Plain-text report of one evaluation: accuracy, NLPP, ECE, a table of per-class counts and true-positive
// rates, the confusion matrix (rows true, columns predicted) and the reliability bins.
std::string format_metrics(const ClassificationMetrics& metrics);

// format_metrics with a heading naming the classifier and fold plan, and one line per fold.
std::string format_cross_validation(const CrossValidationResult& result);

}  // namespace gpipm::learning
