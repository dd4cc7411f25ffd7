#pragma once
// The evaluation as one picture: per policy, the mean share of objects sorted into the right bin over the worlds,
// with its 95 % confidence interval as a whisker and the pooled share as a tick, so the gap between policies and
// its uncertainty read at a glance.
#include <string>
#include <vector>

namespace gpipm::sorting {

struct PolicyScore {
  std::string policy;
  double mean = 0;       // mean per-world share in the right bin, 0..1
  double half_width = 0; // of the 95 % confidence interval of the mean
  double pooled = 0;     // all objects of all worlds together, 0..1
};

// Throws std::runtime_error naming the path when it cannot be written.
void write_evaluation_png(const std::vector<PolicyScore>& scores, const std::string& title, const std::string& path);

}  // namespace gpipm::sorting
