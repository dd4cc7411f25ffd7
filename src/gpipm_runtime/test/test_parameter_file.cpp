#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <unistd.h>

#include "gpipm/parameter_file.hpp"
#include "gpipm/parameter_store.hpp"

namespace gpipm {
namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(GPIPM_TEST_DATA_DIR) + "/params";

std::map<std::string, ParameterOverride> by_name(const std::vector<ParameterOverride>& overrides) {
  std::map<std::string, ParameterOverride> result;
  for (const auto& o : overrides) {
    EXPECT_TRUE(result.emplace(o.name, o).second) << "duplicate override " << o.name;
  }
  return result;
}

// A parameter file written for one test into its own temporary directory.
class TempFile {
 public:
  explicit TempFile(const std::string& content) {
    std::string pattern = (fs::temp_directory_path() / "gpipm-params-XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
    path_ = dir_ + "/test.params.yaml";
    std::ofstream(path_) << content;
  }
  ~TempFile() { fs::remove_all(dir_); }
  const std::string& path() const { return path_; }

 private:
  std::string dir_;
  std::string path_;
};

TEST(LoadParameterFile, ExactEntryAndNestedNames) {
  const std::string path = kData + "/layout.params.yaml";
  const auto o = by_name(load_parameter_file(path, "/robot/sensor"));
  EXPECT_EQ(o.at("rate").value, ParameterValue(30.0));
  EXPECT_EQ(o.at("rate").source, path + ":16");
  EXPECT_FALSE(o.at("rate").wildcard);
  EXPECT_EQ(o.at("scene").value, ParameterValue("kitchen_mixed"));
  EXPECT_EQ(o.at("depth_range").value, ParameterValue(std::vector<double>{0.3, 2.0}));
  EXPECT_EQ(o.at("names").value, ParameterValue(std::vector<std::string>{"a", "b c", "3"}));
  EXPECT_EQ(o.at("flags").value, ParameterValue(std::vector<bool>{true, false}));
  EXPECT_EQ(o.at("counts").value, ParameterValue(std::vector<int>{1, 2, -3}));
  EXPECT_EQ(o.at("filter.leaf_size").value, ParameterValue(0.01));
  EXPECT_EQ(o.at("filter.outlier.k").value, ParameterValue(8));
  EXPECT_EQ(o.at("filter.outlier.stddev").value, ParameterValue(1.5));
  EXPECT_EQ(o.at("filter.outlier.stddev").source, path + ":24");
  EXPECT_EQ(o.at("quoted_number").value, ParameterValue("42"));
  EXPECT_EQ(o.at("hex").value, ParameterValue(31));
  EXPECT_TRUE(o.at("empty").value.get<std::vector<double>>().empty());
  // From the wildcard entries.
  EXPECT_EQ(o.at("use_sim_time").value, ParameterValue(false));
  EXPECT_TRUE(o.at("use_sim_time").wildcard);
}

TEST(LoadParameterFile, PrecedenceSpecificThenLater) {
  const std::string path = kData + "/layout.params.yaml";
  // /robot/sensor: '/*/sensor' (line 30) and '/**/sensor' (line 10) are equally specific; later wins.
  auto o = by_name(load_parameter_file(path, "/robot/sensor"));
  EXPECT_EQ(o.at("frame").value, ParameterValue("later_same_rank"));
  EXPECT_EQ(o.at("frame").source, path + ":30");

  // /sensor: "sensor" means "/sensor" and is exact, so it beats '/**/sensor' and '/**'.
  o = by_name(load_parameter_file(path, "/sensor"));
  EXPECT_EQ(o.at("rate").value, ParameterValue(99));
  // '/*/sensor' needs one namespace token, so '/**/sensor' gives the frame.
  EXPECT_EQ(o.at("frame").value, ParameterValue("any_sensor"));
  EXPECT_EQ(o.count("scene"), 0u);

  // /robot/camera: '/robot/*' (one literal) beats '/**'.
  o = by_name(load_parameter_file(path, "/robot/camera"));
  EXPECT_EQ(o.at("rate").value, ParameterValue(3));
  EXPECT_EQ(o.at("frame").value, ParameterValue("world"));

  // /deep/ns/sensor: '/**/sensor' matches at any depth, '/*/sensor' does not.
  o = by_name(load_parameter_file(path, "/deep/ns/sensor"));
  EXPECT_EQ(o.at("rate").value, ParameterValue(2));
  EXPECT_EQ(o.at("frame").value, ParameterValue("any_sensor"));

  // "sensor" as the node name means "/sensor".
  EXPECT_EQ(by_name(load_parameter_file(path, "sensor")).at("rate").value, ParameterValue(99));
}

TEST(LoadParameterFile, EntriesForOtherNodesAreIgnored) {
  const TempFile file("/other:\n  ros__parameters:\n    x: 1\n");
  EXPECT_TRUE(load_parameter_file(file.path(), "/sensor").empty());
}

TEST(NodePattern, Matching) {
  EXPECT_TRUE(node_pattern_matches("/**", "/a"));
  EXPECT_TRUE(node_pattern_matches("/**", "/a/b/c"));
  EXPECT_TRUE(node_pattern_matches("/**/c", "/c"));
  EXPECT_TRUE(node_pattern_matches("/**/c", "/a/b/c"));
  EXPECT_FALSE(node_pattern_matches("/**/c", "/a/b/d"));
  EXPECT_TRUE(node_pattern_matches("/a/*", "/a/x"));
  EXPECT_FALSE(node_pattern_matches("/a/*", "/a/x/y"));
  EXPECT_FALSE(node_pattern_matches("/a/*", "/a"));
  EXPECT_TRUE(node_pattern_matches("node", "/node"));
  EXPECT_FALSE(node_pattern_matches("/node", "/ns/node"));
  EXPECT_THROW(node_pattern_matches("/a*", "/a"), ParameterError);
  EXPECT_THROW(node_pattern_matches("/a//b", "/a/b"), ParameterError);
}

struct FileErrorCase {
  const char* label;
  const char* content;
  int line;
  int column;
  const char* fragment;  // must appear in the message (names the key)
};

void PrintTo(const FileErrorCase& c, std::ostream* os) { *os << c.label; }

class ParameterFileErrors : public ::testing::TestWithParam<FileErrorCase> {};

TEST_P(ParameterFileErrors, MessageStartsWithPathLineColumnAndNamesTheKey) {
  const FileErrorCase& c = GetParam();
  const TempFile file(c.content);
  for (int pass = 0; pass < 2; ++pass) {
    try {
      if (pass == 0) {
        validate_parameter_file(file.path());
      } else {
        load_parameter_file(file.path(), "/sensor");
      }
      ADD_FAILURE() << c.label << ": no error";
    } catch (const ParameterFileError& e) {
      const std::string message = e.what();
      const std::string prefix =
          file.path() + ":" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
      EXPECT_EQ(message.rfind(prefix, 0), 0u) << c.label << ": " << message;
      EXPECT_NE(message.find(c.fragment), std::string::npos) << c.label << ": " << message;
      EXPECT_EQ(e.line(), c.line);
      EXPECT_EQ(e.path(), file.path());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ParameterFileErrors,
    ::testing::Values(
        FileErrorCase{"syntax", "/sensor:\n  ros__parameters:\n    a: [1, 2\n    b: 3\n", 4, 6,
                      "YAML syntax error"},
        FileErrorCase{"top level sequence", "- a\n- b\n", 1, 1, "top level is a sequence"},
        FileErrorCase{"top level scalar", "hello\n", 1, 1, "top level is a scalar"},
        FileErrorCase{"empty file", "# nothing\n", 1, 1, "empty"},
        FileErrorCase{"no ros__parameters", "/sensor:\n  rate: 3\n", 2, 3, "unknown key 'rate'"},
        FileErrorCase{"misspelled ros__parameters", "/sensor:\n  ros_parameters:\n    rate: 3\n", 2,
                      3, "'ros_parameters'"},
        FileErrorCase{"entry not a map", "/sensor: 3\n", 1, 10, "node entry '/sensor'"},
        FileErrorCase{"entry null", "/sensor:\n/other:\n  ros__parameters: {}\n", 1, 1,
                      "node entry '/sensor' is null"},
        FileErrorCase{"entry empty map", "/sensor: {}\n", 1, 1, "has no 'ros__parameters'"},
        FileErrorCase{"ros__parameters not a map", "/sensor:\n  ros__parameters: [1]\n", 2, 20,
                      "'ros__parameters' is a sequence"},
        FileErrorCase{"ros__parameters null", "/sensor:\n  ros__parameters:\n", 2, 3,
                      "'ros__parameters' is null"},
        FileErrorCase{"null value", "/sensor:\n  ros__parameters:\n    rate:\n    x: 1\n", 3, 5,
                      "parameter 'rate' has no value"},
        FileErrorCase{"tilde value", "/sensor:\n  ros__parameters:\n    a:\n      b: ~\n", 4, 7,
                      "parameter 'a.b' has no value"},
        FileErrorCase{"nested sequence", "/sensor:\n  ros__parameters:\n    m: [[1, 2], [3]]\n", 3,
                      9, "parameter 'm': array element [0] is a nested sequence"},
        FileErrorCase{"map in array", "/sensor:\n  ros__parameters:\n    m:\n      - 1\n      - {a: 2}\n",
                      5, 9, "parameter 'm': array element [1] is a map"},
        FileErrorCase{"mixed array", "/sensor:\n  ros__parameters:\n    m: [1, 'two']\n", 3, 12,
                      "parameter 'm': mixed array"},
        FileErrorCase{"empty map value", "/sensor:\n  ros__parameters:\n    m: {}\n", 3, 8,
                      "parameter 'm' is an empty map"},
        FileErrorCase{"duplicate parameter",
                      "/sensor:\n  ros__parameters:\n    rate: 1\n    rate: 2\n", 4, 5,
                      "duplicate key 'rate' (first at line 3)"},
        FileErrorCase{"dotted duplicate", "/sensor:\n  ros__parameters:\n    a: {b: 1}\n    a.b: 2\n",
                      4, 5, "parameter 'a.b' under '/sensor' is given twice"},
        FileErrorCase{"duplicate pattern",
                      "/sensor:\n  ros__parameters: {}\n/sensor:\n  ros__parameters: {}\n", 3, 1,
                      "duplicate node name pattern '/sensor'"},
        FileErrorCase{"bad pattern", "/sen*or:\n  ros__parameters: {x: 1}\n", 1, 1,
                      "'/sen*or'"},
        FileErrorCase{"bad pattern char", "/my-node:\n  ros__parameters: {x: 1}\n", 1, 1,
                      "'my-node' is not a valid name token"},
        FileErrorCase{"bad parameter name", "/sensor:\n  ros__parameters:\n    my-rate: 1\n", 3, 5,
                      "invalid parameter name 'my-rate'"},
        FileErrorCase{"nested namespace", "robot:\n  sensor:\n    ros__parameters: {x: 1}\n", 2, 3,
                      "nested namespace"},
        FileErrorCase{"error in entry for another node",
                      "/other:\n  ros__parameters:\n    x: [1, a]\n", 3, 12, "parameter 'x'"}));

TEST(LoadParameterFile, MissingFile) {
  try {
    validate_parameter_file("/nonexistent/dir/x.params.yaml");
    FAIL();
  } catch (const ParameterFileError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("/nonexistent/dir/x.params.yaml:1:1: cannot open parameter file", 0), 0u)
        << message;
    EXPECT_NE(message.find("No such file"), std::string::npos) << message;
  }
}

TEST(LoadParameterFile, InvalidNodeNameThrows) {
  EXPECT_THROW(load_parameter_file(kData + "/sim.params.yaml", "/a/*"), ParameterError);
}

}  // namespace
}  // namespace gpipm

namespace gpipm {
namespace {

// "/**/segmenter" names its node: a key that node does not declare is a typo, not a setting for other nodes.
TEST(LoadParameterFile, AnEntryEndingInANameIsAddressedToThatNode) {
  TempFile file(
      "/**/table_segmenter:\n  ros__parameters:\n    min_pionts: 50\n"
      "/**:\n  ros__parameters:\n    use_sim_time: true\n");
  const auto o = by_name(load_parameter_file(file.path(), "/perception/table_segmenter"));
  ASSERT_EQ(o.size(), 2u);
  EXPECT_FALSE(o.at("min_pionts").wildcard);
  EXPECT_TRUE(o.at("use_sim_time").wildcard);

  ParameterStore store("/perception/table_segmenter", load_parameter_file(file.path(), "/perception/table_segmenter"));
  store.declare("min_points", 300, "");
  try {
    store.check_no_unused_overrides();
    FAIL() << "a misspelt key under /**/table_segmenter was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(file.path() + ":3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("did you mean 'min_points'?"), std::string::npos) << e.what();
  }
}

TEST(ReadParameterFile, ListsEveryEntryWithItsLineAndWhetherItNamesItsNode) {
  TempFile file("/**:\n  ros__parameters:\n    a: 1\n/ns/*/cam:\n  ros__parameters:\n    b: x\n    c: [1, 2]\n");
  const auto entries = read_parameter_file(file.path());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].pattern, "/**");
  EXPECT_EQ(entries[0].line, 1);
  EXPECT_FALSE(entries[0].names_its_node);
  EXPECT_EQ(entries[1].line, 4);
  EXPECT_TRUE(entries[1].names_its_node);
  ASSERT_EQ(entries[1].parameters.size(), 2u);
  EXPECT_EQ(entries[1].parameters[1].name, "c");
  EXPECT_EQ(entries[1].parameters[1].source, file.path() + ":7");
}

}  // namespace
}  // namespace gpipm
