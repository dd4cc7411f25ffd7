#ifndef GPIPM_INTERFACES__TYPE_SUPPORT_HPP_
#define GPIPM_INTERFACES__TYPE_SUPPORT_HPP_

#include <string>
#include <string_view>
#include <vector>

#include "dds/ddsc/dds_public_impl.h"
#include "gpipm_interfaces/yaml_options.hpp"

namespace gpipm_interfaces {

// What tools that do not know a message type at compile time (topic echo, recorder) need.
struct TypeSupport {
  const char* type_name;                     // "gpipm_interfaces::msg::X", the DDS type name
  const dds_topic_descriptor_t* descriptor;  // idlc's topic descriptor
  const char* idl_path;                      // relative path under share/gpipm_interfaces/idl
  // YAML of a C sample of this type (e.g. one taken with dds_take into a loan).
  std::string (*c_sample_to_yaml)(const void* c_sample, const YamlOptions& options);
};

// The type registered under `type_name`, or nullptr if there is none.
const TypeSupport* find_type(std::string_view type_name);

// Every message type, sorted by type name.
const std::vector<const TypeSupport*>& all_types();

// The IDL text of the type, preceded by every type it depends on (dependencies first, each
// once, preprocessor lines removed): the `omgidl` schema form MCAP expects. Embedded at build
// time. Identifiers are case-sensitive (idlc -f case-sensitive). Throws std::invalid_argument
// naming the type if it is unknown.
std::string idl_schema_text(std::string_view type_name);

}  // namespace gpipm_interfaces

#endif  // GPIPM_INTERFACES__TYPE_SUPPORT_HPP_
