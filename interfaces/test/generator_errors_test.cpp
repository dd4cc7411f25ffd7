// generate_cpp.py must reject IDL outside our subset with "file:line:column: error: ...".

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
  const char* prelude;  // line 5, before the struct
  const char* member;   // line 7, inside struct Bad
  int line;             // where the error must point
  const char* message;  // part of the expected message
};

void PrintTo(const BadIdl& bad, std::ostream* os) { *os << bad.name; }

// Lines:        1 #ifndef, 2 #define, 3 #include Time, 4 module..., 5 prelude, 6 struct Bad {,
//               7 member, 8 uint8 ok;, 9 };  10 };}; 11 #endif
std::string bad_file_text(const BadIdl& bad) {
  return std::string("#ifndef BAD_IDL\n#define BAD_IDL\n#include \"gpipm_interfaces/msg/Time.idl\"\n") +
         "module gpipm_interfaces { module msg {\n" + bad.prelude + "\nstruct Bad {\n" + bad.member +
         "\n  uint8 ok;\n};\n}; };\n#endif\n";
}

const char* const kTimeIdl =
    "#ifndef TIME_IDL\n#define TIME_IDL\nmodule gpipm_interfaces { module msg {\n"
    "struct Time { int32 sec; uint32 nanosec; };\n}; };\n#endif\n";

// Runs the generator on `files` (relative to the include dir `root`), returns its exit status.
int run_generator(const fs::path& root, const std::string& files, std::string& output) {
  const std::string command = test::shell_quote(GPIPM_TEST_PYTHON) + " " + test::shell_quote(GPIPM_TEST_GENERATOR) +
                              " --include-dir " + test::shell_quote(root.string()) + " --output-dir " +
                              test::shell_quote((root / "out").string()) + " " + files;
  return test::run_command(command, output);
}

class GeneratorRejects : public testing::TestWithParam<BadIdl> {};

TEST_P(GeneratorRejects, NamingFileAndLine) {
  const BadIdl& bad = GetParam();
  test::TempDir dir;
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Time.idl", kTimeIdl);
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Bad.idl", bad_file_text(bad));
  std::string output;
  const int status = run_generator(dir.path(), "gpipm_interfaces/msg/Bad.idl", output);
  EXPECT_EQ(status, 1) << output;
  const std::string location = "gpipm_interfaces/msg/Bad.idl:" + std::to_string(bad.line) + ":";
  EXPECT_NE(output.find(location), std::string::npos) << "expected " << location << " in: " << output;
  EXPECT_NE(output.find(bad.message), std::string::npos) << "expected '" << bad.message << "' in: " << output;
  EXPECT_NE(output.find("error:"), std::string::npos) << output;
  EXPECT_EQ(output.find("Traceback"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "nothing may be generated from a bad file";
}

// clang-format off
INSTANTIATE_TEST_SUITE_P(UnsupportedIdl, GeneratorRejects, testing::Values(
    BadIdl{"Enum", "enum Color { RED, GREEN };", "  uint8 color;", 5, "IDL enums are not supported"},
    BadIdl{"Union", "union U switch (int32) { case 1: int32 a; };", "  uint8 u;", 5, "unions are not supported"},
    BadIdl{"Typedef", "typedef double Matrix[9];", "  uint8 m;", 5, "typedefs are not supported"},
    BadIdl{"LooseConstant", "const uint8 RED = 1;", "  uint8 color;", 5, "module named <Struct>_Constants"},
    BadIdl{"ConstantOutOfRange", "module Bad_Constants { const uint8 BIG = 300; };", "  uint8 x;", 5,
           "out of range for uint8"},
    BadIdl{"ConstantWithQuote", "module Bad_Constants { const string S = \"a\\\"b\"; };", "  uint8 x;", 5,
           "string constants cannot contain quotes"},
    BadIdl{"ConstantExpression", "module Bad_Constants { const int32 A = 1 + 2; };", "  uint8 x;", 5,
           "constant expressions are not supported"},
    BadIdl{"KeyAnnotation", "", "  @key uint32 id;", 7, "annotations are not supported (found '@key')"},
    BadIdl{"BoundedString", "", "  string<8> name;", 7, "bounded strings are not supported"},
    BadIdl{"BoundedSequence", "", "  sequence<double, 4> values;", 7, "bounded sequences are not supported"},
    BadIdl{"NestedSequence", "", "  sequence<sequence<double> > rows;", 7, "sequences of sequences"},
    BadIdl{"MultiDimensionalArray", "", "  double m[3][3];", 7, "multi-dimensional arrays are not supported"},
    BadIdl{"ArrayOfStrings", "", "  string names[3];", 7, "fixed arrays are supported for primitive types only"},
    BadIdl{"ArrayOfStructs", "", "  Time stamps[2];", 7, "fixed arrays are supported for primitive types only"},
    BadIdl{"Long", "", "  long count;", 7, "'long'/'long long' are not supported"},
    BadIdl{"Char", "", "  char c;", 7, "char is not supported"},
    BadIdl{"UnknownType", "", "  Pose pose;", 7, "unknown type 'Pose'"},
    BadIdl{"CxxKeywordMember", "", "  int32 class;", 7, "C++ keyword"},
    BadIdl{"DuplicateMember", "", "  uint8 ok;", 8, "'ok' is declared twice"},
    BadIdl{"MissingSemicolon", "", "  uint8 x", 8, "expected ';' after member 'x'"},
    BadIdl{"SecondStruct", "struct Extra { uint8 a; };", "  uint8 x;", 6, "exactly one struct"}),
    [](const testing::TestParamInfo<BadIdl>& info) { return std::string(info.param.name); });
// clang-format on

TEST(Generator, RejectsAStructNamedUnlikeItsFile) {
  test::TempDir dir;
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Other.idl",
                        "#ifndef O\n#define O\nmodule m {\nstruct Wrong { uint8 a; };\n};\n#endif\n");
  std::string output;
  EXPECT_EQ(run_generator(dir.path(), "gpipm_interfaces/msg/Other.idl", output), 1);
  EXPECT_NE(output.find("gpipm_interfaces/msg/Other.idl:4:8: error: struct 'Wrong' must be named like its file"),
            std::string::npos)
      << output;
}

TEST(Generator, RejectsAMissingIncludeGuard) {
  test::TempDir dir;
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Plain.idl", "module m {\nstruct Plain { uint8 a; };\n};\n");
  std::string output;
  EXPECT_EQ(run_generator(dir.path(), "gpipm_interfaces/msg/Plain.idl", output), 1);
  EXPECT_NE(output.find("Plain.idl:1:1: error: missing include guard"), std::string::npos) << output;
}

TEST(Generator, RejectsAnIncludeThatDoesNotExist) {
  test::TempDir dir;
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Inc.idl",
                        "#ifndef I\n#define I\n#include \"gpipm_interfaces/msg/Nope.idl\"\n"
                        "module m {\nstruct Inc { uint8 a; };\n};\n#endif\n");
  std::string output;
  EXPECT_EQ(run_generator(dir.path(), "gpipm_interfaces/msg/Inc.idl", output), 1);
  EXPECT_NE(output.find("Inc.idl:3:1: error: cannot find included file \"gpipm_interfaces/msg/Nope.idl\""),
            std::string::npos)
      << output;
}

TEST(Generator, RejectsATypeThatIsKnownButNotIncluded) {
  test::TempDir dir;
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Time.idl", kTimeIdl);
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Uses.idl",
                        "#ifndef U\n#define U\nmodule gpipm_interfaces { module msg {\n"
                        "struct Uses {\n  Time t;\n};\n}; };\n#endif\n");
  std::string output;
  EXPECT_EQ(run_generator(dir.path(), "gpipm_interfaces/msg/Time.idl gpipm_interfaces/msg/Uses.idl", output), 1);
  EXPECT_NE(output.find("Uses.idl:5:3: error: type 'Time' is defined in gpipm_interfaces/msg/Time.idl, "
                        "which this file does not #include"),
            std::string::npos)
      << output;
}

// The harness itself must be able to succeed, or the rejections above would prove nothing.
TEST(Generator, AcceptsAGoodFileAndWritesItsHeader) {
  test::TempDir dir;
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Time.idl", kTimeIdl);
  BadIdl good{"Good", "module Bad_Constants { const uint8 RED = 1; const string NAME = \"bad\"; };",
              "  sequence<Time> stamps;\n  double k[9];", 0, ""};
  test::write_text_file(dir.path() / "gpipm_interfaces/msg/Bad.idl", bad_file_text(good));
  std::string output;
  EXPECT_EQ(run_generator(dir.path(), "gpipm_interfaces/msg/Time.idl gpipm_interfaces/msg/Bad.idl", output), 0)
      << output;
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/include/gpipm_interfaces/msg/bad.hpp"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/src/gpipm_interfaces/msg/time.cpp"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "out/src/type_registry.cpp"));
}

}  // namespace
}  // namespace gpipm_interfaces
