// to_yaml: the layout `gpipm topic echo` prints.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "std_msgs/msg/header.hpp"
#include "sensor_msgs/msg/joint_state.hpp"
#include "composition_interfaces/srv/load_node.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"
#include "tf2_msgs/msg/tf_message.hpp"
#include "geometry_msgs/msg/vector3.hpp"
#include "gpipm_interfaces/yaml_writer.hpp"
#include "test_messages.hpp"

namespace gpipm_interfaces {
namespace {

TEST(Yaml, NestedStructsAreIndentedMappings) {
  std_msgs::msg::Header header;
  header.stamp.sec = 1;
  header.stamp.nanosec = 2;
  header.frame_id = "base_link";
  EXPECT_EQ(to_yaml(header), "stamp:\n  sec: 1\n  nanosec: 2\nframe_id: base_link\n");
  YamlOptions wide;
  wide.indent = 4;
  EXPECT_EQ(to_yaml(header, wide), "stamp:\n    sec: 1\n    nanosec: 2\nframe_id: base_link\n");
}

TEST(Yaml, SequencesOfStructsAreItemsAndScalarsAreFlow) {
  sensor_msgs::msg::PointCloud2 cloud = test::make_cloud(40 * 16);
  cloud.fields.resize(2);
  YamlOptions options;
  options.max_array_elements = 4;
  const std::string yaml = to_yaml(cloud, options);
  EXPECT_NE(yaml.find("fields:\n"
                      "- name: x\n"
                      "  offset: 0\n"
                      "  datatype: 7\n"
                      "  count: 1\n"
                      "- name: y\n"
                      "  offset: 4\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("data: [7, 138, 13, 144, ... (636 more)]\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("is_dense: true\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("width: 40\n"), std::string::npos) << yaml;
}

TEST(Yaml, LongSequencesOfStructsAreSummarised) {
  tf2_msgs::msg::TFMessage tf = test::make_tf_message();
  YamlOptions options;
  options.max_array_elements = 1;
  const std::string yaml = to_yaml(tf, options);
  EXPECT_NE(yaml.find("- ... (2 more)\n"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("link1"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("- header:\n    stamp:\n      sec: 10\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("  child_frame_id: link0\n  transform:\n    translation:\n      x: 0.0\n"),
            std::string::npos)
      << yaml;
  options.max_array_elements = YamlOptions::kUnlimited;
  EXPECT_NE(to_yaml(tf, options).find("child_frame_id: link2"), std::string::npos);
}

TEST(Yaml, EmptySequencesAreEmptyFlowLists) {
  const tf2_msgs::msg::TFMessage empty;
  EXPECT_EQ(to_yaml(empty), "transforms: []\n");
  const sensor_msgs::msg::JointState joints;
  EXPECT_NE(to_yaml(joints).find("name: []\nposition: []\n"), std::string::npos);
}

TEST(Yaml, StringsAreQuotedWhenAmbiguous) {
  composition_interfaces::srv::LoadNode::Request request = test::make_load_node_request();
  request.node_name = "";
  request.package_name = "yes";
  request.node_namespace = "/perception";
  const std::string yaml = to_yaml(request);
  EXPECT_NE(yaml.find("node_name: \"\"\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("package_name: \"yes\"\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("node_namespace: /perception\n"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("remap_rules: [\"cloud:=/sensor/points\", \"objects:=/perception/objects\"]\n"),
            std::string::npos)
      << yaml;
  EXPECT_NE(yaml.find("string_array_value: [a, \"\", \"with space\", \"ünïcødé\"]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("bool_array_value: [true, false, true]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("byte_array_value: [0, 1, 254, 255]"), std::string::npos) << yaml;
  std::string out;
  YamlWriter::append_scalar(out, std::string("tab\there \"q\" \x01"));
  EXPECT_EQ(out, "\"tab\\there \\\"q\\\" \\x01\"");
}

TEST(Yaml, NumbersReadBackAsTheSameValue) {
  geometry_msgs::msg::Vector3 v;
  v.x = 1.0;
  v.y = 0.1;
  v.z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(to_yaml(v), "x: 1.0\ny: 0.1\nz: .nan\n");
  v.x = -std::numeric_limits<double>::infinity();
  v.y = 1e-300;
  v.z = 123456789.125;
  EXPECT_EQ(to_yaml(v), "x: -.inf\ny: 1e-300\nz: 123456789.125\n");
  std::string out;
  YamlWriter::append_scalar(out, int8_t{-128});
  out += ' ';
  YamlWriter::append_scalar(out, uint64_t{18446744073709551615u});
  out += ' ';
  YamlWriter::append_scalar(out, 0.3f);
  EXPECT_EQ(out, "-128 18446744073709551615 0.3");
}

}  // namespace
}  // namespace gpipm_interfaces
