#include "gpipm_learning/dataset.hpp"

#include "gpipm_learning/errors.hpp"

#include <cmath>
#include <string>

namespace gpipm::learning {

namespace {
std::string where(const Dataset& d) { return d.source.empty() ? std::string("data set") : d.source; }
}  // namespace

std::vector<std::size_t> Dataset::class_counts() const {
  std::vector<std::size_t> counts(class_names.size(), 0);
  for (int label : labels) {
    if (label >= 0 && static_cast<std::size_t>(label) < counts.size()) ++counts[static_cast<std::size_t>(label)];
  }
  return counts;
}

void Dataset::validate() const {
  if (labels.empty()) throw DataError(where(*this) + ": the data set is empty (no examples)");
  if (class_names.empty()) throw DataError(where(*this) + ": no class names are declared");
  if (features.cols() == 0) throw DataError(where(*this) + ": examples have no features (dimension 0)");
  if (static_cast<std::size_t>(features.rows()) != labels.size()) {
    throw DataError(where(*this) + ": " + std::to_string(features.rows()) + " feature rows but " +
                    std::to_string(labels.size()) + " labels");
  }
  if (!feature_names.empty() && static_cast<Eigen::Index>(feature_names.size()) != features.cols()) {
    throw DataError(where(*this) + ": " + std::to_string(feature_names.size()) + " feature names for " +
                    std::to_string(features.cols()) + " feature columns");
  }
  if (!groups.empty() && groups.size() != labels.size()) {
    throw DataError(where(*this) + ": " + std::to_string(groups.size()) + " group ids for " +
                    std::to_string(labels.size()) + " examples");
  }
  for (Eigen::Index i = 0; i < features.rows(); ++i) {
    for (Eigen::Index j = 0; j < features.cols(); ++j) {
      if (!std::isfinite(features(i, j))) {
        throw DataError(where(*this) + ": feature " + std::to_string(j) + " of example " + std::to_string(i) +
                        " is not finite (" + std::to_string(features(i, j)) + ")");
      }
    }
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] < 0 || labels[i] >= num_classes()) {
      throw DataError(where(*this) + ": label of example " + std::to_string(i) + " is " + std::to_string(labels[i]) +
                      ", outside [0, " + std::to_string(num_classes()) + ")");
    }
  }
}

Dataset Dataset::subset(const std::vector<std::size_t>& rows) const {
  Dataset out;
  out.class_names = class_names;
  out.feature_names = feature_names;
  out.source = source;
  out.label_column = label_column;
  out.features.resize(static_cast<Eigen::Index>(rows.size()), features.cols());
  out.labels.reserve(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k] >= labels.size()) {
      throw DataError(where(*this) + ": subset row " + std::to_string(rows[k]) + " is out of range (size " +
                      std::to_string(labels.size()) + ")");
    }
    out.features.row(static_cast<Eigen::Index>(k)) = features.row(static_cast<Eigen::Index>(rows[k]));
    out.labels.push_back(labels[rows[k]]);
    if (!groups.empty()) out.groups.push_back(groups[rows[k]]);
  }
  return out;
}

}  // namespace gpipm::learning
