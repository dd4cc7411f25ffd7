#include "gpipm_learning/evaluation_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <sstream>

namespace gpipm::learning {

namespace {

std::string printf_string(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string printf_string(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

}  // namespace

std::string format_metrics(const ClassificationMetrics& m) {
  std::ostringstream out;
  out << printf_string("examples %zu  accuracy %.4f  NLPP %.4f  ECE %.4f\n", m.examples, m.accuracy,
                       m.negative_log_predictive_probability, m.expected_calibration_error);
  std::size_t width = 5;  // wide enough for "<index> <name>" in the confusion matrix rows
  for (std::size_t c = 0; c < m.class_names.size(); ++c)
    width = std::max(width, std::to_string(c).size() + 1 + m.class_names[c].size());
  const int w = static_cast<int>(width);
  out << printf_string("%-*s %8s %8s\n", w, "class", "examples", "TPR");
  for (std::size_t c = 0; c < m.class_names.size(); ++c) {
    const int count = m.confusion.row(static_cast<Eigen::Index>(c)).sum();
    const double tpr = m.true_positive_rate[c];
    out << printf_string("%-*s %8d ", w, m.class_names[c].c_str(), count)
        << (std::isnan(tpr) ? std::string("     n/a") : printf_string("%8.4f", tpr)) << '\n';
  }
  out << "confusion matrix (rows: true class, columns: predicted class)\n";
  out << printf_string("%-*s", w, "");
  for (std::size_t c = 0; c < m.class_names.size(); ++c) out << printf_string(" %6zu", c);
  out << '\n';
  for (std::size_t r = 0; r < m.class_names.size(); ++r) {
    out << printf_string("%-*s", w, (std::to_string(r) + " " + m.class_names[r]).substr(0, width).c_str());
    for (std::size_t c = 0; c < m.class_names.size(); ++c)
      out << printf_string(" %6d", m.confusion(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)));
    out << '\n';
  }
  out << "reliability (confidence bin: examples, mean confidence, accuracy)\n";
  for (const ReliabilityBin& b : m.reliability) {
    if (b.count == 0) continue;
    out << printf_string("  [%.2f, %.2f): %5zu  %.4f  %.4f\n", b.lower, b.upper, b.count, b.mean_confidence, b.accuracy);
  }
  return out.str();
}

std::string format_cross_validation(const CrossValidationResult& result) {
  std::ostringstream out;
  out << result.classifier << ", " << result.plan << printf_string(", %.1f s\n", result.seconds);
  for (const FoldOutcome& f : result.folds) {
    out << printf_string("  %-12s train %5zu test %5zu accuracy %.4f fit %7.2f s  ", f.name.c_str(), f.train_size,
                         f.test_size, f.accuracy, f.fit_seconds)
        << f.fit_summary << '\n';
  }
  out << format_metrics(result.metrics);
  return out.str();
}

}  // namespace gpipm::learning
