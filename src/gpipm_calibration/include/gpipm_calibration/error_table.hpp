#pragma once
// Per-pose 3D error statistics in the form of the thesis's tables 4.3-4.5 (mean and std per pose, overall).
#include <string>
#include <vector>

namespace gpipm::calibration {

struct ErrorRow {
  std::string label;  // the pose / view
  double mean = 0;    // mean point error
  double std = 0;     // standard deviation of the point errors
  double rmse = 0;    // sqrt(mean squared point error)
  double max = 0;
  size_t count = 0;
};

struct ErrorTable {
  std::string unit;  // "mm", "units", "px" ...
  std::vector<ErrorRow> rows;
  ErrorRow overall;  // over every point of every row

  // Adds a row from the point errors (distances) of one pose and updates the overall row.
  void add(const std::string& label, const std::vector<double>& errors);
  ErrorTable scaled(double factor, const std::string& new_unit) const;  // e.g. board units -> mm

 private:
  std::vector<double> all_;
};

ErrorRow error_row(const std::string& label, const std::vector<double>& errors);

// "Pose | Mean | Std | RMSE | Max | N" text table, one line per row and the overall row last.
std::string format_error_table(const ErrorTable& table, const std::string& title = "");

}  // namespace gpipm::calibration
