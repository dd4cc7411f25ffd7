#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace gpipm::learning {

// A labelled classification data set: one example per row of `features`, labels are indices into
// `class_names`. `groups` optionally names the physical object instance each row was recorded from
// (used by leave-one-instance-out evaluation); it is either empty or has one entry per row.
struct Dataset {
  Eigen::MatrixXd features;  // n x d
  std::vector<int> labels;   // n, each in [0, class_names.size())
  std::vector<std::string> class_names;
  std::vector<std::string> feature_names;  // empty or d entries
  std::vector<std::string> groups;         // empty or n entries
  std::string source;                      // where the data came from (file name), for messages
  std::string label_column;                // which column held the labels, for messages; empty: no labels

  std::size_t size() const { return labels.size(); }
  int dimension() const { return static_cast<int>(features.cols()); }
  int num_classes() const { return static_cast<int>(class_names.size()); }

  // Number of examples of each class (size num_classes()).
  std::vector<std::size_t> class_counts() const;

  // Throws DataError naming the source, row and column when: the set is empty, it has no classes or no
  // features, sizes disagree, a feature is NaN or infinite, or a label is outside [0, num_classes()).
  void validate() const;

  // The rows listed in `rows` (in that order), keeping class names, feature names and groups.
  Dataset subset(const std::vector<std::size_t>& rows) const;
};

}  // namespace gpipm::learning
