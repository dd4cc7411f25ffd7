#include "object_labels.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace gpipm::perception::dataset {

std::string label_problem(const std::string& label) {
  if (label.empty()) return "the category is empty";
  if (label.find_first_of(",\"\r\n") != std::string::npos || label.front() == ' ' || label.back() == ' ')
    return "the category '" + label + "' cannot be a CSV field (no comma, quote, line break or surrounding space)";
  return {};
}

namespace {

std::size_t largest_object(const TableSegmentation& s) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < s.objects.size(); ++i)
    if (s.objects[i].indices.size() > s.objects[best].indices.size()) best = i;
  return best;
}

// The object whose centroid is nearest to `at`, if within `radius`.
std::optional<std::size_t> nearest_object(const TableSegmentation& s, const Eigen::Vector3f& at, double radius) {
  std::optional<std::size_t> best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const double d = (s.objects[i].centroid - at).norm();
    if (d <= radius && d < best_distance) best_distance = d, best = i;
  }
  return best;
}

}  // namespace

std::vector<std::string> object_labels(const CaptureLabels& labels, const TableSegmentation& segmentation,
                                       bool largest_only) {
  const std::size_t n = segmentation.objects.size();
  std::vector<std::string> out(n);
  if (labels.whole && n > 0) {
    if (largest_only) out[largest_object(segmentation)] = *labels.whole;
    else std::fill(out.begin(), out.end(), *labels.whole);
  }
  for (const auto& [number, label] : labels.by_number) {
    if (number <= n) out[number - 1] = label;
    else std::fprintf(stderr, "  %s: no object %zu (%zu objects segmented)\n", labels.where.c_str(), number, n);
  }
  for (const PlacedLabel& p : labels.by_position) {
    if (const auto i = nearest_object(segmentation, p.at, labels.radius)) out[*i] = p.label;
    else
      std::fprintf(stderr, "  %s: no object within %.3f m of (%.3f %.3f %.3f) for '%s'\n", labels.where.c_str(),
                   labels.radius, p.at.x(), p.at.y(), p.at.z(), p.label.c_str());
  }
  return out;
}

}  // namespace gpipm::perception::dataset
