#pragma once
// PNG bar chart of an ErrorTable: one bar per pose (mean, with a +-std whisker and the RMSE marked).
#include <string>

#include "gpipm_calibration/error_table.hpp"

namespace gpipm::calibration {

void write_error_plot_png(const ErrorTable& table, const std::string& path, const std::string& title);

}  // namespace gpipm::calibration
