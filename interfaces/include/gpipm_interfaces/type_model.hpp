#ifndef GPIPM_INTERFACES__TYPE_MODEL_HPP_
#define GPIPM_INTERFACES__TYPE_MODEL_HPP_

// A message type as the code generator and the generic CDR decoder see it: named fields of primitive, string or
// struct type, alone, in a fixed array or in a sequence, plus named constants. Front ends fill it from IDL (libidl,
// idl_model.hpp) or from ROS 2 .msg text; the names are ROS 2's ("sensor_msgs", "msg", "PointCloud2"), from which
// the DDS name (`sensor_msgs::msg::dds_::PointCloud2_`) and the rosbag2 name (`sensor_msgs/msg/PointCloud2`) follow.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace gpipm_interfaces::model {

enum class Primitive {
  Bool, Octet, Char, Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32, Float64,
  String, WString,
  Struct,  // not a primitive: a nested message (TypeRef::struct_name)
};

struct TypeRef {
  Primitive kind = Primitive::Int32;
  std::string struct_name;  // for Struct: the full name, "std_msgs::msg::Header"
  uint32_t string_bound = 0;  // for String/WString: 0 unbounded
};

enum class Container { None, Array, Sequence };

struct Field {
  std::string name;
  TypeRef type;
  Container container = Container::None;
  uint32_t size = 0;                   // Array: the element count; Sequence: the bound, 0 unbounded
  std::optional<std::string> default_value;  // literal text as C++ accepts it ("1.0", "true", "\"x\"")
  std::string where;                   // file:line:column of its declaration, for errors
};

struct Constant {
  std::string name;
  TypeRef type;                        // a primitive or string
  std::string value;                   // literal text as C++ accepts it
};

struct Message {
  std::string package;                 // "sensor_msgs"
  std::string kind;                    // "msg" or "srv"
  std::string name;                    // "PointCloud2"
  std::vector<Field> fields;
  std::vector<Constant> constants;
  std::string source;                  // where it was defined, for messages: "sensor_msgs/msg/PointCloud2.idl"

  std::string full_name() const { return package + "::" + kind + "::" + name; }    // C++ and IDL
  std::string dds_name() const { return package + "::" + kind + "::dds_::" + name + "_"; }
  std::string ros_name() const { return package + "/" + kind + "/" + name; }        // rosbag2 schema name
};

// The ROS 2 .msg spelling ("float64", "byte", "string"), the IDL spelling ("double", "octet", "string").
const char* ros_primitive_name(Primitive p);
const char* idl_primitive_name(Primitive p);

// "PointCloud2" -> "point_cloud2", "TFMessage" -> "tf_message", "BoundingBox3D" -> "bounding_box3_d" (ROS's rule).
std::string snake_case(const std::string& name);

}  // namespace gpipm_interfaces::model

#endif  // GPIPM_INTERFACES__TYPE_MODEL_HPP_
