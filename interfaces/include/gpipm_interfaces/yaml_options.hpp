#ifndef GPIPM_INTERFACES__YAML_OPTIONS_HPP_
#define GPIPM_INTERFACES__YAML_OPTIONS_HPP_

#include <cstddef>
#include <limits>

namespace gpipm_interfaces {

// How to_yaml() lays out a message.
struct YamlOptions {
  // Pass as max_array_elements to print every element.
  static constexpr std::size_t kUnlimited = std::numeric_limits<std::size_t>::max();

  // Spaces per nesting level of a mapping.
  int indent = 2;
  // Elements printed per sequence or array; the rest is summarised as "... (N more)".
  std::size_t max_array_elements = 32;
};

}  // namespace gpipm_interfaces

#endif  // GPIPM_INTERFACES__YAML_OPTIONS_HPP_
