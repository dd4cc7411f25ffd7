// A component's declaration file: read strictly, and used to check a node's parameters before it is constructed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "gpipm/component_parameters.hpp"

namespace fs = std::filesystem;
using namespace gpipm;

namespace {

class DeclarationFile {
 public:
  explicit DeclarationFile(const std::string& text) {
    std::string pattern = (fs::temp_directory_path() / "gpipm-declared-XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    path_ = dir_ + "/Sensor.yaml";
    std::ofstream(path_) << text;
  }
  ~DeclarationFile() { fs::remove_all(dir_); }
  const std::string& path() const { return path_; }

 private:
  std::string dir_, path_;
};

const char* kSensor =
    "class: demo::Sensor\n"
    "node_name: sensor\n"
    "parameters:\n"
    "  rate:\n    type: double\n    default: 10.0\n    min: 0.1\n    max: 100\n    description: \"Hz\"\n"
    "  frame:\n    type: string\n    default: ''\n    read_only: true\n    description: \"frame \\\"id\\\"\"\n"
    "  sizes:\n    type: integer_array\n    default: [1, 2]\n    min: 1\n    description: \"\"\n";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ComponentParameters, ReadsTypesDefaultsRangesAndDescriptions) {
  DeclarationFile file(kSensor);
  const ComponentParameters d = load_component_parameters(file.path());
  EXPECT_EQ(d.class_name, "demo::Sensor");
  EXPECT_EQ(d.node_name, "sensor");
  ASSERT_EQ(d.parameters.size(), 3u);
  const DeclaredParameter* rate = d.find("rate");
  ASSERT_NE(rate, nullptr);
  EXPECT_EQ(rate->type, ParameterType::Double);
  EXPECT_EQ(rate->default_value, ParameterValue(10.0));
  EXPECT_EQ(*rate->min, 0.1);
  EXPECT_EQ(*rate->max, 100.0);
  EXPECT_TRUE(d.find("frame")->read_only);
  EXPECT_EQ(d.find("frame")->description, "frame \"id\"");
}

TEST(ComponentParameters, WrittenTextReadsBackTheSame) {
  DeclarationFile file(kSensor);
  const ComponentParameters d = load_component_parameters(file.path());
  DeclarationFile again(to_yaml(d));
  const ComponentParameters e = load_component_parameters(again.path());
  ASSERT_EQ(e.parameters.size(), d.parameters.size());
  for (std::size_t i = 0; i < d.parameters.size(); ++i) {
    EXPECT_EQ(e.parameters[i].name, d.parameters[i].name);
    EXPECT_EQ(e.parameters[i].type, d.parameters[i].type);
    EXPECT_EQ(e.parameters[i].default_value, d.parameters[i].default_value) << d.parameters[i].name;
    EXPECT_EQ(e.parameters[i].description, d.parameters[i].description);
    EXPECT_EQ(e.parameters[i].min, d.parameters[i].min);
  }
}

TEST(ComponentParameters, OverridesAreCheckedForNameTypeAndRange) {
  DeclarationFile file(kSensor);
  const ComponentParameters d = load_component_parameters(file.path());
  const std::vector<ParameterOverride> overrides = {
      {"rate", ParameterValue(3), "a.yaml:2"},            // an integer is a fine double
      {"rat", ParameterValue(3.0), "a.yaml:3"},           // typo
      {"frame", ParameterValue(5), "launch.yaml:9"},      // wrong type
      {"rate", ParameterValue(1000.0), "command line"},   // out of range
      {"sizes", ParameterValue(std::vector<std::int64_t>{1, 0}), "b.yaml:1"},
      {"use_sim_time", ParameterValue(true), "c.yaml:1", true},  // for every node: no error here
  };
  const auto problems = check_overrides(d, "/robot/sensor", overrides);
  ASSERT_EQ(problems.size(), 4u) << ::testing::PrintToString(problems);
  EXPECT_NE(problems[0].find("a.yaml:3"), std::string::npos);
  EXPECT_NE(problems[0].find("did you mean 'rate'?"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("is an integer, declared as string"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("above the maximum 100"), std::string::npos) << problems[2];
  EXPECT_NE(problems[3].find("below the minimum 1"), std::string::npos) << problems[3];
}

TEST(ComponentParameters, DriftBetweenCodeAndFileIsFound) {
  DeclarationFile file(kSensor);
  const ComponentParameters d = load_component_parameters(file.path());
  std::vector<ParameterDescriptor> actual = {{"rate", ParameterType::Integer, "", false, ""},
                                             {"frame", ParameterType::String, "", true, ""},
                                             {"gain", ParameterType::Double, "", false, ""}};
  const auto drift = compare_declarations(d, actual);
  ASSERT_EQ(drift.size(), 3u) << ::testing::PrintToString(drift);
  EXPECT_NE(drift[0].find("'rate' is declared as integer"), std::string::npos) << drift[0];
  EXPECT_NE(drift[1].find("'gain'"), std::string::npos) << drift[1];
  EXPECT_NE(drift[2].find("'sizes'"), std::string::npos) << drift[2];
}

TEST(ComponentParameters, MalformedFilesAreRefusedNamingFileAndLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"class: a::B\nparameters:\n  x: {type: float}\n", "unknown type 'float'"},
      {"class: a::B\nparameters:\n  x: {type: double, defualt: 1.0}\n", "unknown key 'defualt'"},
      {"class: a::B\nparameters:\n  x: {type: integer, default: abc}\n", "the default is a string"},
      {"class: a::B\nparamters: {}\n", "unknown key 'paramters'"},
      {"class: [a\n", "YAML syntax error"},
  };
  for (const auto& [text, expected] : cases) {
    DeclarationFile file(text);
    const std::string message = message_of([&] { load_component_parameters(file.path()); });
    EXPECT_NE(message.find(file.path() + ":"), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
}

// Found by bench/fuzz (component_parameters): a map or list used as a key ("? a: b") escaped as yaml-cpp's
// conversion error instead of a ComponentError naming the file and line.
TEST(ComponentParameters, KeysThatAreNotNamesAreRefusedNamingFileAndLine) {
  for (const char* text : {"? {class: a}\n: x\n", "class: a::B\nparameters:\n  ? [x, y]\n  : {type: double}\n",
                           "class: a::B\nparameters:\n  x:\n    ? description: d\n    type: double\n"}) {
    DeclarationFile file(text);
    try {
      load_component_parameters(file.path());
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ComponentError& e) {
      EXPECT_NE(std::string(e.what()).find(file.path() + ":"), std::string::npos) << e.what();
    }
  }
}
