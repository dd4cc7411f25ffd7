#pragma once
// Conversion between gpipm::ParameterValue and its message form (used by parameter services and the container).
#include <gpipm_interfaces/msg/parameter.hpp>
#include <gpipm_interfaces/msg/parameter_value.hpp>

#include "gpipm/parameter_store.hpp"
#include "gpipm/parameter_value.hpp"

namespace gpipm {

gpipm_interfaces::msg::ParameterValue to_msg(const ParameterValue& value);
// Throws std::invalid_argument for an unknown type code.
ParameterValue from_msg(const gpipm_interfaces::msg::ParameterValue& value);

}  // namespace gpipm
