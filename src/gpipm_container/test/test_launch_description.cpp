#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "gpipm/component_loader.hpp"
#include "gpipm/parameter_value.hpp"
#include "gpipm_container/launch_description.hpp"
#include "gpipm_container/substitution.hpp"

namespace gpipm::launch {
namespace {

namespace fs = std::filesystem;

const std::string kData = std::string(GPIPM_TEST_DATA_DIR) + "/launch";

std::optional<std::string> fake_resolver(const std::string& package) {
  if (package == "gpipm_sim") return std::string("/fake/share/gpipm_sim");
  return std::nullopt;
}

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

// A scratch directory removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "gpipm-launch-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string write(const std::string& relative, const std::string& content) const {
    const fs::path file = fs::path(path_) / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << content;
    return file.string();
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// --- substitutions ---------------------------------------------------------------------------

std::string subst(const std::string& text, const std::map<std::string, std::string>& vars = {},
                  const std::string& file = "/a/b/x.launch.yaml") {
  SubstitutionContext context;
  context.variables = &vars;
  context.current_file = file;
  context.resolver = fake_resolver;
  return substitute(text, context);
}

std::string subst_error(const std::string& text, std::size_t* offset = nullptr) {
  try {
    subst(text, {{"a", "1"}});
  } catch (const SubstitutionError& e) {
    if (offset != nullptr) *offset = e.offset();
    return e.what();
  }
  return "<no exception>";
}

TEST(Substitution, AllForms) {
  setenv("GPIPM_TEST_ENV", "from_env", 1);
  unsetenv("GPIPM_TEST_UNSET");
  const std::map<std::string, std::string> vars{{"a", "x"}, {"b", "y"}, {"which", "GPIPM_TEST_ENV"}};
  EXPECT_EQ(subst("plain text", vars), "plain text");
  EXPECT_EQ(subst("$(var a)_$(var b)", vars), "x_y");
  EXPECT_EQ(subst("$(env GPIPM_TEST_ENV)", vars), "from_env");
  EXPECT_EQ(subst("$(env GPIPM_TEST_UNSET dflt)", vars), "dflt");
  EXPECT_EQ(subst("$(env GPIPM_TEST_UNSET 'two words')", vars), "two words");
  EXPECT_EQ(subst("$(env GPIPM_TEST_UNSET '')", vars), "");
  EXPECT_EQ(subst("$(env $(var which))", vars), "from_env");
  EXPECT_EQ(subst("$(dirname)/cfg", vars), "/a/b/cfg");
  EXPECT_EQ(subst("$(find-pkg-share gpipm_sim)/w", vars), "/fake/share/gpipm_sim/w");
  EXPECT_EQ(subst("f(x) = $(var a))", vars), "f(x) = x)");
}

TEST(Substitution, Errors) {
  std::size_t offset = 0;
  EXPECT_TRUE(contains(subst_error("ab $(var nope)", &offset), "unknown launch argument 'nope'"));
  EXPECT_EQ(offset, 3u);
  EXPECT_TRUE(contains(subst_error("$(var a"), "unbalanced"));
  EXPECT_TRUE(contains(subst_error("$(env GPIPM_TEST_UNSET)"), "'GPIPM_TEST_UNSET' is not set"));
  EXPECT_TRUE(contains(subst_error("$(find-pkg-share nope)"), "package 'nope' not found"));
  EXPECT_TRUE(contains(subst_error("$(eval 1+1)"), "unknown substitution 'eval'"));
  EXPECT_TRUE(contains(subst_error("$(var)"), "wrong number of arguments"));
  EXPECT_TRUE(contains(subst_error("$(var a b)"), "wrong number of arguments"));
  EXPECT_TRUE(contains(subst_error("$()"), "empty substitution"));
  EXPECT_TRUE(contains(subst_error("$(env X 'open)"), "unterminated quote"));
}

TEST(Substitution, DefaultResolverSearchesPrefixPaths) {
  TempDir dir;
  dir.write("prefix_b/share/pkg_b/package.xml", "");
  dir.write("prefix_a/share/pkg_a/package.xml", "");
  const std::string old_cmake = std::getenv("CMAKE_PREFIX_PATH") ? std::getenv("CMAKE_PREFIX_PATH") : "";
  setenv("GPIPM_PREFIX_PATH", (dir.path() + "/missing:" + dir.path() + "/prefix_a").c_str(), 1);
  setenv("CMAKE_PREFIX_PATH", (dir.path() + "/prefix_b").c_str(), 1);
  EXPECT_EQ(find_package_share("pkg_a"), dir.path() + "/prefix_a/share/pkg_a");
  EXPECT_EQ(find_package_share("pkg_b"), dir.path() + "/prefix_b/share/pkg_b");
  EXPECT_EQ(find_package_share("pkg_c"), std::nullopt);
  unsetenv("GPIPM_PREFIX_PATH");
  setenv("CMAKE_PREFIX_PATH", old_cmake.c_str(), 1);
}

// One search: a package the container would load components from (here one only in an isolated colcon install) is
// the package $(find-pkg-share) finds.
TEST(Substitution, FindPkgShareSearchesWhereTheComponentLoaderSearches) {
  TempDir dir;
  dir.write("colcon_install/pkg_d/share/pkg_d/package.xml", "");
  const char* old = std::getenv("COLCON_PREFIX_PATH");
  const std::string old_colcon = old ? old : "";
  setenv("COLCON_PREFIX_PATH", (dir.path() + "/colcon_install").c_str(), 1);
  const auto loader = component_search_prefixes();
  const std::string prefix = fs::weakly_canonical(dir.path() + "/colcon_install/pkg_d").string();
  EXPECT_NE(std::find(loader.begin(), loader.end(), prefix), loader.end());
  EXPECT_EQ(find_package_share("pkg_d"), prefix + "/share/pkg_d");
  SubstitutionContext context;
  EXPECT_EQ(substitute("$(find-pkg-share pkg_d)/x", context), prefix + "/share/pkg_d/x");
  if (old) setenv("COLCON_PREFIX_PATH", old_colcon.c_str(), 1);
  else unsetenv("COLCON_PREFIX_PATH");
}

// --- command-line args -----------------------------------------------------------------------

TEST(ParseLaunchArguments, Forms) {
  const auto args = parse_launch_arguments({"scene:=office", "empty:=", "url:=a:=b"});
  EXPECT_EQ(args.at("scene"), "office");
  EXPECT_EQ(args.at("empty"), "");
  EXPECT_EQ(args.at("url"), "a:=b");
  EXPECT_THROW(parse_launch_arguments({"scene=office"}), std::invalid_argument);
  EXPECT_THROW(parse_launch_arguments({":=x"}), std::invalid_argument);
  EXPECT_THROW(parse_launch_arguments({"a:=1", "a:=2"}), std::invalid_argument);
  try {
    parse_launch_arguments({"bad-name:=1"});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "'bad-name:=1'")) << e.what();
  }
}

// --- a valid plan ----------------------------------------------------------------------------

TEST(LoadLaunchFile, ValidPlan) {
  unsetenv("GPIPM_TEST_UNSET_VARIABLE");
  const std::string path = kData + "/bringup/main.launch.yaml";
  const LaunchPlan plan = load_launch_file(path, {}, fake_resolver);
  EXPECT_EQ(plan.file, path);
  EXPECT_EQ(plan.args, (std::map<std::string, std::string>{{"rate", "30"}, {"scene", "kitchen_mixed"}}));

  ASSERT_EQ(plan.containers.size(), 2u);
  const ContainerSpec& perception = plan.containers[0];
  EXPECT_EQ(perception.pkg, "gpipm_container");
  EXPECT_EQ(perception.exec, "component_container_mt");
  EXPECT_EQ(perception.name, "perception");
  EXPECT_EQ(perception.ns, "/");
  EXPECT_EQ(perception.host, "robot");
  EXPECT_TRUE(perception.required);
  EXPECT_EQ(perception.source, path + ":6");
  ASSERT_EQ(perception.nodes.size(), 2u);

  const ComposableNodeSpec& sensor = perception.nodes[0];
  EXPECT_EQ(sensor.pkg, "gpipm_sim");
  EXPECT_EQ(sensor.plugin, "gpipm_sim::RgbdSensor");
  EXPECT_EQ(sensor.name, "sensor");
  EXPECT_EQ(sensor.ns, "/");
  EXPECT_EQ(sensor.source, path + ":13");
  ASSERT_EQ(sensor.params.size(), 7u);
  // Found in an ancestor directory of bringup/.
  EXPECT_EQ(sensor.params[0].file, fs::path(kData + "/config/sim.params.yaml").lexically_normal().string());
  EXPECT_TRUE(sensor.params[0].name.empty());
  EXPECT_EQ(sensor.params[1].name, "scene");
  EXPECT_EQ(sensor.params[1].value_text, "kitchen_mixed");
  EXPECT_EQ(sensor.params[1].source, path + ":14");
  EXPECT_EQ(sensor.params[2].value_text, "30");  // plain: typed after substitution
  EXPECT_EQ(parse_parameter_value(sensor.params[2].value_text), ParameterValue(30));
  // A quoted substitution is typed by what it expands to (quoting is YAML hygiene, as in ROS 2).
  EXPECT_EQ(sensor.params[3].value_text, "30");
  EXPECT_EQ(sensor.params[4].value_text, "kitchen_mixed_2");
  EXPECT_EQ(sensor.params[5].value_text, "[0.5, 30.0]");
  EXPECT_EQ(sensor.params[6].value_text, "/fake/share/gpipm_sim/worlds");
  ASSERT_EQ(sensor.remaps.size(), 1u);
  EXPECT_EQ(sensor.remaps[0].from, "cloud");
  EXPECT_EQ(sensor.remaps[0].to, "/sensor/points");
  ASSERT_EQ(sensor.extra_args.size(), 1u);
  EXPECT_EQ(sensor.extra_args[0].name, "use_intra_process_comms");
  EXPECT_EQ(sensor.extra_args[0].value_text, "true");

  const ComposableNodeSpec& segmenter = perception.nodes[1];
  EXPECT_EQ(segmenter.ns, "/perception");
  EXPECT_EQ(segmenter.source, path + ":20");
  EXPECT_TRUE(segmenter.params.empty());

  ASSERT_EQ(plan.nodes.size(), 1u);
  const NodeSpec& recorder = plan.nodes[0];
  EXPECT_EQ(recorder.pkg, "gpipm_bag");
  EXPECT_EQ(recorder.exec, "record");
  EXPECT_EQ(recorder.ns, "/");
  EXPECT_EQ(recorder.args, (std::vector<std::string>{"--all", "-o", "sessions/kitchen_mixed run"}));
  EXPECT_FALSE(recorder.required);
  EXPECT_TRUE(recorder.respawn.enabled);
  EXPECT_EQ(recorder.respawn.delay_s, 1.0);
  EXPECT_EQ(recorder.respawn.max_retries, -1);
  ASSERT_EQ(recorder.params.size(), 1u);
  EXPECT_EQ(parse_parameter_value(recorder.params[0].value_text),
            ParameterValue(fs::absolute(kData + "/bringup").lexically_normal().string()));

  // From the include, with the args it passed.
  const ContainerSpec& arm = plan.containers[1];
  EXPECT_EQ(arm.name, "arm_container");
  EXPECT_EQ(arm.ns, "/arm");
  EXPECT_FALSE(arm.required);
  EXPECT_TRUE(contains(arm.source, "other.launch.yaml:5")) << arm.source;
  ASSERT_EQ(arm.nodes.size(), 1u);
  EXPECT_EQ(arm.nodes[0].ns, "/arm");
  ASSERT_EQ(arm.nodes[0].params.size(), 2u);
  EXPECT_EQ(arm.nodes[0].params[0].file, sensor.params[0].file);
  EXPECT_EQ(arm.nodes[0].params[1].value_text, "30");

  const std::string printed = plan.to_string();
  EXPECT_TRUE(contains(printed, "container /perception")) << printed;
  EXPECT_TRUE(contains(printed, "component /perception/segmenter")) << printed;
  EXPECT_TRUE(contains(printed, "node /recorder")) << printed;
  EXPECT_TRUE(contains(printed, "container /arm/arm_container")) << printed;
}

TEST(LoadLaunchFile, CommandLineArgsOverrideDefaults) {
  const std::string path = kData + "/bringup/main.launch.yaml";
  const LaunchPlan plan = load_launch_file(path, {{"scene", "office"}, {"rate", "5"}}, fake_resolver);
  EXPECT_EQ(plan.args.at("scene"), "office");
  const ComposableNodeSpec& sensor = plan.containers[0].nodes[0];
  EXPECT_EQ(sensor.params[1].value_text, "office");
  EXPECT_EQ(sensor.params[4].value_text, "office_2");
  EXPECT_EQ(plan.containers[1].nodes[0].params[1].value_text, "5");
}

TEST(LoadLaunchFile, ResolvesRelativeToCurrentDirectoryLast) {
  TempDir cwd;
  cwd.write("cwd_config/only_here.params.yaml", "/x:\n  ros__parameters: {a: 1}\n");
  // Not below `cwd`, so only the current-directory rule can find the file.
  TempDir elsewhere;
  const std::string launch = elsewhere.write(
      "l.launch.yaml",
      "launch:\n  - node: {pkg: p, exec: e, name: n, param: [{from: cwd_config/only_here.params.yaml}]}\n");
  const fs::path old = fs::current_path();
  fs::current_path(cwd.path());
  LaunchPlan plan;
  EXPECT_NO_THROW(plan = load_launch_file(launch, {}));
  fs::current_path(old);
  ASSERT_EQ(plan.nodes.size(), 1u);
  ASSERT_EQ(plan.nodes[0].params.size(), 1u);
  EXPECT_EQ(plan.nodes[0].params[0].file,
            (fs::path(cwd.path()) / "cwd_config/only_here.params.yaml").lexically_normal().string());
}

// --- errors ----------------------------------------------------------------------------------

struct ErrorCase {
  const char* label;
  const char* content;  // written to <tmp>/bringup/test.launch.yaml
  int line;
  int column;            // 0: not checked
  const char* fragment;  // must appear in the message (names the key)
  const char* cli = "";  // one "name:=value" or empty
  const char* error_file = "bringup/test.launch.yaml";
};

void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.label; }

class LaunchErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(LaunchErrors, MessageStartsWithFileLineAndNamesTheKey) {
  unsetenv("GPIPM_TEST_UNSET");
  const ErrorCase& c = GetParam();
  TempDir dir;
  dir.write("config/good.params.yaml", "/**:\n  ros__parameters:\n    a: 1\n");
  dir.write("config/broken.params.yaml", "/sensor:\n  ros__parameters:\n    rate: [1, fast]\n");
  dir.write("bringup/child.launch.yaml", "launch:\n  - arg: {name: a, default: x}\n");
  dir.write("bringup/cycle.launch.yaml", "launch:\n  - include: {file: bringup/test.launch.yaml}\n");
  const std::string path = dir.write("bringup/test.launch.yaml", c.content);
  std::map<std::string, std::string> cli;
  if (*c.cli != '\0') cli = parse_launch_arguments({c.cli});
  try {
    load_launch_file(path, cli, fake_resolver);
    FAIL() << c.label << ": no error";
  } catch (const LaunchError& e) {
    const std::string message = e.what();
    const std::string file = (fs::path(dir.path()) / c.error_file).string();
    const std::string prefix = file + ":" + std::to_string(c.line) + ":";
    EXPECT_EQ(message.rfind(prefix, 0), 0u) << c.label << ": " << message;
    if (c.column != 0) {
      EXPECT_EQ(e.column(), c.column) << c.label << ": " << message;
    }
    EXPECT_TRUE(contains(message, c.fragment)) << c.label << ": " << message;
    EXPECT_EQ(e.line(), c.line) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, LaunchErrors,
    ::testing::Values(
        ErrorCase{"unknown key in composable node",
                  "launch:\n"
                  "  - node_container:\n"
                  "      pkg: gpipm_container\n"
                  "      exec: component_container\n"
                  "      name: perception\n"
                  "      composable_node:\n"
                  "        - {pkg: a, plugin: a::A, name: one}\n"
                  "        - {pkg: a, plgin: a::B, name: two}\n",
                  8, 20,
                  "node_container 'perception': composable_node[1]: unknown key 'plgin' (expected "
                  "one of pkg, plugin, name"},
        ErrorCase{"missing required key",
                  "launch:\n  - arg: {name: x, default: y}\n  - node: {pkg: p, name: n}\n", 3, 11,
                  "node 'n': missing required key 'exec'"},
        ErrorCase{"wrong type for remap",
                  "launch:\n  - node:\n      pkg: p\n      exec: e\n      name: n\n      remap: cloud\n",
                  6, 14, "node 'n': 'remap' must be a sequence"},
        ErrorCase{"wrong type for action body", "launch:\n  - node: [p, e]\n", 2, 11,
                  "node must be a map"},
        ErrorCase{"param value is a map",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, param: [{name: a, value: {b: 1}}]}\n",
                  2, 63, "param[0] 'a': 'value' must be a scalar or a sequence"},
        ErrorCase{"unknown action", "launch:\n  - arg: {name: a, default: b}\n  - nodes: {pkg: p}\n", 3,
                  5, "launch[1]: unknown action 'nodes'"},
        ErrorCase{"two keys in one action",
                  "launch:\n  - node: {pkg: p, exec: e, name: n}\n    arg: {name: a}\n", 2, 5,
                  "exactly one key"},
        ErrorCase{"undeclared command line arg", "launch:\n  - arg: {name: scene, default: a}\n", 1,
                  1, "launch argument 'foo' given on the command line is not declared", "foo:=1"},
        ErrorCase{"arg without default", "launch:\n  - arg: {name: scene}\n", 2, 10,
                  "arg 'scene' has no default"},
        ErrorCase{"duplicate arg", "launch:\n  - arg: {name: a, default: 1}\n  - arg: {name: a, default: 2}\n",
                  3, 17, "arg 'a' is declared twice"},
        ErrorCase{"duplicate container names",
                  "launch:\n"
                  "  - node_container: {pkg: gpipm_container, exec: component_container, name: c}\n"
                  "  - node_container: {pkg: gpipm_container, exec: component_container, name: c}\n",
                  3, 77, "duplicate node name /c (first defined at"},
        ErrorCase{"duplicate component and node",
                  "launch:\n"
                  "  - node_container:\n"
                  "      {pkg: gpipm_container, exec: component_container, name: c, namespace: ns,\n"
                  "       composable_node: [{pkg: a, plugin: a::A, name: worker}]}\n"
                  "  - node: {pkg: p, exec: e, name: worker, namespace: /ns}\n",
                  5, 35, "duplicate node name /ns/worker"},
        ErrorCase{"same name in other namespace is fine but bad name is not",
                  "launch:\n  - node: {pkg: p, exec: e, name: my-node}\n", 2, 35,
                  "'name' value 'my-node' is not a valid node name"},
        ErrorCase{"bad namespace", "launch:\n  - node: {pkg: p, exec: e, name: n, namespace: /a//b}\n",
                  2, 49, "'namespace' value '/a//b' is not a valid namespace"},
        ErrorCase{"unknown var",
                  "launch:\n  - arg: {name: a, default: x}\n  - node: {pkg: p, exec: e, name: $(var nope)}\n",
                  3, 35, "'name': unknown launch argument 'nope'"},
        ErrorCase{"var used before its arg",
                  "launch:\n  - let: {name: x, value: $(var later)}\n  - arg: {name: later, default: 1}\n",
                  2, 27, "unknown launch argument 'later'"},
        ErrorCase{"unbalanced substitution",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, args: \"--x $(var a\"}\n", 2, 49,
                  "'args': unbalanced '$('"},
        ErrorCase{"unset env without default",
                  "launch:\n  - arg: {name: a, default: $(env GPIPM_TEST_UNSET)}\n", 2, 29,
                  "'default': environment variable 'GPIPM_TEST_UNSET' is not set"},
        ErrorCase{"unknown package",
                  "launch:\n  - include: {file: $(find-pkg-share nope)/x.launch.yaml}\n", 2, 21,
                  "package 'nope' not found"},
        ErrorCase{"unknown substitution", "launch:\n  - let: {name: x, value: $(anon y)}\n", 2, 27,
                  "unknown substitution 'anon'"},
        ErrorCase{"missing param file",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, param: [{from: config/missing.params.yaml}]}\n",
                  2, 53, "param[0]: 'from': parameter file 'config/missing.params.yaml' not found"},
        ErrorCase{"invalid param file",
                  "launch:\n  - node: {pkg: p, exec: e, name: n,\n           param: [{from: config/broken.params.yaml}]}\n",
                  3, 27, "config/broken.params.yaml:3:"},
        ErrorCase{"from with name",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, param: [{from: config/good.params.yaml, name: a}]}\n",
                  2, 78, "'name' cannot be combined with 'from'"},
        ErrorCase{"param without value",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, param: [{name: a}]}\n", 2, 46,
                  "param[0]: missing required key 'value'"},
        ErrorCase{"mixed array value",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, param: [{name: a, value: [1, x]}]}\n",
                  2, 63, "param[0] 'a': mixed array"},
        ErrorCase{"bad bool",
                  "launch:\n  - node_container: {pkg: x, exec: y, name: c, required: maybe}\n", 2, 58,
                  "'required' must be true or false, not 'maybe'"},
        ErrorCase{"not a container executable",
                  "launch:\n  - node_container: {pkg: gpipm_container, exec: component_contaner, name: c}\n",
                  2, 50, "'exec' value 'component_contaner' is not a gpipm_container executable"},
        ErrorCase{"include missing file", "launch:\n  - include: {file: nowhere.launch.yaml}\n", 2, 21,
                  "launch file 'nowhere.launch.yaml' not found"},
        ErrorCase{"include passes undeclared arg",
                  "launch:\n  - include:\n      file: child.launch.yaml\n      arg:\n        - {name: a, value: 1}\n        - {name: b, value: 2}\n",
                  6, 11, "launch argument 'b' given by the include at"},
        ErrorCase{"include cycle", "launch:\n  - include: {file: cycle.launch.yaml}\n", 2, 21,
                  "include cycle", "", "bringup/cycle.launch.yaml"},
        ErrorCase{"yaml syntax", "launch:\n  - node: {pkg: p, exec: e\n  - node: {}\n", 3, 0,
                  "YAML syntax error"},
        ErrorCase{"no launch key", "nodes:\n  - node: {}\n", 1, 1, "unknown key 'nodes'"},
        ErrorCase{"not a map", "- node: {}\n", 1, 1, "map with the single key 'launch'"},
        ErrorCase{"launch not a sequence", "launch: {node: {}}\n", 1, 9,
                  "'launch' must be a sequence of actions"},
        ErrorCase{"set_env after a container",
                  "launch:\n  - node_container: {pkg: gpipm_container, exec: component_container, name: c}\n"
                  "  - set_env: {name: GPIPM_DDS_PROFILE, value: network}\n",
                  3, 5, "set_env must come before every node_container and node"},
        ErrorCase{"set_env without value", "launch:\n  - set_env: {name: X}\n", 2, 0, "'value'"},
        ErrorCase{"set_env bad name", "launch:\n  - set_env: {name: 'A=B', value: c}\n", 2, 0,
                  "'A=B' is not an environment variable name"},
        ErrorCase{"respawn delay not a number",
                  "launch:\n  - node_container: {pkg: gpipm_container, exec: component_container, name: c,"
                  " respawn: true, respawn_delay: soon}\n",
                  2, 0, "'respawn_delay' must be a number"},
        ErrorCase{"respawn retries without respawn",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, respawn_max_retries: 3}\n", 2, 0,
                  "'respawn_max_retries' without 'respawn: true'"},
        // The range is the one enforced: 1e6 was printed as "100000" (std::to_string cut to six characters).
        ErrorCase{"respawn retries out of range",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, respawn: true, respawn_max_retries: 2000000}\n", 2, 0,
                  "'respawn_max_retries' must be a number in [-1, 1000000], not '2000000'"},
        ErrorCase{"respawn retries not whole",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, respawn: true, respawn_max_retries: 1.5}\n", 2, 0,
                  "'respawn_max_retries' must be a whole number"},
        ErrorCase{"launch-prefix with an open quote",
                  "launch:\n  - node: {pkg: p, exec: e, name: n, launch-prefix: \"gdb -ex 'run --args\"}\n", 2, 0,
                  "'launch-prefix' has an unterminated ' quote"}));

TEST(LoadLaunchFile, RespawnOfContainersAndNodes) {
  TempDir dir;
  const std::string path = dir.write("bringup/respawn.launch.yaml",
                                     "launch:\n  - arg: {name: again, default: 'false'}\n"
                                     "  - node_container: {pkg: gpipm_container, exec: component_container, name: c,"
                                     " respawn: $(var again), respawn_delay: 0.5, respawn_max_retries: 2}\n"
                                     "  - node: {pkg: p, exec: e, name: n}\n");
  const LaunchPlan plan = load_launch_file(path, {{"again", "true"}}, fake_resolver);
  ASSERT_EQ(plan.containers.size(), 1u);
  EXPECT_TRUE(plan.containers[0].respawn.enabled);
  EXPECT_EQ(plan.containers[0].respawn.delay_s, 0.5);
  EXPECT_EQ(plan.containers[0].respawn.max_retries, 2);
  EXPECT_FALSE(plan.nodes[0].respawn.enabled);
  EXPECT_TRUE(contains(plan.to_string(), "respawn (after 0.5 s, at most 2 times)")) << plan.to_string();
}

TEST(LoadLaunchFile, LaunchPrefixOfContainersAndNodesIsSplitLikeAShell) {
  TempDir dir;
  const std::string path = dir.write("bringup/prefix.launch.yaml",
                                     "launch:\n  - arg: {name: out, default: /tmp/h}\n"
                                     "  - node_container: {pkg: gpipm_container, exec: component_container, name: c,"
                                     " launch-prefix: \"heaptrack -o '$(var out) c'\"}\n"
                                     "  - node: {pkg: p, exec: e, name: n, launch-prefix: [valgrind, --leak-check=full]}\n"
                                     "  - node: {pkg: p, exec: e, name: m}\n");
  const LaunchPlan plan = load_launch_file(path, {}, fake_resolver);
  EXPECT_EQ(plan.containers[0].prefix, (std::vector<std::string>{"heaptrack", "-o", "/tmp/h c"}));
  EXPECT_EQ(plan.nodes[0].prefix, (std::vector<std::string>{"valgrind", "--leak-check=full"}));
  EXPECT_TRUE(plan.nodes[1].prefix.empty());
  EXPECT_TRUE(contains(plan.to_string(), "under heaptrack -o '/tmp/h c'")) << plan.to_string();
  EXPECT_EQ(split_words("a  'b c'\t\"d\"e"), (std::vector<std::string>{"a", "b c", "de"}));
  EXPECT_THROW(split_words("x \"y"), std::invalid_argument);
}

TEST(LoadLaunchFile, SetEnvIsKeptInOrderWithSubstitutions) {
  TempDir dir;
  const std::string path = dir.write("bringup/env.launch.yaml",
                                     "launch:\n  - arg: {name: dds, default: loopback}\n"
                                     "  - set_env: {name: GPIPM_DDS_PROFILE, value: $(var dds)}\n"
                                     "  - set_env: {name: OTHER, value: 'a b'}\n"
                                     "  - node_container: {pkg: gpipm_container, exec: component_container, name: c,"
                                     " host: robot}\n");
  const LaunchPlan plan = load_launch_file(path, {{"dds", "network"}}, fake_resolver);
  ASSERT_EQ(plan.environment.size(), 2u);
  EXPECT_EQ(plan.environment[0].name, "GPIPM_DDS_PROFILE");
  EXPECT_EQ(plan.environment[0].value, "network");
  EXPECT_TRUE(contains(plan.environment[0].source, "env.launch.yaml:3")) << plan.environment[0].source;
  EXPECT_EQ(plan.environment[1].value, "a b");
  ASSERT_EQ(plan.containers.size(), 1u);
  EXPECT_EQ(plan.containers[0].host, "robot");
  EXPECT_TRUE(contains(plan.to_string(), "set_env OTHER='a b'")) << plan.to_string();
}

TEST(LoadLaunchFile, MissingFile) {
  try {
    load_launch_file("/nonexistent/x.launch.yaml", {});
    FAIL();
  } catch (const LaunchError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/x.launch.yaml:1:1: cannot open launch file", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace gpipm::launch
