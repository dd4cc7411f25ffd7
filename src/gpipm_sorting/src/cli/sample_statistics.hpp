#pragma once
// Summaries of measured samples for the sorting commands' tables.
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace gpipm::sorting {

// The middle value (the upper one of the two for an even count); 0 for none.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Mean and the half-width of its 95 % confidence interval (normal approximation: the evaluation has tens of worlds).
inline std::pair<double, double> mean_and_ci95(const std::vector<double>& v) {
  if (v.empty()) return {0.0, 0.0};
  double mean = 0;
  for (double x : v) mean += x;
  mean /= double(v.size());
  if (v.size() < 2) return {mean, 0.0};
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, 1.96 * std::sqrt(ss / double(v.size() - 1) / double(v.size()))};
}

}  // namespace gpipm::sorting
