// The runtime registry: lookup, and the embedded IDL schema text that MCAP stores.

#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "gpipm_interfaces/idl_model.hpp"
#include "gpipm_interfaces/type_support.hpp"
#include "test_support.hpp"

namespace gpipm_interfaces {
namespace {

namespace fs = std::filesystem;

// 42 messages and 9 services (a request and a response each).
constexpr std::size_t kMessageCount = 60;

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) {
    ++count;
  }
  return count;
}

TEST(TypeRegistry, FindsEveryTypeByItsDdsAndRosNames) {
  const auto& types = all_types();
  ASSERT_EQ(types.size(), kMessageCount);
  std::string previous;
  for (const TypeSupport* type : types) {
    ASSERT_NE(type, nullptr);
    SCOPED_TRACE(type->type_name);
    EXPECT_LT(previous, type->type_name);  // sorted, unique
    previous = type->type_name;
    EXPECT_EQ(find_type(type->type_name), type);
    EXPECT_EQ(find_type(type->ros_type_name), type);
    EXPECT_NE(type->cdr_to_yaml, nullptr);
    const std::string ros = type->ros_type_name;
    // share/<pkg>/msg/<Name>.msg is installed for rosbag2 and ros2 interface; the registry holds the same text
    EXPECT_NE(std::string(type->ros2msg_schema).find(type->msg_definition), std::string::npos);
  }
  for (const char* name : {"builtin_interfaces::msg::dds_::Time_", "sensor_msgs/msg/PointCloud2",
                           "tf2_msgs/TFMessage", "gpipm_interfaces::msg::dds_::CycleReport_",
                           "gpipm_interfaces/msg/BoundingBox3D", "std_msgs::msg::dds_::String_"}) {
    EXPECT_NE(find_type(name), nullptr) << name;
  }
}

TEST(TypeRegistry, UnknownNamesAreNotFound) {
  EXPECT_EQ(find_type(""), nullptr);
  EXPECT_EQ(find_type("sensor_msgs/msg/pointcloud2"), nullptr);
  EXPECT_EQ(find_type("sensor_msgs::msg::PointCloud2"), nullptr);  // the C++ name is not a wire name
  EXPECT_EQ(find_type("sensor_msgs/msg/PointCloud2 "), nullptr);
  EXPECT_EQ(find_type("sensor_msgs/PointCloud"), nullptr);
}

// What rosbag2 writes for sensor_msgs/msg/PointCloud2: its own text, then each dependency sorted by name, depth
// first, after a blank line, 80 '=' and "MSG: pkg/Name".
TEST(TypeRegistry, Ros2msgSchemaIsRosbag2s) {
  const std::string text = find_type("sensor_msgs/msg/PointCloud2")->ros2msg_schema;
  const std::string sep = "\n" + std::string(80, '=') + "\n";
  EXPECT_EQ(text.substr(0, 23), "std_msgs/Header header\n");
  const std::size_t field = text.find(sep + "MSG: sensor_msgs/PointField\n");
  const std::size_t header = text.find(sep + "MSG: std_msgs/Header\n");
  const std::size_t time = text.find(sep + "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n");
  ASSERT_NE(field, std::string::npos) << text;
  ASSERT_NE(header, std::string::npos) << text;
  ASSERT_NE(time, std::string::npos) << text;
  EXPECT_LT(field, header);
  EXPECT_LT(header, time);
  EXPECT_EQ(count_of(text, "MSG: "), 3u);
  EXPECT_NE(text.find("uint8 FLOAT32=7\n"), std::string::npos);
  EXPECT_NE(text.find("sensor_msgs/PointField[] fields\n"), std::string::npos);
  EXPECT_NE(text.find("uint8[] data\n"), std::string::npos);
  EXPECT_NE(std::string(find_type("sensor_msgs/msg/CameraInfo")->msg_definition).find("float64[9] k\n"),
            std::string::npos);
  EXPECT_NE(std::string(find_type("geometry_msgs/msg/Quaternion")->msg_definition).find("float64 w 1.0\n"),
            std::string::npos);
}

TEST(TypeRegistry, OmgidlSchemaPutsDependenciesFirstInDdsNames) {
  const std::string text = find_type("sensor_msgs/msg/PointCloud2")->omgidl_schema;
  const std::size_t time = text.find("struct Time_ {");
  const std::size_t header = text.find("struct Header_ {");
  const std::size_t cloud = text.find("struct PointCloud2_ {");
  ASSERT_NE(time, std::string::npos) << text;
  ASSERT_NE(header, std::string::npos) << text;
  ASSERT_NE(cloud, std::string::npos) << text;
  EXPECT_LT(time, header);
  EXPECT_LT(header, cloud);
  EXPECT_EQ(count_of(text, "struct Time_ {"), 1u);
  EXPECT_NE(text.find("::std_msgs::msg::dds_::Header_ header;"), std::string::npos) << text;
  EXPECT_EQ(text.find("struct Pose"), std::string::npos);
}

// Every omgidl schema must compile on its own, as a reader of an MCAP file would do with it.
TEST(TypeRegistry, EveryOmgidlSchemaCompilesWithIdlc) {
  test::TempDir dir;
  for (const TypeSupport* type : all_types()) {
    SCOPED_TRACE(type->type_name);
    std::string file_name = type->type_name;
    for (char& c : file_name) c = c == ':' ? '_' : c;
    const fs::path idl = dir.path() / (file_name + ".idl");
    test::write_text_file(idl, type->omgidl_schema);
    std::string output;
    const std::string command = test::shell_quote(GPIPM_TEST_IDLC) + " -f case-sensitive -x final -o " +
                                test::shell_quote(dir.path().string()) + " " + test::shell_quote(idl.string());
    EXPECT_EQ(test::run_command(command, output), 0) << command << "\n" << output;
    EXPECT_TRUE(fs::is_regular_file(dir.path() / (file_name + ".h")));
  }
}

}  // namespace
}  // namespace gpipm_interfaces

namespace gpipm_interfaces {
namespace {

// The omgidl texts parse back through libidl (the front end the bag is to read foreign IDL schemas with) into the
// same messages: names, fields and constants.
TEST(TypeRegistry, OmgidlSchemaParsesBackThroughLibidl) {
  for (const TypeSupport* type : all_types()) {
    SCOPED_TRACE(type->type_name);
    const auto messages = model::messages_from_idl_text(type->omgidl_schema, type->type_name);
    ASSERT_FALSE(messages.empty());
    const model::Message& root = messages.back();  // dependencies first
    EXPECT_EQ(root.dds_name(), type->type_name);
    EXPECT_EQ(root.ros_name(), type->ros_type_name);
  }
  const auto cloud = model::messages_from_idl_text(find_type("sensor_msgs/msg/PointCloud2")->omgidl_schema, "cloud");
  const model::Message& m = cloud.back();
  ASSERT_EQ(m.fields.size(), 9u);
  EXPECT_EQ(m.fields[3].name, "fields");
  EXPECT_EQ(m.fields[3].container, model::Container::Sequence);
  EXPECT_EQ(m.fields[3].type.struct_name, "sensor_msgs::msg::PointField");
  const auto field = std::find_if(cloud.begin(), cloud.end(), [](const model::Message& x) { return x.name == "PointField"; });
  ASSERT_NE(field, cloud.end());
  ASSERT_EQ(field->constants.size(), 8u);
  EXPECT_EQ(field->constants[0].name, "INT8");
  EXPECT_EQ(field->constants[0].value, "1");
  EXPECT_THROW(model::messages_from_idl_text("module a { struct B { long x; }; };", "bad"), model::IdlModelError);
  EXPECT_THROW(model::messages_from_idl_text("not idl", "garbage"), model::IdlModelError);
}

}  // namespace
}  // namespace gpipm_interfaces
