// The schema model both front ends fill (omgidl_schema.cpp, ros2msg_schema.cpp): names, spellings, look-ups.
#include "gpipm_bag/message_schema.hpp"

#include <utility>

namespace gpipm::bag {

SchemaError::SchemaError(const std::string& message, int line, int column, std::string token)
    : std::runtime_error(message), line_(line), column_(column), token_(std::move(token)) {}

std::size_t primitive_size(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::boolean:
    case PrimitiveKind::octet:
    case PrimitiveKind::char8:
    case PrimitiveKind::int8:
    case PrimitiveKind::uint8: return 1;
    case PrimitiveKind::int16:
    case PrimitiveKind::uint16: return 2;
    case PrimitiveKind::int32:
    case PrimitiveKind::uint32:
    case PrimitiveKind::float32: return 4;
    case PrimitiveKind::int64:
    case PrimitiveKind::uint64:
    case PrimitiveKind::float64: return 8;
  }
  return 1;
}

const char* primitive_name(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::boolean: return "boolean";
    case PrimitiveKind::octet: return "octet";
    case PrimitiveKind::char8: return "char";
    case PrimitiveKind::int8: return "int8";
    case PrimitiveKind::uint8: return "uint8";
    case PrimitiveKind::int16: return "int16";
    case PrimitiveKind::uint16: return "uint16";
    case PrimitiveKind::int32: return "int32";
    case PrimitiveKind::uint32: return "uint32";
    case PrimitiveKind::int64: return "int64";
    case PrimitiveKind::uint64: return "uint64";
    case PrimitiveKind::float32: return "float";
    case PrimitiveKind::float64: return "double";
  }
  return "?";
}

std::string TypeNode::spelling() const {
  switch (kind) {
    case Kind::primitive: return primitive_name(primitive);
    case Kind::string: {
      const std::string base = wide ? "wstring" : "string";
      return bound ? base + "<" + std::to_string(bound) + ">" : base;
    }
    case Kind::sequence:
      return "sequence<" + element->spelling() + (bound ? ", " + std::to_string(bound) : std::string()) + ">";
    case Kind::array: {
      std::string s = element->spelling();
      for (const std::uint64_t d : dimensions) s += "[" + std::to_string(d) + "]";
      return s;
    }
    case Kind::structure: return structure->name;
    case Kind::enumeration: return enumeration->name;
  }
  return "?";
}

const std::string* EnumDef::name_of(std::int64_t value) const {
  for (const auto& [name, v] : enumerators)
    if (v == value) return &name;
  return nullptr;
}

MessageSchema::MessageSchema() = default;

const TypeNode* MessageSchema::add_node(TypeNode n) {
  nodes_.push_back(std::move(n));
  return &nodes_.back();
}

const TypeNode* MessageSchema::add_primitive(PrimitiveKind kind) {
  TypeNode n;
  n.kind = TypeNode::Kind::primitive;
  n.primitive = kind;
  return add_node(std::move(n));
}
MessageSchema::MessageSchema(MessageSchema&&) noexcept = default;
MessageSchema& MessageSchema::operator=(MessageSchema&&) noexcept = default;
MessageSchema::~MessageSchema() = default;

namespace {

// "a/b/C" (ROS) and "::a::b::C" both mean "a::b::C".
std::string normalized_name(std::string_view name) {
  std::string out;
  for (const char c : name) {
    if (c == '/') out += "::";
    else out += c;
  }
  if (out.rfind("::", 0) == 0) out.erase(0, 2);
  return out;
}

}  // namespace

const StructDef* MessageSchema::find_struct(std::string_view qualified_name) const {
  auto it = structs_.find(normalized_name(qualified_name));
  // A ROS name ("pkg/msg/Name") also finds the struct rmw's DDS IDL names "pkg::msg::dds_::Name_".
  if (it == structs_.end() && qualified_name.find('/') != std::string_view::npos) {
    std::string dds = normalized_name(qualified_name);
    const std::size_t last = dds.rfind("::");
    if (last != std::string::npos) it = structs_.find(dds.substr(0, last) + "::dds_::" + dds.substr(last + 2) + "_");
  }
  return it == structs_.end() || !it->second->defined ? nullptr : it->second.get();
}

const StructDef& MessageSchema::root(std::string_view qualified_name) const {
  if (const StructDef* s = find_struct(qualified_name)) return *s;
  std::string defined;
  for (const StructDef* s : struct_order_) defined += (defined.empty() ? "" : ", ") + s->name;
  throw SchemaError("omgidl schema does not define struct '" + std::string(qualified_name) + "' (it defines: " +
                        (defined.empty() ? std::string("no structs") : defined) + ")",
                    0, 0, std::string(qualified_name));
}

const EnumDef* MessageSchema::find_enum(std::string_view qualified_name) const {
  const auto it = enums_.find(normalized_name(qualified_name));
  return it == enums_.end() ? nullptr : it->second.get();
}

std::vector<const StructDef*> MessageSchema::structs() const { return struct_order_; }

}  // namespace gpipm::bag
