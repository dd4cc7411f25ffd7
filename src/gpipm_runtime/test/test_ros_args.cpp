#include <gtest/gtest.h>

#include "gpipm/ros_args.hpp"

namespace gpipm {
namespace {

NodeArguments parse(std::vector<std::string> args) { return parse_ros_args(args); }

std::string error_of(std::vector<std::string> args) {
  try {
    parse_ros_args(args);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(RosArgs, ArgcArgvForm) {
  const char* argv[] = {"prog", "--ros-args", "-r", "__node:=cam", "--", "extra"};
  const NodeArguments a = parse_ros_args(6, argv);
  EXPECT_EQ(a.node_name, "cam");
  EXPECT_EQ(a.unparsed, (std::vector<std::string>{"prog", "extra"}));
}

TEST(RosArgs, AllForms) {
  const NodeArguments a =
      parse({"prog", "--user-flag", "--ros-args", "-r", "cloud:=/sensor/points", "--remap",
             "sensor:image:=img", "-r", "__node:=cam", "-r", "__ns:=/robot", "-p", "rate:=30",
             "--param", "scene:=kitchen", "-p", "ids:=[1, 2]", "-p", "name:='3'",
             "--params-file", "config/a.params.yaml", "--log-level", "DEBUG"});
  EXPECT_EQ(a.unparsed, (std::vector<std::string>{"prog", "--user-flag"}));
  EXPECT_EQ(a.remaps, (std::vector<std::string>{"cloud:=/sensor/points", "sensor:image:=img"}));
  EXPECT_EQ(a.node_name, "cam");
  EXPECT_EQ(a.node_namespace, "/robot");
  ASSERT_EQ(a.parameters.size(), 4u);
  EXPECT_EQ(a.parameters[0].name, "rate");
  EXPECT_EQ(a.parameters[0].value, ParameterValue(30));
  EXPECT_EQ(a.parameters[0].source, "command line");
  EXPECT_EQ(a.parameters[1].value, ParameterValue("kitchen"));
  EXPECT_EQ(a.parameters[2].value, ParameterValue(std::vector<int>{1, 2}));
  EXPECT_EQ(a.parameters[3].value, ParameterValue("3"));
  EXPECT_EQ(a.parameter_files, (std::vector<std::string>{"config/a.params.yaml"}));
  EXPECT_EQ(a.log_level, "debug");
}

TEST(RosArgs, ValueMayContainColonEquals) {
  const NodeArguments a = parse({"p", "--ros-args", "-p", "url:=a:=b"});
  EXPECT_EQ(a.parameters.at(0).value, ParameterValue("a:=b"));
}

TEST(RosArgs, SeveralSectionsAndArgumentsAfterDoubleDash) {
  const NodeArguments a =
      parse({"p", "--ros-args", "-p", "a:=1", "--", "x", "--", "--ros-args", "-p", "b:=2"});
  EXPECT_EQ(a.unparsed, (std::vector<std::string>{"p", "x", "--"}));
  ASSERT_EQ(a.parameters.size(), 2u);
  EXPECT_EQ(a.parameters[1].name, "b");
}

TEST(RosArgs, FlagsOutsideRosArgsAreNotInterpreted) {
  const NodeArguments a = parse({"p", "-p", "a:=1", "-r", "x:=y"});
  EXPECT_TRUE(a.parameters.empty());
  EXPECT_TRUE(a.remaps.empty());
  EXPECT_EQ(a.unparsed.size(), 5u);
}

TEST(RosArgs, NamedLogLevel) {
  EXPECT_EQ(parse({"p", "--ros-args", "--log-level", "sensor:=WARN"}).log_level, "sensor:=warn");
}

TEST(RosArgs, BadFormsNameTheArgument) {
  EXPECT_NE(error_of({"p", "--ros-args", "-r", "cloud"}).find("'cloud'"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-r", ":=x"}).find("':=x'"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-r", "a:="}).find("'a:='"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-p"}).find("-p needs a value"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-p", "rate"}).find("'rate'"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-p", "my-rate:=1"}).find("'my-rate'"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-p", "a:=[1, x]"}).find("mixed array"),
            std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-p", "a:="}).find("'a:='"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-r", "__ns:=relative"}).find("'relative'"),
            std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "-r", "__node:=a/b"}).find("'a/b'"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "--log-level", "loud"}).find("'loud'"), std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "--enclave", "x"}).find("'--enclave'"),
            std::string::npos);
  EXPECT_NE(error_of({"p", "--ros-args", "stray"}).find("'stray'"), std::string::npos);
}

}  // namespace
}  // namespace gpipm
