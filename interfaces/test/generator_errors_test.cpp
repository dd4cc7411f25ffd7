// The generator (idlc with the gpipm_idlc_cpp plugin) must reject IDL that has no ROS 2 or C++ form with
// "file:line:column: error: ...", write nothing then, and accept what it supports.

#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>

#include "test_support.hpp"

namespace gpipm_interfaces {
namespace {

namespace fs = std::filesystem;

struct BadIdl {
  const char* name;
  const char* prelude;  // line 3, before the struct
  const char* member;   // line 5, inside struct Bad
  int line;             // where the error must point
  const char* message;  // part of the expected message
};

void PrintTo(const BadIdl& bad, std::ostream* os) { *os << bad.name; }

// Lines: 1 #include Time, 2 module..., 3 prelude, 4 struct Bad {, 5 member, 6 uint8 ok;, 7 };  8 };};
std::string bad_file_text(const BadIdl& bad) {
  return std::string("#include \"builtin_interfaces/msg/Time.idl\"\n") + "module pkg { module msg {\n" +
         bad.prelude + "\nstruct Bad {\n" + bad.member + "\n  uint8 ok;\n};\n}; };\n";
}

const char* const kTimeIdl =
    "#ifndef TIME_IDL\n#define TIME_IDL\nmodule builtin_interfaces { module msg {\n"
    "struct Time { int32 sec; uint32 nanosec; };\n}; };\n#endif\n";

// Runs idlc with the plugin on `file` (under `root`, which is also the include dir); returns its exit status.
int run_generator(const fs::path& root, const std::string& file, std::string& output) {
  const std::string command = test::shell_quote(GPIPM_TEST_IDLC) + " -f case-sensitive -x final -I " +
                              test::shell_quote(root.string()) + " -l " + test::shell_quote(GPIPM_TEST_PLUGIN) +
                              " -o " + test::shell_quote((root / "out").string()) + " " +
                              test::shell_quote((root / file).string());
  return test::run_command(command, output);
}

class GeneratorRejects : public testing::TestWithParam<BadIdl> {};

TEST_P(GeneratorRejects, NamingFileAndLine) {
  const BadIdl& bad = GetParam();
  test::TempDir dir;
  test::write_text_file(dir.path() / "builtin_interfaces/msg/Time.idl", kTimeIdl);
  test::write_text_file(dir.path() / "pkg/msg/Bad.idl", bad_file_text(bad));
  std::string output;
  const int status = run_generator(dir.path(), "pkg/msg/Bad.idl", output);
  EXPECT_NE(status, 0) << output;
  const std::string location = "Bad.idl:" + std::to_string(bad.line) + ":";
  EXPECT_NE(output.find(location), std::string::npos) << "expected " << location << " in: " << output;
  EXPECT_NE(output.find(bad.message), std::string::npos) << "expected '" << bad.message << "' in: " << output;
  EXPECT_FALSE(fs::exists(dir.path() / "out/src/type_registry.cpp")) << "nothing may be generated from a bad file";
}

// clang-format off
INSTANTIATE_TEST_SUITE_P(UnsupportedIdl, GeneratorRejects, testing::Values(
    BadIdl{"Enum", "enum Color { RED, GREEN };", "  uint8 color;", 3, "enums are not supported"},
    BadIdl{"EnumMember", "enum Color { RED, GREEN };", "  Color color;", 3, "enums are not supported"},
    BadIdl{"Union", "union U switch (int32) { case 1: int32 a; };", "  uint8 u;", 3, "unions are not supported"},
    BadIdl{"LooseConstant", "const uint8 RED = 1;", "  uint8 color;", 3, "module named <Struct>_Constants"},
    BadIdl{"ConstantsWithoutStruct", "module Nope_Constants { const uint8 A = 1; };", "  uint8 x;", 3,
           "no such struct"},
    BadIdl{"KeyAnnotation", "", "  @key uint32 id;", 5, "keys are not supported"},
    BadIdl{"Optional", "", "  @optional uint32 id;", 5, "@optional members have no ROS 2 form"},
    BadIdl{"NestedSequence", "", "  sequence<sequence<double> > rows;", 5, "a sequence of sequences"},
    BadIdl{"MultiDimensionalArray", "", "  double m[3][3];", 5, "multi-dimensional arrays"},
    BadIdl{"WideString", "", "  wstring w;", 5, "syntax error"},  // idlc 0.10 has no wstring
    BadIdl{"UnknownType", "", "  Pose pose;", 5, "Pose"}),
    [](const testing::TestParamInfo<BadIdl>& info) { return std::string(info.param.name); });
// clang-format on

TEST(Generator, RejectsAStructOutsidePackageAndKindModules) {
  test::TempDir dir;
  test::write_text_file(dir.path() / "pkg/msg/Other.idl", "module m {\nstruct Wrong { uint8 a; };\n};\n");
  std::string output;
  EXPECT_NE(run_generator(dir.path(), "pkg/msg/Other.idl", output), 0);
  EXPECT_NE(output.find("Other.idl:2:1: error: struct 'Wrong' must be inside two modules"), std::string::npos)
      << output;
}

TEST(Generator, RejectsAnIncludeThatDoesNotExist) {
  test::TempDir dir;
  test::write_text_file(dir.path() / "pkg/msg/Inc.idl",
                        "#include \"pkg/msg/Nope.idl\"\nmodule pkg { module msg {\nstruct Inc { uint8 a; };\n}; };\n");
  std::string output;
  EXPECT_NE(run_generator(dir.path(), "pkg/msg/Inc.idl", output), 0);
  EXPECT_NE(output.find("Nope.idl"), std::string::npos) << output;
}

// The harness itself must be able to succeed, or the rejections above would prove nothing.
TEST(Generator, AcceptsAGoodFileAndWritesEveryPart) {
  test::TempDir dir;
  test::write_text_file(dir.path() / "builtin_interfaces/msg/Time.idl", kTimeIdl);
  BadIdl good{"Good", "module Bad_Constants { const uint8 RED = 1; const string NAME = \"bad\"; };",
              "  sequence<builtin_interfaces::msg::Time> stamps;\n  double k[9];\n  string<8> s;\n"
              "  sequence<int32, 4> v;\n  @default (value=2.5) double d;",
              0, ""};
  test::write_text_file(dir.path() / "pkg/msg/Bad.idl", bad_file_text(good));
  std::string output;
  EXPECT_EQ(run_generator(dir.path(), "pkg/msg/Bad.idl", output), 0) << output;
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/include/pkg/msg/bad.hpp"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/include/pkg/msg/detail/bad__struct.hpp"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/include/pkg/msg/detail/bad__type_support.hpp"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/src/builtin_interfaces/msg/time.cpp"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/src/type_registry.cpp"));
  std::string msg;
  ASSERT_EQ(test::run_command("cat " + test::shell_quote((dir.path() / "out/share/pkg/msg/Bad.msg").string()), msg), 0);
  EXPECT_EQ(msg,
            "uint8 RED=1\nstring NAME=\"bad\"\n\nbuiltin_interfaces/Time[] stamps\nfloat64[9] k\nstring<=8 s\n"
            "int32[<=4] v\nfloat64 d 2.5\nuint8 ok\n");
}

}  // namespace
}  // namespace gpipm_interfaces
