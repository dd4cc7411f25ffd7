#pragma once
// Conversion between gpipm::ParameterValue and its message form, rcl_interfaces/msg/ParameterValue (used by the
// parameter services and the container). gpipm::ParameterType numbers types as rcl_interfaces/msg/ParameterType.
#include <rcl_interfaces/msg/parameter.hpp>
#include <rcl_interfaces/msg/parameter_type.hpp>
#include <rcl_interfaces/msg/parameter_value.hpp>

#include "gpipm/parameter_store.hpp"
#include "gpipm/parameter_value.hpp"

namespace gpipm {

rcl_interfaces::msg::ParameterValue to_msg(const ParameterValue& value);
// Throws std::invalid_argument for an unknown type code.
ParameterValue from_msg(const rcl_interfaces::msg::ParameterValue& value);

}  // namespace gpipm
