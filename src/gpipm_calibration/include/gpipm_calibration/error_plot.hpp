#pragma once
// PNG bar chart of an ErrorTable: one bar per pose (mean, with a +-std whisker and the RMSE marked), and the overall
// bar when the table has one (overall.count > 0).
#include <string>
#include <vector>

#include "gpipm_calibration/error_table.hpp"

namespace gpipm::calibration {

// Throws gpipm::viz::PngWriteError (a std::runtime_error) naming the file when it cannot be written.
void write_error_plot_png(const ErrorTable& table, const std::string& path, const std::string& title);

// Bar labels: the names without the folder they all share (a view's file name), and names longer than max_chars
// cut in the middle ("left_camera..._view14.png") so that both ends, which tell views apart, stay.
std::vector<std::string> plot_labels(const std::vector<std::string>& names, size_t max_chars = 28);

}  // namespace gpipm::calibration
