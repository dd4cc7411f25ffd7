#include "gpipm/parameter_msg.hpp"

#include <stdexcept>

namespace gpipm {

using MsgValue = rcl_interfaces::msg::ParameterValue;
using T = rcl_interfaces::msg::ParameterType;

MsgValue to_msg(const ParameterValue& v) {
  MsgValue m;
  switch (v.type()) {
    case ParameterType::NotSet: m.type = T::PARAMETER_NOT_SET; break;
    case ParameterType::Bool: m.type = T::PARAMETER_BOOL; m.bool_value = v.get<bool>(); break;
    case ParameterType::Integer: m.type = T::PARAMETER_INTEGER; m.integer_value = v.get<int64_t>(); break;
    case ParameterType::Double: m.type = T::PARAMETER_DOUBLE; m.double_value = v.get<double>(); break;
    case ParameterType::String: m.type = T::PARAMETER_STRING; m.string_value = v.get<std::string>(); break;
    case ParameterType::ByteArray:
      m.type = T::PARAMETER_BYTE_ARRAY;
      m.byte_array_value = v.get<std::vector<uint8_t>>();
      break;
    case ParameterType::BoolArray:
      m.type = T::PARAMETER_BOOL_ARRAY;
      for (bool b : v.get<std::vector<bool>>()) m.bool_array_value.push_back(b);
      break;
    case ParameterType::IntegerArray:
      m.type = T::PARAMETER_INTEGER_ARRAY;
      m.integer_array_value = v.get<std::vector<int64_t>>();
      break;
    case ParameterType::DoubleArray:
      m.type = T::PARAMETER_DOUBLE_ARRAY;
      m.double_array_value = v.get<std::vector<double>>();
      break;
    case ParameterType::StringArray:
      m.type = T::PARAMETER_STRING_ARRAY;
      m.string_array_value = v.get<std::vector<std::string>>();
      break;
  }
  return m;
}

ParameterValue from_msg(const MsgValue& m) {
  switch (m.type) {
    case T::PARAMETER_NOT_SET: return ParameterValue();
    case T::PARAMETER_BOOL: return ParameterValue(static_cast<bool>(m.bool_value));
    case T::PARAMETER_INTEGER: return ParameterValue(static_cast<int64_t>(m.integer_value));
    case T::PARAMETER_DOUBLE: return ParameterValue(m.double_value);
    case T::PARAMETER_STRING: return ParameterValue(m.string_value);
    case T::PARAMETER_BYTE_ARRAY: return ParameterValue(std::vector<uint8_t>(m.byte_array_value));
    case T::PARAMETER_BOOL_ARRAY: return ParameterValue(std::vector<bool>(m.bool_array_value.begin(), m.bool_array_value.end()));
    case T::PARAMETER_INTEGER_ARRAY: return ParameterValue(std::vector<int64_t>(m.integer_array_value));
    case T::PARAMETER_DOUBLE_ARRAY: return ParameterValue(std::vector<double>(m.double_array_value));
    case T::PARAMETER_STRING_ARRAY: return ParameterValue(std::vector<std::string>(m.string_array_value));
  }
  throw std::invalid_argument("parameter value message has unknown type code " + std::to_string(m.type));
}

}  // namespace gpipm
