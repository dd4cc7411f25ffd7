// The runtime registry: lookup, and the embedded IDL schema text that MCAP stores.

#include <gtest/gtest.h>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "gpipm_interfaces/type_support.hpp"
#include "test_support.hpp"

namespace gpipm_interfaces {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMessageCount = 47;

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t count = 0;
  for (std::size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1)) {
    ++count;
  }
  return count;
}

TEST(TypeRegistry, FindsEveryTypeByItsDdsName) {
  const auto& types = all_types();
  ASSERT_EQ(types.size(), kMessageCount);
  std::string previous;
  for (const TypeSupport* type : types) {
    ASSERT_NE(type, nullptr);
    SCOPED_TRACE(type->type_name);
    EXPECT_LT(previous, type->type_name);  // sorted, unique
    previous = type->type_name;
    EXPECT_EQ(find_type(type->type_name), type);
    ASSERT_NE(type->descriptor, nullptr);
    EXPECT_STREQ(type->descriptor->m_typename, type->type_name);
    EXPECT_NE(type->c_sample_to_yaml, nullptr);
    EXPECT_TRUE(fs::is_regular_file(fs::path(GPIPM_TEST_IDL_ROOT) / type->idl_path)) << type->idl_path;
  }
  for (const char* name : {"gpipm_interfaces::msg::Time", "gpipm_interfaces::msg::PointCloud2",
                           "gpipm_interfaces::msg::TFMessage", "gpipm_interfaces::msg::CycleReport",
                           "gpipm_interfaces::msg::BoundingBox3D", "gpipm_interfaces::msg::String"}) {
    EXPECT_NE(find_type(name), nullptr) << name;
  }
}

TEST(TypeRegistry, UnknownNamesAreNotFound) {
  EXPECT_EQ(find_type(""), nullptr);
  EXPECT_EQ(find_type("gpipm_interfaces::msg::pointcloud2"), nullptr);
  EXPECT_EQ(find_type("sensor_msgs::msg::PointCloud2"), nullptr);
  EXPECT_EQ(find_type("gpipm_interfaces::msg::PointCloud2 "), nullptr);
  try {
    idl_schema_text("gpipm_interfaces::msg::Nope");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("gpipm_interfaces::msg::Nope"), std::string::npos);
  }
}

TEST(TypeRegistry, SchemaTextPutsDependenciesFirst) {
  const std::string text = idl_schema_text("gpipm_interfaces::msg::PointCloud2");
  const std::size_t time = text.find("struct Time {");
  const std::size_t header = text.find("struct Header {");
  const std::size_t field = text.find("struct PointField {");
  const std::size_t cloud = text.find("struct PointCloud2 {");
  ASSERT_NE(time, std::string::npos) << text;
  ASSERT_NE(header, std::string::npos) << text;
  ASSERT_NE(field, std::string::npos) << text;
  ASSERT_NE(cloud, std::string::npos) << text;
  EXPECT_LT(time, header);
  EXPECT_LT(header, cloud);
  EXPECT_LT(field, cloud);
  EXPECT_EQ(count_of(text, "struct Time {"), 1u);
  EXPECT_EQ(text.find('#'), std::string::npos) << "preprocessor lines must be gone:\n" << text;
  EXPECT_NE(text.find("const uint8 FLOAT32 = 7;"), std::string::npos);
  // only what PointCloud2 needs
  EXPECT_EQ(text.find("struct Pose"), std::string::npos);
}

TEST(TypeRegistry, SchemaTextOfAPlainTypeIsJustThatType) {
  const std::string text = idl_schema_text("gpipm_interfaces::msg::Time");
  EXPECT_EQ(count_of(text, "struct "), 1u) << text;
}

// Every schema must compile on its own, as a reader of an MCAP file would do with it.
TEST(TypeRegistry, EverySchemaTextCompilesWithIdlc) {
  test::TempDir dir;
  for (const TypeSupport* type : all_types()) {
    SCOPED_TRACE(type->type_name);
    std::string file_name = type->type_name;
    for (char& c : file_name) {
      c = c == ':' ? '_' : c;
    }
    const fs::path idl = dir.path() / (file_name + ".idl");
    test::write_text_file(idl, idl_schema_text(type->type_name));
    std::string output;
    const std::string command = test::shell_quote(GPIPM_TEST_IDLC) + " -f case-sensitive -x final -o " +
                                test::shell_quote(dir.path().string()) + " " + test::shell_quote(idl.string());
    EXPECT_EQ(test::run_command(command, output), 0) << command << "\n" << output;
    EXPECT_TRUE(fs::is_regular_file(dir.path() / (file_name + ".h")));
  }
}

}  // namespace
}  // namespace gpipm_interfaces
