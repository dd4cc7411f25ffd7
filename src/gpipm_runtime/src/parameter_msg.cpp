#include "gpipm/parameter_msg.hpp"

#include <stdexcept>

namespace gpipm {

using MsgValue = gpipm_interfaces::msg::ParameterValue;

MsgValue to_msg(const ParameterValue& v) {
  MsgValue m;
  switch (v.type()) {
    case ParameterType::NotSet: m.type = MsgValue::NOT_SET; break;
    case ParameterType::Bool: m.type = MsgValue::BOOL; m.bool_value = v.get<bool>(); break;
    case ParameterType::Integer: m.type = MsgValue::INTEGER; m.integer_value = v.get<int64_t>(); break;
    case ParameterType::Double: m.type = MsgValue::DOUBLE; m.double_value = v.get<double>(); break;
    case ParameterType::String: m.type = MsgValue::STRING; m.string_value = v.get<std::string>(); break;
    case ParameterType::ByteArray:
      m.type = MsgValue::BYTE_ARRAY;
      m.byte_array_value = v.get<std::vector<uint8_t>>();
      break;
    case ParameterType::BoolArray:
      m.type = MsgValue::BOOL_ARRAY;
      for (bool b : v.get<std::vector<bool>>()) m.bool_array_value.push_back(b);
      break;
    case ParameterType::IntegerArray:
      m.type = MsgValue::INTEGER_ARRAY;
      m.integer_array_value = v.get<std::vector<int64_t>>();
      break;
    case ParameterType::DoubleArray:
      m.type = MsgValue::DOUBLE_ARRAY;
      m.double_array_value = v.get<std::vector<double>>();
      break;
    case ParameterType::StringArray:
      m.type = MsgValue::STRING_ARRAY;
      m.string_array_value = v.get<std::vector<std::string>>();
      break;
  }
  return m;
}

ParameterValue from_msg(const MsgValue& m) {
  switch (m.type) {
    case MsgValue::NOT_SET: return ParameterValue();
    case MsgValue::BOOL: return ParameterValue(static_cast<bool>(m.bool_value));
    case MsgValue::INTEGER: return ParameterValue(static_cast<int64_t>(m.integer_value));
    case MsgValue::DOUBLE: return ParameterValue(m.double_value);
    case MsgValue::STRING: return ParameterValue(m.string_value);
    case MsgValue::BYTE_ARRAY: return ParameterValue(std::vector<uint8_t>(m.byte_array_value));
    case MsgValue::BOOL_ARRAY: return ParameterValue(std::vector<bool>(m.bool_array_value.begin(), m.bool_array_value.end()));
    case MsgValue::INTEGER_ARRAY: return ParameterValue(std::vector<int64_t>(m.integer_array_value));
    case MsgValue::DOUBLE_ARRAY: return ParameterValue(std::vector<double>(m.double_array_value));
    case MsgValue::STRING_ARRAY: return ParameterValue(std::vector<std::string>(m.string_array_value));
  }
  throw std::invalid_argument("parameter value message has unknown type code " + std::to_string(m.type));
}

}  // namespace gpipm
