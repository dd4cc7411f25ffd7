// The omgidl front end: a schema text through libidl and gpipm_interfaces's IDL walk (the front end the code
// generator uses), into the bag's MessageSchema. libidl checks the syntax, resolves names and evaluates constant
// expressions; this file only builds the model, and errors name libidl's line and column.
#include <cctype>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "gpipm_bag/message_schema.hpp"
#include "gpipm_interfaces/idl_walk.h"

namespace gpipm::bag {
namespace {

std::string qualify(const char* scope, const char* name) {
  const std::string s = scope;
  return s.empty() ? std::string(name) : s + "::" + name;
}

// The token at line:column of the text (1-based), "" at the end: an identifier, a number or one character.
std::string token_at(std::string_view text, std::uint32_t line, std::uint32_t column) {
  std::size_t i = 0;
  for (std::uint32_t l = 1; l < line && i < text.size(); ++i)
    if (text[i] == '\n') ++l;
  i += column > 0 ? column - 1 : 0;
  if (line == 0 || i >= text.size()) return "";
  auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  std::size_t end = i + 1;
  if (word(text[i]))
    while (end < text.size() && word(text[end])) ++end;
  return std::string(text.substr(i, end - i));
}

}  // namespace

// The callbacks of gpipm_idl_walk_text, each filling the schema.
class OmgIdlBuilder {
 public:
  explicit OmgIdlBuilder(std::string_view text) : text_(text) {}

  MessageSchema run() {
    const gpipm_idl_callbacks_t cb = callbacks();
    const std::string source(text_);
    if (gpipm_idl_walk_text(source.c_str(), &cb) != 0 && !error_)
      error_ = std::make_unique<SchemaError>("omgidl schema: the IDL walk stopped without a reason", 0, 0, "");
    if (error_) throw *error_;
    return std::move(schema_);
  }

 private:
  gpipm_idl_callbacks_t callbacks() {
    gpipm_idl_callbacks_t cb{};
    cb.context = this;
    cb.on_struct = [](void* c, const gpipm_idl_where_t* where, const char*, const char* scope, const char* name,
                      const gpipm_idl_struct_info_t* info) {
      return static_cast<OmgIdlBuilder*>(c)->on_struct(*where, qualify(scope, name), *info);
    };
    cb.on_member = [](void* c, const gpipm_idl_where_t* where, const char* name, const gpipm_idl_type_t* type,
                      const gpipm_idl_member_info_t* info) {
      return static_cast<OmgIdlBuilder*>(c)->on_member(*where, name, *type, *info);
    };
    cb.on_enum = [](void* c, const gpipm_idl_where_t*, const char* scope, const char* name, std::uint32_t bits) {
      return static_cast<OmgIdlBuilder*>(c)->on_enum(qualify(scope, name), bits);
    };
    cb.on_enumerator = [](void* c, const gpipm_idl_where_t*, const char* name, std::uint32_t value) {
      static_cast<OmgIdlBuilder*>(c)->enum_->enumerators.emplace_back(name, value);
      return 0;
    };
    cb.on_constant = [](void*, const gpipm_idl_where_t*, const char*, const char*, const char*,
                        const gpipm_idl_type_t*, const char*) { return 0; };  // libidl evaluated them where used
    cb.on_error = [](void* c, const gpipm_idl_where_t* where, const char* message) {
      static_cast<OmgIdlBuilder*>(c)->fail(*where, message);
    };
    return cb;
  }

  void fail(const gpipm_idl_where_t& where, const std::string& message) {
    const std::string token = token_at(text_, where.line, where.column);
    const std::string found = where.line == 0 ? "" : token.empty() ? " (found end of schema)" : " (found '" + token + "')";
    error_ = std::make_unique<SchemaError>("omgidl schema line " + std::to_string(where.line) + ":" +
                                               std::to_string(where.column) + ": " + message + found,
                                           static_cast<int>(where.line), static_cast<int>(where.column), token);
  }

  // The struct of that name, created undefined when first referenced (a forward declaration).
  StructDef& struct_named(const std::string& qualified) {
    auto& slot = schema_.structs_[qualified];
    if (!slot) {
      slot = std::make_unique<StructDef>();
      slot->name = qualified;
    }
    return *slot;
  }

  int on_struct(const gpipm_idl_where_t& where, const std::string& qualified, const gpipm_idl_struct_info_t& info) {
    StructDef& def = struct_named(qualified);
    def.line = static_cast<int>(where.line);
    def.column = static_cast<int>(where.column);
    def.extensibility = info.extensibility == GPIPM_IDL_APPENDABLE ? Extensibility::appendable
                        : info.extensibility == GPIPM_IDL_MUTABLE  ? Extensibility::mutable_type
                                                                   : Extensibility::final_type;
    if (info.base_name) def.members = struct_named(qualify(info.base_scope, info.base_name)).members;
    def.defined = true;
    schema_.struct_order_.push_back(&def);
    struct_ = &def;
    return 0;
  }

  int on_member(const gpipm_idl_where_t& where, const char* name, const gpipm_idl_type_t& type,
                const gpipm_idl_member_info_t& info) {
    MemberDef m;
    m.name = name;
    m.type = node_of(type);
    m.key = info.key != 0;
    m.optional = info.optional != 0;
    m.line = static_cast<int>(where.line);
    m.column = static_cast<int>(where.column);
    struct_->members.push_back(std::move(m));
    return 0;
  }

  int on_enum(const std::string& qualified, std::uint32_t bit_bound) {
    auto def = std::make_unique<EnumDef>();
    def->name = qualified;
    def->bit_bound = bit_bound;
    enum_ = def.get();
    schema_.enums_[qualified] = std::move(def);
    return 0;
  }

  const TypeNode* node_of(const gpipm_idl_type_t& t) {
    TypeNode n;
    switch (t.kind) {
      case GPIPM_IDL_STRING:
      case GPIPM_IDL_WSTRING:
        n.kind = TypeNode::Kind::string;
        n.wide = t.kind == GPIPM_IDL_WSTRING;
        n.bound = t.bound;
        break;
      case GPIPM_IDL_STRUCT:
        n.kind = TypeNode::Kind::structure;
        n.structure = &struct_named(qualify(t.scope, t.name));
        break;
      case GPIPM_IDL_ENUM:
        n.kind = TypeNode::Kind::enumeration;
        n.enumeration = schema_.enums_.at(qualify(t.scope, t.name)).get();  // libidl: declared before use
        break;
      case GPIPM_IDL_SEQUENCE:
        n.kind = TypeNode::Kind::sequence;
        n.bound = t.bound;
        n.element = node_of(*t.element);
        break;
      case GPIPM_IDL_ARRAY: return array_of(t);
      default: return schema_.add_primitive(primitive_of(t.kind));
    }
    return schema_.add_node(std::move(n));
  }

  // Nested arrays (`Mat3 two[2]` with `typedef double Mat3[3][3]`) are one array of all dimensions.
  const TypeNode* array_of(const gpipm_idl_type_t& t) {
    TypeNode n;
    n.kind = TypeNode::Kind::array;
    const gpipm_idl_type_t* e = &t;
    for (; e->kind == GPIPM_IDL_ARRAY; e = e->element) n.dimensions.push_back(e->bound);
    n.element = node_of(*e);
    return schema_.add_node(std::move(n));
  }

  static PrimitiveKind primitive_of(int kind) {
    static const PrimitiveKind kinds[] = {
        PrimitiveKind::boolean, PrimitiveKind::octet,  PrimitiveKind::char8,   PrimitiveKind::int8,
        PrimitiveKind::uint8,   PrimitiveKind::int16,  PrimitiveKind::uint16,  PrimitiveKind::int32,
        PrimitiveKind::uint32,  PrimitiveKind::int64,  PrimitiveKind::uint64,  PrimitiveKind::float32,
        PrimitiveKind::float64};
    return kinds[kind];  // the walk's kinds below GPIPM_IDL_STRING are these, in this order
  }

  std::string_view text_;
  MessageSchema schema_;
  StructDef* struct_ = nullptr;  // the struct whose members are being reported
  EnumDef* enum_ = nullptr;      // the enum whose enumerators are being reported
  std::unique_ptr<SchemaError> error_;
};

MessageSchema MessageSchema::from_omgidl(std::string_view text) { return OmgIdlBuilder(text).run(); }

}  // namespace gpipm::bag
