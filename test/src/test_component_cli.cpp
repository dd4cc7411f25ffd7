// `gpipm component|topic|param` against a running container process, over DDS.
#include <gtest/gtest.h>
#include <signal.h>

#include <gpipm/component_loader.hpp>
#include <gpipm/component_parameters.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <std_msgs/msg/string.hpp>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "process_helpers.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;

namespace {

CommandResult gpipm_cmd(std::vector<std::string> args) {
  args.insert(args.begin(), gpipm_exe());
  return run_command(args, 30s);
}

class ContainerCli : public ::testing::Test {
 protected:
  void SetUp() override {
    container_ = start_container("cli_container");
    ASSERT_TRUE(container_);
  }
  void TearDown() override {
    if (container_) {
      EXPECT_EQ(container_->stop(SIGINT, 10s), 0) << container_->output();
    }
  }
  std::unique_ptr<Background> container_;
};
}  // namespace

// A container that is not running is reported at once, with the ones that are.
TEST_F(ContainerCli, LoadingIntoAContainerThatDoesNotExistFailsAtOnceNamingTheRunningOnes) {
  const auto r = gpipm_cmd({"component", "load", "/nosuch_container", "gpipm_system_tests", "gpipm_system_tests::Echo"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_LT(r.seconds, 5.0) << r.output;
  EXPECT_TRUE(contains(r.output, "no container '/nosuch_container' is running")) << r.output;
  EXPECT_TRUE(contains(r.output, "/cli_container")) << r.output;
}

// Every component gpipm ships declares its parameters in the index; docs/parameters.md is generated from those
// files.
TEST(ComponentIndex, EveryShippedComponentHasItsParameterDeclarations) {
  const std::vector<std::string> packages = {"gpipm_bag", "gpipm_calibration", "gpipm_learning", "gpipm_perception",
                                             "gpipm_sim", "gpipm_sorting"};
  int shipped = 0;
  for (const ComponentInfo& c : find_all_components()) {
    if (std::find(packages.begin(), packages.end(), c.package) == packages.end()) continue;
    ++shipped;
    const auto declared = find_component_parameters(c);
    ASSERT_TRUE(declared.has_value()) << c.class_name << " installs no component_parameters/ file";
    EXPECT_FALSE(declared->parameters.empty()) << c.class_name;
    EXPECT_FALSE(declared->node_name.empty()) << c.class_name;
  }
  EXPECT_GE(shipped, 11);
  std::vector<std::string> args = {"component", "types", "--markdown"};
  args.insert(args.end(), packages.begin(), packages.end());
  const auto r = gpipm_cmd(args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(workspace_file("docs/parameters.md"));
  std::stringstream docs;
  docs << in.rdbuf();
  EXPECT_EQ(docs.str(), r.output) << "docs/parameters.md is not what `gpipm component types --markdown "
                                     "gpipm_bag ... gpipm_sorting` prints; write it anew";
}

// Components that start with their defaults are constructed here and compared with their files, so a parameter
// added to the code but not to its file fails here rather than in a user's launch (a container refuses such a
// component too).
TEST(ComponentIndex, DeclarationFilesMatchWhatTheComponentsDeclare) {
  const std::string dir = (std::filesystem::temp_directory_path() / "gpipm_declarations_test").string();
  std::filesystem::create_directories(dir);
  for (const std::string name : {"gpipm_sorting::SceneModel", "gpipm_sorting::SortingCoordinator",
                                 "gpipm_sim::RgbdSensor", "gpipm_sim::SimOperator", "gpipm_perception::PcdPublisher",
                                 "gpipm_perception::CloudMonitor", "gpipm_perception::TableSegmenter",
                                 "gpipm_bag::BagRecorder"}) {
    const ComponentInfo info = find_component(name.substr(0, name.find("::")), name);
    const auto declared = find_component_parameters(info);
    ASSERT_TRUE(declared.has_value()) << name;
    NodeOptions options;
    options.start_parameter_services = false;
    options.publish_logs = false;
    if (name == "gpipm_bag::BagRecorder") options.parameter("output", dir + "/declarations.mcap");
    ComponentLoader loader;
    auto node = loader.create(info, options);
    const auto drift = compare_declarations(*declared, node->parameters().list());
    EXPECT_TRUE(drift.empty()) << ::testing::PrintToString(drift);
  }
  std::filesystem::remove_all(dir);
}

// A typo under an entry that names its node ("/**/echo") is refused, not run with the default.
TEST_F(ContainerCli, ATypoUnderAWildcardEntryThatNamesItsNodeIsRefused) {
  const auto r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_system_tests", "gpipm_system_tests::Echo",
                            "-n", "echo", "--params-file", data_file("typo_wildcard.params.yaml")});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "typo_wildcard.params.yaml:3")) << r.output;
  EXPECT_TRUE(contains(r.output, "did you mean 'prefix'?")) << r.output;
}

// A declared component's parameters are checked against its declaration file before it is constructed.
TEST_F(ContainerCli, AComponentsDeclarationsAreCheckedBeforeItStarts) {
  const auto r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_perception", "gpipm_perception::PcdPublisher",
                            "-p", "rate:=5000.0", "-p", "seeed:=2"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "above the maximum 1000")) << r.output;
  EXPECT_TRUE(contains(r.output, "did you mean 'seed'?")) << r.output;
  EXPECT_FALSE(contains(container_->output(), "publishing")) << container_->output();
}

TEST_F(ContainerCli, LoadListUseAndUnloadAComponent) {
  auto r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_system_tests", "gpipm_system_tests::Echo", "-n",
                      "echo1", "-p", "prefix:=X-", "-r", "in:=/echo/in", "-r", "out:=/echo/out"});
  ASSERT_EQ(r.exit_code, 0) << r.output << container_->output();
  EXPECT_TRUE(contains(r.output, "loaded component 1")) << r.output;
  EXPECT_TRUE(contains(r.output, "'/echo1'")) << r.output;

  r = gpipm_cmd({"component", "list"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "/cli_container")) << r.output;
  EXPECT_TRUE(contains(r.output, "1  /echo1\n")) << r.output;

  r = gpipm_cmd({"param", "get", "/echo1", "prefix"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "prefix: X-")) << r.output;
  r = gpipm_cmd({"param", "list", "/echo1"});
  EXPECT_TRUE(contains(r.output, "prefix (string): text put before each message")) << r.output;
  // ros2 param set's service: the new value is the node's; one of another type is refused with the reason.
  r = gpipm_cmd({"param", "set", "/echo1", "prefix", "Y-"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "set prefix to Y-")) << r.output;
  r = gpipm_cmd({"param", "get", "/echo1", "prefix"});
  EXPECT_TRUE(contains(r.output, "prefix: Y-")) << r.output;
  r = gpipm_cmd({"param", "set", "/echo1", "prefix", "3"});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "setting parameter 'prefix' of node '/echo1' failed")) << r.output;

  // The loaded component works: this process publishes, the component in the container answers.
  NodeOptions o;
  o.publish_logs = false;
  Node n("cli_test_peer", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(n);
  std::vector<std::string> got;
  auto sub = n.create_subscription<std_msgs::msg::String>("/echo/out", QoS::reliable(100),
                                                [&](const std_msgs::msg::String& m) { got.push_back(m.data); });
  auto pub = n.create_publisher<std_msgs::msg::String>("/echo/in", QoS::reliable(100));
  ASSERT_TRUE(pub->wait_for_subscriptions(1, 10s));
  std_msgs::msg::String m;
  m.data = "hello";
  pub->publish(m);
  ASSERT_TRUE(ex.spin_until([&] { return !got.empty(); }, 10s));
  EXPECT_EQ(got.front(), "X-hello");

  // topic list / echo / hz see the same topics from yet another process.
  r = gpipm_cmd({"topic", "list", "-t"});
  EXPECT_TRUE(contains(r.output, "/echo/in [std_msgs/msg/String]")) << r.output;
  std::atomic<bool> stop{false};
  std::thread ticker([&] {
    while (!stop) {
      std_msgs::msg::String t;
      t.data = "tick";
      pub->publish(t);
      std::this_thread::sleep_for(50ms);
    }
  });
  r = gpipm_cmd({"topic", "echo", "/echo/out", "--count", "2"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "data: X-tick")) << r.output;
  r = gpipm_cmd({"topic", "hz", "/echo/in", "--duration", "3"});
  stop = true;
  ticker.join();
  EXPECT_TRUE(contains(r.output, "average rate:")) << r.output;

  r = gpipm_cmd({"component", "unload", "/cli_container", "1"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = gpipm_cmd({"component", "list", "/cli_container"});
  EXPECT_FALSE(contains(r.output, "/echo1")) << r.output;
  // Unloaded means unloaded: nothing answers any more (first drain the echoes queued while we were not spinning).
  ex.spin_until([] { return false; }, 500ms);
  got.clear();
  pub->publish(m);
  ex.spin_until([] { return false; }, 1s);
  EXPECT_TRUE(got.empty());
}

TEST_F(ContainerCli, LoadErrorsComeBackWithTheReasonAndTheContainerKeepsServing) {
  auto r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_system_tests", "gpipm_system_tests::Nope"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "not found")) << r.output;
  EXPECT_TRUE(contains(r.output, "gpipm_system_tests::Echo")) << "should list what the package provides\n" << r.output;

  r = gpipm_cmd({"component", "load", "/cli_container", "no_such_package", "no_such_package::X"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "no_such_package")) << r.output;

  r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_system_tests", "gpipm_system_tests::Thrower"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "Thrower refuses to start (on purpose)")) << r.output;

  r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_system_tests", "gpipm_system_tests::Echo", "-p",
                 "prefx:=1"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "unknown parameter 'prefx'")) << r.output;

  r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_system_tests", "gpipm_system_tests::Echo", "-p",
                 "prefix:=[1, 2]"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "prefix")) << r.output;

  // A PCD file PCL's reader would crash on (text named .pcd): the load fails naming it, the container lives on.
  namespace fs = std::filesystem;
  const fs::path not_pcd = fs::temp_directory_path() / ("gpipm_not_a_cloud_" + std::to_string(::getpid()) + ".pcd");
  std::ofstream(not_pcd) << "these are not the points you are looking for\n";
  r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_perception", "gpipm_perception::PcdPublisher", "-p",
                 "file:=" + not_pcd.string()});
  fs::remove(not_pcd);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, not_pcd.string())) << r.output;
  EXPECT_TRUE(contains(r.output, "not a PCD header keyword")) << r.output;

  r = gpipm_cmd({"component", "unload", "/cli_container", "42"});
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, "no component with id 42")) << r.output;

  EXPECT_TRUE(container_->running());
  r = gpipm_cmd({"component", "load", "/cli_container", "gpipm_system_tests", "gpipm_system_tests::Echo"});
  EXPECT_EQ(r.exit_code, 0) << "after all those errors a good load still works\n" << r.output;
}

TEST(Cli, HelpForEveryCommand) {
  for (const auto& cmd : std::vector<std::vector<std::string>>{{"--help"},
                                                               {"launch", "--help"},
                                                               {"component", "load", "--help"},
                                                               {"component", "list", "--help"},
                                                               {"component", "unload", "--help"},
                                                               {"topic", "list", "--help"},
                                                               {"topic", "echo", "--help"},
                                                               {"topic", "hz", "--help"},
                                                               {"param", "list", "--help"},
                                                               {"param", "get", "--help"}}) {
    const auto r = gpipm_cmd(cmd);
    EXPECT_EQ(r.exit_code, 0) << cmd[0] << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "usage: gpipm")) << r.output;
  }
  const auto r = gpipm_cmd({"frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(contains(r.output, "unknown command 'frobnicate'")) << r.output;
}

// The README's component recipe, built as a package outside this workspace and installed to its own prefix, is
// listed and loads into a container: what a user following the README gets.
TEST(ComponentRecipe, TheReadmesExampleBuildsAsAnOutsidePackageAndLoads) {
  namespace fs = std::filesystem;
  std::ifstream readme_file(workspace_file("README.md"));
  std::stringstream readme_text;
  readme_text << readme_file.rdbuf();
  const std::string readme = readme_text.str();
  const auto block = [&](const std::string& fence, std::size_t from) {
    const std::size_t begin = readme.find("```" + fence + "\n", from);
    if (begin == std::string::npos) return std::string();
    const std::size_t body = begin + fence.size() + 4;
    return readme.substr(body, readme.find("```", body) - body);
  };
  const std::size_t section = readme.find("### A component");
  ASSERT_NE(section, std::string::npos);
  const std::string source = block("cpp", section), cmake = block("cmake", section);
  ASSERT_FALSE(source.empty());
  ASSERT_FALSE(cmake.empty());

  const fs::path dir = fs::temp_directory_path() / ("gpipm_recipe_" + std::to_string(::getpid()));
  fs::create_directories(dir / "src");
  std::ofstream(dir / "src" / "greeter.cpp") << source;
  std::ofstream(dir / "src" / "CMakeLists.txt") << cmake;
  const std::string build = (dir / "build").string(), prefix = (dir / "install").string();
  auto r = run_command({"cmake", "-S", (dir / "src").string(), "-B", build, "-DCMAKE_INSTALL_PREFIX=" + prefix}, 120s);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command({"cmake", "--build", build, "--target", "install", "-j", "2"}, 300s);
  ASSERT_EQ(r.exit_code, 0) << r.output;

  ::setenv("GPIPM_PREFIX_PATH", prefix.c_str(), 1);  // what sourcing its install/setup.bash would give
  r = gpipm_cmd({"component", "types", "my_pkg"});
  EXPECT_TRUE(contains(r.output, "my_pkg::Greeter")) << r.output;
  auto container = start_container("recipe_container");
  ASSERT_TRUE(container);
  r = gpipm_cmd({"component", "load", "/recipe_container", "my_pkg", "my_pkg::Greeter"});
  EXPECT_EQ(r.exit_code, 0) << r.output << container->output();
  EXPECT_TRUE(contains(r.output, "'/greeter'")) << r.output;
  EXPECT_EQ(container->stop(SIGINT, 10s), 0) << container->output();
  ::unsetenv("GPIPM_PREFIX_PATH");
  fs::remove_all(dir);
}
