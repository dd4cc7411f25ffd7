#include "gpipm_learning/domain_evaluation.hpp"

#include "gpipm_learning/evaluation_report.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace gpipm::learning {

namespace {

// Classes the target has examples of: the only recalls that mean anything on it.
std::vector<std::size_t> target_classes(const DomainEvaluation& e) {
  std::vector<std::size_t> out;
  if (e.settings.empty()) return out;
  const Eigen::MatrixXi& confusion = e.settings.front().metrics.confusion;
  for (Eigen::Index c = 0; c < confusion.rows(); ++c)
    if (confusion.row(c).sum() > 0) out.push_back(static_cast<std::size_t>(c));
  return out;
}

// "box called: carton 26, can 10, box 2": the confusion row of a target class, most frequent first.
std::string called(const DomainEvaluation& e, const Eigen::MatrixXi& confusion, std::size_t c) {
  std::vector<std::pair<int, std::size_t>> counts;
  for (Eigen::Index p = 0; p < confusion.cols(); ++p)
    if (confusion(static_cast<Eigen::Index>(c), p) > 0) counts.emplace_back(-confusion(static_cast<Eigen::Index>(c), p), p);
  std::sort(counts.begin(), counts.end());
  std::string out = e.class_names[c] + " called:";
  for (std::size_t i = 0; i < counts.size(); ++i)
    out += (i ? ", " : " ") + e.class_names[counts[i].second] + " " + std::to_string(-counts[i].first);
  return out;
}

}  // namespace

std::string format_domain_evaluation(const DomainEvaluation& e) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(4);
  const std::vector<std::size_t> present = target_classes(e);
  std::size_t width = 12;
  for (const DomainSetting& s : e.settings) width = std::max(width, s.training.size() + 1);
  const int w = static_cast<int>(width);
  out << e.classifier << ", tested on " << e.target << "\n";
  out << std::left << std::setw(14) << "setting" << std::setw(w) << "trained on" << std::right << std::setw(6)
      << "test" << std::setw(10) << "accuracy" << "  95 % CI         ";
  for (std::size_t c : present) out << " recall " << e.class_names[c];
  out << "\n";
  for (const DomainSetting& s : e.settings) {
    out << std::left << std::setw(14) << s.name << std::setw(w) << s.training << std::right << std::setw(6)
        << s.metrics.examples << std::setw(10) << s.metrics.accuracy << "  [" << s.accuracy_interval.low << ", "
        << s.accuracy_interval.high << "]";
    for (std::size_t c : present)
      out << std::setw(static_cast<int>(8 + e.class_names[c].size())) << s.metrics.true_positive_rate[c];
    out << "\n";
  }
  for (const DomainSetting& s : e.settings) {
    out << "\n== " << s.name << ": trained on " << s.training << ", tested on " << s.plan << "\n";
    for (const std::string& note : s.notes) out << "note: " << note << "\n";
    for (std::size_t c : present) out << called(e, s.metrics.confusion, c) << "\n";
    out << format_metrics(s.metrics);
  }
  return out.str();
}

}  // namespace gpipm::learning
