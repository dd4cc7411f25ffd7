#include "gpipm_learning/standardizer.hpp"

#include "gpipm_learning/errors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace gpipm::learning {

Standardizer::Standardizer(Eigen::VectorXd mean, Eigen::VectorXd scale, std::vector<int> constant_features)
    : mean_(std::move(mean)), scale_(std::move(scale)), constant_features_(std::move(constant_features)) {
  if (mean_.size() != scale_.size()) {
    throw DataError("Standardizer: " + std::to_string(mean_.size()) + " means but " + std::to_string(scale_.size()) +
                    " scales");
  }
  for (Eigen::Index j = 0; j < scale_.size(); ++j) {
    if (!std::isfinite(mean_(j)) || !std::isfinite(scale_(j)) || !(scale_(j) > 0.0)) {
      throw DataError("Standardizer: feature " + std::to_string(j) + " has invalid mean/scale (" +
                      std::to_string(mean_(j)) + ", " + std::to_string(scale_(j)) + ")");
    }
  }
  for (int j : constant_features_) {
    if (j < 0 || j >= mean_.size()) throw DataError("Standardizer: constant feature index " + std::to_string(j) + " out of range");
  }
}

Standardizer Standardizer::fit(const Eigen::MatrixXd& x, double constant_threshold) {
  if (x.rows() == 0) throw DataError("Standardizer::fit: no examples");
  if (!x.allFinite()) throw DataError("Standardizer::fit: the features contain NaN or infinite values");
  Standardizer s;
  s.mean_ = x.colwise().mean().transpose();
  s.scale_.resize(x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const double sd = std::sqrt((x.col(j).array() - s.mean_(j)).square().mean());
    if (sd <= constant_threshold * std::max(1.0, std::abs(s.mean_(j)))) {
      s.scale_(j) = 1.0;
      s.constant_features_.push_back(static_cast<int>(j));
    } else {
      s.scale_(j) = sd;
    }
  }
  return s;
}

Eigen::MatrixXd Standardizer::transform(const Eigen::MatrixXd& x) const {
  if (x.cols() != mean_.size()) {
    throw DataError("Standardizer::transform: inputs have " + std::to_string(x.cols()) + " features, expected " +
                    std::to_string(mean_.size()));
  }
  return ((x.rowwise() - mean_.transpose()).array().rowwise() / scale_.transpose().array()).matrix();
}

}  // namespace gpipm::learning
