#pragma once

// The type model of an MCAP schema, which the CDR decoder reads messages with. Two front ends fill it:
//  - `omgidl` (the IDL of a type, its dependencies first), read by Cyclone's libidl through gpipm_interfaces's IDL
//    walk (idl_walk.h, the code generator's front end): modules, structs (ordered members, single inheritance),
//    enums, typedefs and integer constants; member types are primitives, strings, named structs or enums,
//    sequences (bounded or not) and fixed arrays (any number of dimensions). Unions, wide characters, fixed-point
//    and `any` are rejected with a SchemaError.
//  - `ros2msg` (rosbag2's concatenated .msg definitions): every ROS 2 field type, wstring included; constants and
//    defaults are skipped (they are not on the wire).

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gpipm::bag {

// A malformed or unsupported schema. line and column (1-based) point at the offending token; both
// are 0 for errors that are not tied to a place (an unknown root type).
class SchemaError : public std::runtime_error {
 public:
  SchemaError(const std::string& message, int line, int column, std::string token);
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& token() const { return token_; }

 private:
  int line_;
  int column_;
  std::string token_;
};

enum class PrimitiveKind : std::uint8_t {
  boolean,
  octet,
  char8,
  int8,
  uint8,
  int16,
  uint16,
  int32,
  uint32,
  int64,
  uint64,
  float32,
  float64,
};

// Serialized size in bytes (1, 2, 4 or 8).
std::size_t primitive_size(PrimitiveKind kind);
// The IDL spelling ("boolean", "uint32", "double", ...).
const char* primitive_name(PrimitiveKind kind);

struct StructDef;
struct EnumDef;

struct TypeNode {
  enum class Kind : std::uint8_t { primitive, string, sequence, array, structure, enumeration };
  Kind kind = Kind::primitive;
  PrimitiveKind primitive = PrimitiveKind::octet;  // Kind::primitive
  std::uint64_t bound = 0;                         // string / sequence: 0 means unbounded
  bool wide = false;                               // string: a wstring (ros2msg), UTF-16 code units
  std::vector<std::uint64_t> dimensions;           // array: outermost first, never nested arrays
  const TypeNode* element = nullptr;               // sequence / array
  const StructDef* structure = nullptr;            // Kind::structure
  const EnumDef* enumeration = nullptr;            // Kind::enumeration

  // "sequence<double>", "double[3][3]", "std_msgs::msg::Header", for messages.
  std::string spelling() const;
};

enum class Extensibility : std::uint8_t { final_type, appendable, mutable_type };

struct MemberDef {
  std::string name;
  const TypeNode* type = nullptr;
  bool key = false;       // @key
  bool optional = false;  // @optional
  int line = 0;
  int column = 0;
};

struct StructDef {
  std::string name;  // fully qualified, "sensor_msgs::msg::Image"
  // Members of the base struct (if any) come first, as they are serialized.
  std::vector<MemberDef> members;
  // Unannotated structs are final: idlc's default, which is how our types are generated.
  Extensibility extensibility = Extensibility::final_type;
  bool defined = false;  // false while only forward-declared
  int line = 0;
  int column = 0;
};

struct EnumDef {
  std::string name;  // fully qualified
  std::vector<std::pair<std::string, std::int64_t>> enumerators;
  std::uint32_t bit_bound = 32;  // @bit_bound: serialized as 1, 2 or 4 bytes in XCDR2
  // The enumerator's name, or nullptr if `value` is not one of them.
  const std::string* name_of(std::int64_t value) const;
};

class MessageSchema {
 public:
  // Parses the whole text; throws SchemaError naming line:column (libidl's) and the token there.
  static MessageSchema from_omgidl(std::string_view text);
  // Parses a ros2msg schema whose record is named `root_name` ("pkg/msg/Name"); its structs are named
  // "pkg::msg::Name". Throws SchemaError naming the line.
  static MessageSchema from_ros2msg(std::string_view text, std::string_view root_name);

  MessageSchema(MessageSchema&&) noexcept;
  MessageSchema& operator=(MessageSchema&&) noexcept;
  ~MessageSchema();

  // The struct with that fully qualified name ("a::b::C", "::a::b::C" or the ROS form "a/b/C", which also finds
  // rmw's DDS spelling "a::b::dds_::C_"), or nullptr.
  const StructDef* find_struct(std::string_view qualified_name) const;
  // As find_struct, but throws SchemaError listing the structs the schema defines.
  const StructDef& root(std::string_view qualified_name) const;
  const EnumDef* find_enum(std::string_view qualified_name) const;
  // Every defined struct, in declaration order.
  std::vector<const StructDef*> structs() const;

 private:
  MessageSchema();
  friend class OmgIdlBuilder;
  friend class Ros2MsgParser;

  // For the front ends: a node owned by the schema, and a primitive one.
  const TypeNode* add_node(TypeNode n);
  const TypeNode* add_primitive(PrimitiveKind kind);

  // Owned nodes; deque and unique_ptr keep the addresses TypeNode/MemberDef point to stable.
  std::deque<TypeNode> nodes_;
  std::map<std::string, std::unique_ptr<StructDef>, std::less<>> structs_;
  std::map<std::string, std::unique_ptr<EnumDef>, std::less<>> enums_;
  std::vector<const StructDef*> struct_order_;
};

}  // namespace gpipm::bag
