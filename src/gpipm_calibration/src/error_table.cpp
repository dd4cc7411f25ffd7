#include "gpipm_calibration/error_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gpipm::calibration {

ErrorRow error_row(const std::string& label, const std::vector<double>& errors) {
  ErrorRow row;
  row.label = label;
  row.count = errors.size();
  if (errors.empty()) return row;
  double sum = 0, sq = 0;
  for (double e : errors) {
    sum += e;
    sq += e * e;
    row.max = std::max(row.max, e);
  }
  const double n = static_cast<double>(errors.size());
  row.mean = sum / n;
  row.rmse = std::sqrt(sq / n);
  row.std = errors.size() > 1 ? std::sqrt(std::max(0.0, (sq - n * row.mean * row.mean) / (n - 1))) : 0.0;
  return row;
}

void ErrorTable::add(const std::string& label, const std::vector<double>& errors) {
  rows.push_back(error_row(label, errors));
  all_.insert(all_.end(), errors.begin(), errors.end());
  overall = error_row("Overall", all_);
}

ErrorTable ErrorTable::scaled(double factor, const std::string& new_unit) const {
  ErrorTable out;
  out.unit = new_unit;
  for (const auto& r : rows) {
    ErrorRow s = r;
    s.mean *= factor;
    s.std *= factor;
    s.rmse *= factor;
    s.max *= factor;
    out.rows.push_back(s);
  }
  out.all_ = all_;
  for (double& e : out.all_) e *= factor;
  out.overall = error_row("Overall", out.all_);
  return out;
}

std::string format_error_table(const ErrorTable& table, const std::string& title) {
  std::string out;
  char line[256];
  if (!title.empty()) out += title + "\n";
  std::snprintf(line, sizeof line, "%-24s %10s %10s %10s %10s %6s   (%s)\n", "Pose", "Mean", "Std", "RMSE", "Max", "N",
                table.unit.c_str());
  out += line;
  auto print = [&](const ErrorRow& r) {
    std::snprintf(line, sizeof line, "%-24s %10.4f %10.4f %10.4f %10.4f %6zu\n", r.label.c_str(), r.mean, r.std,
                  r.rmse, r.max, r.count);
    out += line;
  };
  for (const auto& r : table.rows) print(r);
  print(table.overall);
  return out;
}

}  // namespace gpipm::calibration
