#include "gpipm_scene/class_belief.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace gpipm::scene {

std::vector<double> ClassBelief::checked_log(const std::vector<double>& probabilities, double floor) {
  if (probabilities.empty()) throw std::invalid_argument("ClassBelief::fuse: empty probability vector");
  if (!log_sum_.empty() && probabilities.size() != log_sum_.size()) {
    throw std::invalid_argument("ClassBelief::fuse: " + std::to_string(probabilities.size()) +
                                " class probabilities for a belief over " + std::to_string(log_sum_.size()) +
                                " classes");
  }
  std::vector<double> logs(probabilities.size());
  for (std::size_t k = 0; k < probabilities.size(); ++k) {
    if (!std::isfinite(probabilities[k]) || probabilities[k] < 0 || probabilities[k] > 1) {
      std::ostringstream message;
      message << "ClassBelief::fuse: probability[" << k << "] = " << probabilities[k] << " is not in [0, 1]";
      throw std::invalid_argument(message.str());
    }
    logs[k] = std::log(std::max(probabilities[k], floor));
  }
  if (log_sum_.empty()) log_sum_.assign(probabilities.size(), 0.0);
  return logs;
}

void ClassBelief::fuse(const std::vector<double>& probabilities, double floor) {
  const std::vector<double> logs = checked_log(probabilities, floor);
  for (std::size_t k = 0; k < logs.size(); ++k) log_sum_[k] += logs[k];
  ++views_;
  ++independent_;
  normalise();
}

void ClassBelief::fuse_view(const std::vector<double>& probabilities, double floor, std::uint64_t key) {
  std::vector<double> logs = checked_log(probabilities, floor);
  const auto earlier = keyed_.find(key);
  for (std::size_t k = 0; k < logs.size(); ++k)
    log_sum_[k] += logs[k] - (earlier == keyed_.end() ? 0.0 : earlier->second[k]);
  keyed_[key] = std::move(logs);
  ++views_;
  normalise();
}

// With the largest term factored out, so that many views cannot underflow.
void ClassBelief::normalise() {
  const double top = *std::max_element(log_sum_.begin(), log_sum_.end());
  probabilities_.resize(log_sum_.size());
  double sum = 0;
  for (std::size_t k = 0; k < log_sum_.size(); ++k) sum += probabilities_[k] = std::exp(log_sum_[k] - top);
  for (double& p : probabilities_) p /= sum;
}

int ClassBelief::most_likely() const {
  if (probabilities_.empty()) return -1;
  return static_cast<int>(std::max_element(probabilities_.begin(), probabilities_.end()) - probabilities_.begin());
}

double ClassBelief::confidence() const {
  return probabilities_.empty() ? 0.0 : *std::max_element(probabilities_.begin(), probabilities_.end());
}

}  // namespace gpipm::scene
