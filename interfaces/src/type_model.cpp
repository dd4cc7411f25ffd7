#include "gpipm_interfaces/type_model.hpp"

#include <cctype>

namespace gpipm_interfaces::model {

const char* ros_primitive_name(Primitive p) {
  switch (p) {
    case Primitive::Bool: return "bool";
    case Primitive::Octet: return "byte";
    case Primitive::Char: return "char";
    case Primitive::Int8: return "int8";
    case Primitive::UInt8: return "uint8";
    case Primitive::Int16: return "int16";
    case Primitive::UInt16: return "uint16";
    case Primitive::Int32: return "int32";
    case Primitive::UInt32: return "uint32";
    case Primitive::Int64: return "int64";
    case Primitive::UInt64: return "uint64";
    case Primitive::Float32: return "float32";
    case Primitive::Float64: return "float64";
    case Primitive::String: return "string";
    case Primitive::WString: return "wstring";
    case Primitive::Struct: return "";
  }
  return "";
}

const char* idl_primitive_name(Primitive p) {
  switch (p) {
    case Primitive::Bool: return "boolean";
    case Primitive::Octet: return "octet";
    case Primitive::Char: return "char";
    case Primitive::Float32: return "float";
    case Primitive::Float64: return "double";
    default: return ros_primitive_name(p);
  }
}

std::string snake_case(const std::string& name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (i > 0 && std::isupper(c)) {
      const unsigned char prev = static_cast<unsigned char>(name[i - 1]);
      const bool next_lower = i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
      if (std::islower(prev) || std::isdigit(prev) || (std::isupper(prev) && next_lower)) out += '_';
    }
    out += static_cast<char>(std::tolower(c));
  }
  return out;
}

}  // namespace gpipm_interfaces::model
