// gpipm: the command line of the workspace (launch, component, topic, param), shaped like `ros2`. Other packages
// add verbs as executables named gpipm-<verb> in lib/<package>/ (as git does): `gpipm learn ...` runs gpipm-learn,
// and `gpipm learn dataset ...` runs gpipm-learn-dataset when a package installs one.
#include <unistd.h>

#include <gpipm/component_loader.hpp>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>

#include "cli.hpp"

namespace gpipm::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"launch", "run a launch file",
       "usage: gpipm launch FILE [name:=value ...] [--print] [--load-timeout SECONDS] [--duration SECONDS]\n"
       "                    [--host NAME=NETNS ...] [--prefix NAME=COMMAND ...]\n"
       "  Starts the containers and nodes of a *.launch.yaml file, loads the composable nodes, relays output,\n"
       "  and shuts everything down on SIGINT/SIGTERM (or after --duration). --print shows the resolved plan.\n"
       "  An entry with `host: NAME` runs in the network namespace mapped to NAME (--host, or\n"
       "  GPIPM_HOSTS=NAME=NETNS,...), else in the namespace called NAME; localhost and this machine's name run here.\n"
       "  --prefix runs the container or node NAME under COMMAND (\"heaptrack -o out/sim\", \"valgrind\"), in place of\n"
       "  its launch-prefix key.",
       launch_command},
      {"component list", "components loaded in running containers",
       "usage: gpipm component list [CONTAINER] [--timeout SECONDS]\n"
       "  Without CONTAINER, every container found on the network.",
       component_list},
      {"component types", "components installed (the index)",
       "usage: gpipm component types [-v] [--markdown] [PACKAGE ...]\n"
       "  -v: each component's parameters (name, type, default, range, description) from its declaration file\n"
       "  --markdown: the same as tables (docs/parameters.md is this output)", component_types},
      {"component load", "load a component into a running container",
       "usage: gpipm component load CONTAINER PACKAGE PLUGIN [-n NAME] [--namespace NS] [-r FROM:=TO ...]\n"
       "                            [-p NAME:=VALUE ...] [--params-file FILE ...] [--timeout SECONDS]",
       component_load},
      {"component unload", "unload a component by id",
       "usage: gpipm component unload CONTAINER ID [--timeout SECONDS]", component_unload},
      {"topic list", "topics on the network",
       "usage: gpipm topic list [-t] [--timeout SECONDS]\n  -t also prints each topic's type.", topic_list},
      {"topic echo", "print messages of a topic as YAML",
       "usage: gpipm topic echo TOPIC [--count N] [--timeout SECONDS] [--max-array N]", topic_echo},
      {"topic hz", "message rate of a topic",
       "usage: gpipm topic hz TOPIC [--window N] [--duration SECONDS]", topic_hz},
      {"node list", "nodes on the network (gpipm's and ROS 2's, from ros_discovery_info)",
       "usage: gpipm node list [--timeout SECONDS]", node_list},
      {"param list", "parameters of a node",
       "usage: gpipm param list NODE [--prefix P] [--timeout SECONDS]", param_list},
      {"param get", "values of parameters of a node",
       "usage: gpipm param get NODE NAME [NAME ...] [--timeout SECONDS]", param_get},
      {"param set", "set a parameter of a running node (ROS 2 set_parameters)",
       "usage: gpipm param set NODE NAME VALUE [--timeout SECONDS]\n"
       "  VALUE is read as a launch file reads it: 3, 0.5, true, text, [1, 2].",
       param_set},
  };
  return table;
}

// What the verbs of the workspace's other packages do, for the overview; a verb installed by a package not listed
// here is shown by its executable's path.
const std::map<std::string, std::string>& delegated_summaries() {
  static const std::map<std::string, std::string> summaries = {
      {"bag", "record, play, inspect, export and recover MCAP recordings"},
      {"calibrate", "camera intrinsics, stereo and hand-eye calibration"},
      {"learn", "train, predict and evaluate classifiers on descriptor CSV files"},
      {"security", "make and list DDS Security keystores (CA, governance, enclaves)"},
      {"segment", "segment point clouds into the table and objects; learn a codebook"},
      {"sim", "render simulated worlds; make descriptor data sets from simulated views"},
      {"sort", "evaluate sorting policies; report and compare recorded sessions; be the operator"},
  };
  return summaries;
}

// verb -> executable, for every gpipm-<verb> installed by some package (earlier prefixes win).
std::map<std::string, std::string> external_verbs() {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> verbs;
  std::error_code ec;
  for (const auto& prefix : component_search_prefixes()) {
    const fs::path lib = fs::path(prefix) / "lib";
    if (!fs::is_directory(lib, ec)) continue;
    for (const auto& pkg : fs::directory_iterator(lib, ec)) {
      if (!pkg.is_directory(ec)) continue;
      for (const auto& f : fs::directory_iterator(pkg.path(), ec)) {
        const std::string name = f.path().filename().string();
        if (name.rfind("gpipm-", 0) != 0 || ::access(f.path().c_str(), X_OK) != 0) continue;
        verbs.emplace(name.substr(6), f.path().string());
      }
    }
  }
  return verbs;
}

// gpipm-V-S beside an installed gpipm-V: a subcommand of V (`gpipm V S`), not a verb of its own.
bool is_subcommand(const std::string& verb, const std::map<std::string, std::string>& verbs) {
  for (size_t dash = verb.find('-'); dash != std::string::npos; dash = verb.find('-', dash + 1))
    if (verbs.count(verb.substr(0, dash))) return true;
  return false;
}

}  // namespace gpipm::cli

int main(int argc, char** argv) {
  using namespace gpipm::cli;
  std::vector<std::string> words(argv + 1, argv + argc);
  auto print_overview = [] {
    std::cout << "usage: gpipm COMMAND [ARGS]  (gpipm COMMAND --help for details)\n\ncommands:\n";
    for (const auto& c : commands()) std::cout << "  " << c.name << std::string(20 - std::min<size_t>(19, c.name.size()), ' ') << c.summary << "\n";
    const auto verbs = external_verbs();
    for (const auto& [verb, path] : verbs) {
      if (is_subcommand(verb, verbs)) continue;  // `gpipm learn --help` shows `learn dataset`
      const auto known = delegated_summaries().find(verb);
      std::cout << "  " << verb << std::string(20 - std::min<size_t>(19, verb.size()), ' ')
                << (known != delegated_summaries().end() ? known->second : "(" + path + ")") << "\n";
    }
  };
  if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    print_overview();
    return words.empty() ? 2 : 0;
  }
  // Longest matching command name ("component list" before "component").
  const Command* cmd = nullptr;
  size_t used = 0;
  for (const auto& c : commands()) {
    std::vector<std::string> parts;
    size_t start = 0, sp;
    while ((sp = c.name.find(' ', start)) != std::string::npos) {
      parts.push_back(c.name.substr(start, sp - start));
      start = sp + 1;
    }
    parts.push_back(c.name.substr(start));
    if (parts.size() > words.size() || parts.size() <= used) continue;
    if (std::equal(parts.begin(), parts.end(), words.begin())) {
      cmd = &c;
      used = parts.size();
    }
  }
  if (cmd == nullptr) {
    auto verbs = external_verbs();
    // As git: `gpipm V S ...` runs gpipm-V-S when some package installs it, else gpipm-V with S as its argument.
    size_t verb_words = 1;
    auto it = verbs.end();
    if (words.size() > 1) it = verbs.find(words[0] + "-" + words[1]);
    if (it != verbs.end()) verb_words = 2;
    else it = verbs.find(words[0]);
    if (it != verbs.end()) {
      std::vector<char*> args{it->second.data()};
      for (size_t i = verb_words; i < words.size(); ++i) args.push_back(words[i].data());
      args.push_back(nullptr);
      ::execv(it->second.c_str(), args.data());
      std::cerr << "gpipm: cannot run " << it->second << ": " << std::strerror(errno) << "\n";
      return 1;
    }
    std::string group = words[0];
    bool known_group = false;
    for (const auto& c : commands())
      if (c.name.rfind(group + " ", 0) == 0) {
        if (!known_group) std::cerr << "gpipm " << group << ": choose one of:\n";
        known_group = true;
        std::cerr << "  gpipm " << c.name << "  - " << c.summary << "\n";
      }
    if (!known_group) {
      std::cerr << "gpipm: unknown command '" << words[0] << "'\n";
      print_overview();
    }
    return (known_group && words.size() > 1 && (words[1] == "--help" || words[1] == "-h")) ? 0 : 2;
  }
  Args args(std::vector<std::string>(words.begin() + static_cast<long>(used), words.end()));
  if (args.flag("--help") || args.flag("-h")) {
    std::cout << cmd->usage << "\n";
    return 0;
  }
  try {
    return cmd->run(args);
  } catch (const UsageError& e) {
    std::cerr << "gpipm " << cmd->name << ": " << e.what() << "\n" << cmd->usage << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpipm " << cmd->name << ": " << e.what() << "\n";
    return 1;
  }
}
