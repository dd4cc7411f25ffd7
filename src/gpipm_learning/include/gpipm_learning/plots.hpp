#pragma once

// PNG plots of evaluation results (OpenCV drawing). Kept apart from the metrics so it can move to a
// visualisation package; it only needs plain counts and bins.

#include "gpipm_learning/classification_metrics.hpp"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace gpipm::learning {

// Confusion matrix image (8-bit BGR): rows are true classes, columns predicted classes, each cell shaded
// by its share of the row (white = 0, dark blue = all of the row) with the count written in it, class
// names on both axes. Throws DataError if the matrix is not square, has negative counts or its size
// differs from class_names.
cv::Mat render_confusion_matrix(const Eigen::MatrixXi& confusion, const std::vector<std::string>& class_names,
                                const std::string& title);

// Reliability diagram image (8-bit BGR): for each non-empty confidence bin a bar of its accuracy (with the
// example count above it and a tick at its mean confidence), the diagonal of perfect calibration, axes
// 0..1, and "<title>  ECE = x" as the heading. Throws DataError if there are no bins.
cv::Mat render_reliability_diagram(const std::vector<ReliabilityBin>& bins, double expected_calibration_error,
                                   const std::string& title);

// Both pictures of one evaluation: `<path_stem>_confusion.png` and `<path_stem>_reliability.png`, titled
// `title`. Returns the two paths written; gpipm::viz::PngWriteError names a file that cannot be written.
std::vector<std::string> write_evaluation_plots(const ClassificationMetrics& metrics, const std::string& title,
                                                const std::string& path_stem);

}  // namespace gpipm::learning
