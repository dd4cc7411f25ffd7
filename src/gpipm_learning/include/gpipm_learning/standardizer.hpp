#pragma once

#include <Eigen/Core>

#include <vector>

namespace gpipm::learning {

// Per-feature affine map x -> (x - mean) / scale, fitted on training data with the population standard
// deviation. A constant feature (std below `constant_threshold` times max(1, |mean|)) is only centred
// (scale 1) and listed in constant_features() so callers can warn about it.
class Standardizer {
 public:
  Standardizer() = default;
  // Rebuilds a fitted map (e.g. from a model file); throws DataError on sizes or non-positive scales.
  Standardizer(Eigen::VectorXd mean, Eigen::VectorXd scale, std::vector<int> constant_features = {});

  // Throws DataError if `x` has no rows or contains non-finite values.
  static Standardizer fit(const Eigen::MatrixXd& x, double constant_threshold = 1e-12);

  // Throws DataError if the number of columns differs from dimension().
  Eigen::MatrixXd transform(const Eigen::MatrixXd& x) const;

  int dimension() const { return static_cast<int>(mean_.size()); }
  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& scale() const { return scale_; }
  const std::vector<int>& constant_features() const { return constant_features_; }

 private:
  Eigen::VectorXd mean_;
  Eigen::VectorXd scale_;
  std::vector<int> constant_features_;
};

}  // namespace gpipm::learning
