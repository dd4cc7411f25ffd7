#include "gpipm_container/launch_plan_check.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <gpipm/component_loader.hpp>
#include <gpipm/component_parameters.hpp>
#include <gpipm/names.hpp>
#include <gpipm/parameter_file.hpp>
#include <gpipm/suggestion.hpp>

#include "gpipm_container/child_process.hpp"

namespace gpipm::launch {

namespace {

namespace fs = std::filesystem;

std::string numbered(const std::vector<std::string>& problems) {
  std::string text;
  for (const std::string& p : problems) text += "\n  " + p;
  return text;
}

// A node of the plan as parameter files see it: its name, and what it declares when that is known.
struct ParameterUser {
  std::string fqn;
  std::optional<ComponentParameters> declared;  // nullopt: a standalone executable, or no declaration file
};

class PlanChecker {
 public:
  PlanChecker(const LaunchPlan& plan, const PrefixOverrides& prefixes) : plan_(plan), prefixes_(prefixes) {}

  const std::vector<std::string>& warnings() const { return warnings_; }

  std::vector<std::string> run() {
    for (const ContainerSpec& c : plan_.containers) {
      executable(c.source, "container '" + c.name + "'", c.pkg, c.exec);
      prefix(c.source, c.name, c.prefix);
      for (const ComposableNodeSpec& n : c.nodes) composable_node(n);
    }
    for (const NodeSpec& n : plan_.nodes) {
      executable(n.source, "node '" + n.name + "'", n.pkg, n.exec);
      prefix(n.source, n.name, n.prefix);
      remaps(n.source, n.remaps);
      for (const ParamEntry& p : n.params)
        if (!p.file.empty() && !n.name.empty()) file_users_[p.file].push_back({fully_qualified_name(n.ns, n.name), {}});
    }
    command_line_prefixes();
    parameter_file_entries();
    return problems_;
  }

 private:
  void executable(const std::string& source, const std::string& what, const std::string& pkg, const std::string& exec) {
    try {
      (void)find_executable(pkg, exec);
    } catch (const std::exception& e) {
      problems_.push_back(source + ": " + what + ": " + e.what());
    }
  }

  void prefix(const std::string& source, const std::string& name, const std::vector<std::string>& from_file) {
    const auto given = prefixes_.find(name);
    const std::vector<std::string>& words = given != prefixes_.end() ? given->second : from_file;
    if (words.empty()) return;
    if (!on_path(words.front()))
      problems_.push_back((given != prefixes_.end() ? "--prefix " + name : source + ": launch-prefix of '" + name + "'") +
                          ": '" + words.front() + "' is not an executable on PATH");
  }

  void command_line_prefixes() {
    for (const auto& [name, words] : prefixes_) {
      const bool known = std::any_of(plan_.containers.begin(), plan_.containers.end(),
                                     [&](const ContainerSpec& c) { return c.name == name; }) ||
                         std::any_of(plan_.nodes.begin(), plan_.nodes.end(),
                                     [&](const NodeSpec& n) { return n.name == name; });
      if (known) continue;
      std::vector<std::string> names;
      for (const ContainerSpec& c : plan_.containers) names.push_back(c.name);
      for (const NodeSpec& n : plan_.nodes) names.push_back(n.name);
      const std::string hint = did_you_mean(name, names);
      problems_.push_back("--prefix " + name + "=...: " + plan_.file + " has no container or node named '" + name +
                          "'" + (hint.empty() ? "" : "; " + hint));
    }
  }

  static bool on_path(const std::string& command) {
    if (command.find('/') != std::string::npos) return ::access(command.c_str(), X_OK) == 0;
    const char* path = std::getenv("PATH");
    std::string dirs = path != nullptr ? path : "";
    std::size_t begin = 0;
    while (begin <= dirs.size()) {
      const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
      const fs::path candidate = fs::path(dirs.substr(begin, end - begin)) / command;
      if (end > begin && ::access(candidate.c_str(), X_OK) == 0) return true;
      begin = end + 1;
    }
    return false;
  }

  void remaps(const std::string& source, const std::vector<Remap>& rules) {
    for (const Remap& r : rules) {
      for (const std::string& name : {r.from, r.to}) {
        try {
          validate_topic_name(name);
        } catch (const std::exception& e) {
          problems_.push_back(source + ": remap '" + r.from + "' -> '" + r.to + "': " + e.what());
        }
      }
    }
  }

  void composable_node(const ComposableNodeSpec& n) {
    remaps(n.source, n.remaps);
    std::optional<ComponentParameters> declared;
    try {
      declared = find_component_parameters(find_component(n.pkg, n.plugin));
    } catch (const std::exception& e) {
      problems_.push_back(n.source + ": " + e.what());
      return;
    }
    const std::string name = !n.name.empty() ? n.name : declared ? declared->node_name : std::string();
    if (name.empty()) return;
    const std::string fqn = fully_qualified_name(n.ns, name);
    std::vector<ParameterOverride> overrides;
    for (const ParamEntry& p : n.params) {
      try {
        if (!p.file.empty()) {
          file_users_[p.file].push_back({fqn, declared});
          const auto from_file = load_parameter_file(p.file, fqn);
          overrides.insert(overrides.end(), from_file.begin(), from_file.end());
        } else {
          overrides.push_back({p.name, parse_parameter_value(p.value_text), p.source, false});
        }
      } catch (const std::exception& e) {
        problems_.push_back(p.source + ": " + e.what());
      }
    }
    if (!declared) return;
    for (std::string& problem : check_overrides(*declared, fqn, overrides)) problems_.push_back(std::move(problem));
  }

  // Entries that reach no node, and keys under a wildcard entry that none of the nodes it reaches declares
  // (those under an entry naming its node are checked node by node above).
  void parameter_file_entries() {
    for (const auto& [file, users] : file_users_) {
      std::vector<ParameterFileEntry> entries;
      try {
        entries = read_parameter_file(file);
      } catch (const std::exception&) {
        continue;  // reported where the file is used
      }
      for (const ParameterFileEntry& entry : entries) {
        std::vector<const ParameterUser*> reached;
        for (const ParameterUser& u : users)
          if (node_pattern_matches(entry.pattern, u.fqn)) reached.push_back(&u);
        if (reached.empty()) {
          unreached_entry(file, entry, users);
          continue;
        }
        if (entry.names_its_node) continue;
        wildcard_keys(entry, reached);
      }
    }
  }

  // A file shared by several launches may address nodes this one lacks; a name one typo away from a node the
  // file is given to is a mistake, anything else is worth a warning only.
  void unreached_entry(const std::string& file, const ParameterFileEntry& entry,
                       const std::vector<ParameterUser>& users) {
    std::string names;
    std::vector<std::string> base_names;
    for (const ParameterUser& u : users) {
      names += (names.empty() ? "" : ", ") + u.fqn;
      base_names.push_back(u.fqn.substr(u.fqn.rfind('/') + 1));
    }
    const std::string where = file + ":" + std::to_string(entry.line) + ": entry '" + entry.pattern + "'";
    const std::string last = entry.pattern.substr(entry.pattern.rfind('/') + 1);
    const std::string hint = entry.names_its_node ? did_you_mean(last, base_names) : std::string();
    if (!hint.empty()) {
      problems_.push_back(where + " matches none of the nodes this launch gives the file to (" + names + "); " + hint);
    } else {
      warnings_.push_back(where + " matches none of the nodes this launch gives the file to (" + names +
                          "); its parameters are not used here");
    }
  }

  void wildcard_keys(const ParameterFileEntry& entry,
                     const std::vector<const ParameterUser*>& reached) {
    const bool all_known = std::all_of(reached.begin(), reached.end(),
                                       [](const ParameterUser* u) { return u->declared.has_value(); });
    if (!all_known) return;  // a node whose parameters are not declared may take any of them
    for (const ParameterOverride& o : entry.parameters) {
      std::vector<std::string> candidates;
      bool declared = false;
      for (const ParameterUser* u : reached) {
        declared = declared || u->declared->find(o.name) != nullptr;
        const auto names = u->declared->names();
        candidates.insert(candidates.end(), names.begin(), names.end());
      }
      if (declared) continue;
      std::string nodes;
      for (const ParameterUser* u : reached) nodes += (nodes.empty() ? "" : ", ") + u->fqn;
      const std::string hint = did_you_mean(o.name, candidates);
      problems_.push_back(o.source + ": parameter '" + o.name + "' under '" + entry.pattern +
                          "' is declared by none of the nodes it reaches (" + nodes + ")" +
                          (hint.empty() ? "" : "; " + hint));
    }
  }

  const LaunchPlan& plan_;
  const PrefixOverrides& prefixes_;
  std::vector<std::string> problems_;
  std::vector<std::string> warnings_;
  std::map<std::string, std::vector<ParameterUser>> file_users_;
};

}  // namespace

LaunchPlanError::LaunchPlanError(const std::string& plan_file, std::vector<std::string> problems)
    : std::runtime_error(plan_file + ": the launch cannot start (" + std::to_string(problems.size()) +
                         (problems.size() == 1 ? " problem" : " problems") + "):" + numbered(problems)),
      problems_(std::move(problems)) {}

PlanCheck check_launch_plan(const LaunchPlan& plan, const PrefixOverrides& prefixes) {
  PlanChecker checker(plan, prefixes);
  PlanCheck result;
  result.problems = checker.run();
  result.warnings = checker.warnings();
  return result;
}

std::vector<std::string> require_valid_launch_plan(const LaunchPlan& plan, const PrefixOverrides& prefixes) {
  PlanCheck result = check_launch_plan(plan, prefixes);
  if (!result.problems.empty()) throw LaunchPlanError(plan.file, std::move(result.problems));
  return result.warnings;
}

}  // namespace gpipm::launch
