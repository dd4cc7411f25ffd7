#pragma once
// The perception parameters, declared once for both the components (on their node's store, so files, launch and
// `gpipm param` see them) and `gpipm segment` (on a store filled from a params file), with the same names,
// defaults and descriptions. Nested YAML maps give the dotted names (workspace.min, plane.distance, ...).
#include <gpipm/parameter_file.hpp>
#include <gpipm/parameter_store.hpp>

#include <string>

#include "gpipm_perception/bag_of_words.hpp"
#include "gpipm_perception/fpfh_features.hpp"
#include "gpipm_perception/segmentation_parameters.hpp"

namespace gpipm::perception {

// Throws gpipm::ParameterError (naming the parameter) for a wrong type or shape, std::invalid_argument from
// SegmentationParameters::validate for a value out of range.
SegmentationParameters declare_segmentation_parameters(gpipm::ParameterStore& store);
// The frame the workspace box is given in ("" = the cloud's own frame).
std::string declare_workspace_frame(gpipm::ParameterStore& store);
// Everything the TableSegmenter component declares (the algorithm's parameters and its workspace frame), for a
// tool that reads the component's section of a params file: a key the component has is accepted, though the
// tool does not use the frame; any other key is an error.
SegmentationParameters declare_table_segmenter_parameters(gpipm::ParameterStore& store);

struct DescriptionParameters {
  FpfhParameters fpfh;
  Pooling pooling = Pooling::max;
  float voxel_size = 0.005f;  // the object's points are downsampled to this before FPFH (0 = not)
  std::string codebook;       // file written by `gpipm segment --learn-codebook`
};
DescriptionParameters declare_description_parameters(gpipm::ParameterStore& store);

Pooling parse_pooling(const std::string& name);  // "max" or "sum"; std::invalid_argument otherwise

// `declare` (one of the above) on a store filled from the params file's section for `node` (or the defaults
// when `file` is empty), refusing keys that node does not have: what tools outside a container use.
template <class Declare>
auto parameters_from_file(const std::string& file, const std::string& node, Declare declare) {
  gpipm::ParameterStore store(node, file.empty() ? std::vector<gpipm::ParameterOverride>{}
                                                 : gpipm::load_parameter_file(file, node));
  auto p = declare(store);
  store.check_no_unused_overrides();
  return p;
}

}  // namespace gpipm::perception
