#pragma once
// Which category each segmented object of a capture gets: one for the whole capture (--label, or a file's entry
// in --labels), per object by number (the segmenter's order from 1, as `gpipm segment` and the segmentation
// picture number them), or per object by position (the object whose centroid
// is nearest, within a radius). "" leaves an object out.
#include <Eigen/Core>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gpipm_perception/table_segmenter.hpp"

namespace gpipm::perception::dataset {

struct PlacedLabel {
  Eigen::Vector3f at = Eigen::Vector3f::Zero();  // in the cloud's frame, metres
  std::string label;
};

struct CaptureLabels {
  std::string where;                 // "FILE.yaml: KEY", for messages about it
  std::optional<std::string> whole;  // every object (or only the largest, with --largest)
  std::map<std::size_t, std::string> by_number;  // 1 = the first object
  std::vector<PlacedLabel> by_position;
  double radius = 0.05;
};

// A category must be a non-empty CSV field: no comma, quote or line break, no spaces at its ends. Why `label`
// cannot be one, or "" when it can.
std::string label_problem(const std::string& label);

// One label per object of `segmentation` ("" = none). `largest_only` gives a whole-capture label to the object with
// the most points alone. Positions that match no object are reported on stderr naming `labels.where`.
std::vector<std::string> object_labels(const CaptureLabels& labels, const TableSegmentation& segmentation,
                                       bool largest_only);

}  // namespace gpipm::perception::dataset
