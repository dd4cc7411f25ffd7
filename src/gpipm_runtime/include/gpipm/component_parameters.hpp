#pragma once
// The parameters a component declares, installed beside the component index as
// share/<pkg>/component_parameters/<Class>.yaml, so that a configuration is checked before anything starts
// (`gpipm launch --print`, `gpipm component load`, a container's load service) and listed by
// `gpipm component types -v`. The file is the one written description; a container refuses a component whose
// constructor declares something else, so the file cannot drift from the code.
//
//   class: gpipm_perception::TableSegmenter
//   node_name: table_segmenter          # the name the component gives itself
//   parameters:
//     voxel_leaf: {type: double, default: 0.005, min: 0.001, max: 0.1, description: "voxel grid leaf (m)"}
//     frame: {type: string, default: "", read_only: true, description: "..."}
#include <optional>
#include <string>
#include <vector>

#include "gpipm/component_loader.hpp"
#include "gpipm/parameter_file.hpp"
#include "gpipm/parameter_store.hpp"
#include "gpipm/parameter_value.hpp"

namespace gpipm {

struct DeclaredParameter {
  std::string name;
  ParameterType type = ParameterType::NotSet;  // NotSet: accepts any value
  ParameterValue default_value;
  std::string description;
  bool read_only = false;
  std::optional<double> min, max;  // inclusive, for numbers and each element of number arrays
  int line = 0;                    // in the file
};

struct ComponentParameters {
  std::string class_name;
  std::string node_name;
  std::string file;
  std::vector<DeclaredParameter> parameters;

  const DeclaredParameter* find(const std::string& name) const;
  std::vector<std::string> names() const;
};

// Throws ComponentError naming path:line and the key for anything malformed.
ComponentParameters load_component_parameters(const std::string& path);

// The declaration file of an indexed component, or nullopt when it installed none.
std::optional<ComponentParameters> find_component_parameters(const ComponentInfo& info);

// "" when `value` suits the declaration, else why not ("is a string, declared as double", "is 0, below the
// minimum 0.001").
std::string check_declared_value(const DeclaredParameter& declaration, const ParameterValue& value);

// One line per problem with the overrides a node (fully qualified name `node_fqn`) would get: a name it does not
// declare (unless the override came from a pattern ending in a wildcard), a value of the wrong type or out of
// range. Each line names the override's source and the node, and suggests close names.
std::vector<std::string> check_overrides(const ComponentParameters& declared, const std::string& node_fqn,
                                         const std::vector<ParameterOverride>& overrides);

// Where the declarations a constructed node made differ from its file (a name or a type), one line each.
std::vector<std::string> compare_declarations(const ComponentParameters& declared,
                                              const std::vector<ParameterDescriptor>& actual);

// The file's text for these declarations (what gpipm_describe_component writes).
std::string to_yaml(const ComponentParameters& declared);

}  // namespace gpipm
