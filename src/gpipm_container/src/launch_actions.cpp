// One parse function per launch action (arg, let, set_env, node_container, node, include) over the shared
// process parser, and the loading of one file.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "gpipm/names.hpp"
#include "gpipm/parameter_file.hpp"
#include "launch_loader.hpp"

namespace gpipm::launch::parsing {

namespace fs = std::filesystem;

void Loader::arg_action(Scope& scope, const YAML::Node& node, const YAML::Node& key,
                        const std::map<std::string, GivenArg>& given) {
  const std::string context = described("arg", node);
  const Fields fields =
      read_fields(scope, node, key, context, {"name", "default", "description"}, {"name"});
  const Field& name_field = *fields.find("name");
  if (name_field.value.IsNull() || !name_field.value.IsScalar()) {
    fail(scope, name_field, context + ": 'name' must be a string, not " + kind(name_field.value));
  }
  const std::string name = name_field.value.Scalar();
  if (!is_name_token(name)) {
    fail(scope, name_field.value,
         context + ": '" + name + "' is not a valid arg name (letters, digits and '_')");
  }
  auto [previous, inserted] = scope.declared_args.emplace(name, line_of(node));
  if (!inserted) {
    fail(scope, name_field.value,
         context + ": arg '" + name + "' is declared twice (first at line " +
             std::to_string(previous->second) + ")");
  }
  std::string value;
  if (auto it = given.find(name); it != given.end()) {
    value = it->second.value;
  } else if (fields.has("default")) {
    value = string_field(scope, fields, "default", context).value_or("");
  } else {
    fail(scope, node,
         context + ": arg '" + name + "' has no default and no value was given (pass " + name +
             ":=VALUE)");
  }
  scope.variables[name] = value;
  scope.arg_values[name] = value;
}

void Loader::let_action(Scope& scope, const YAML::Node& node, const YAML::Node& key) {
  const std::string context = described("let", node);
  const Fields fields =
      read_fields(scope, node, key, context, {"name", "value"}, {"name", "value"});
  const std::string name = required_string(scope, fields, "name", context);
  if (!is_name_token(name)) {
    fail(scope, fields.find("name")->value,
         context + ": '" + name + "' is not a valid variable name (letters, digits and '_')");
  }
  const std::optional<std::string> value = string_field(scope, fields, "value", context);
  scope.variables[name] = value.value_or("");
}

void Loader::set_env_action(Scope& scope, const YAML::Node& node, const YAML::Node& key) {
  const std::string context = described("set_env", node);
  const Fields fields = read_fields(scope, node, key, context, {"name", "value"}, {"name", "value"});
  const std::string name = required_string(scope, fields, "name", context);
  if (name.empty() || name.find_first_of("= ") != std::string::npos) {
    fail(scope, fields.find("name")->value, context + ": '" + name + "' is not an environment variable name");
  }
  // One environment for the launcher and every process: a later set_env would split the launch into processes
  // that see different DDS configurations, and the launcher could not reach them all.
  if (!plan.containers.empty() || !plan.nodes.empty()) {
    fail(scope, key, context + ": set_env must come before every node_container and node (it sets the environment "
                               "of the launcher and of every process it starts)");
  }
  plan.environment.push_back({name, string_field(scope, fields, "value", context).value_or(""), source_of(scope, key)});
}

namespace {

// The keys of the process a container or a node is; each action adds its own.
const std::vector<std::string> kProcessKeys = {"pkg", "exec", "name", "namespace", "required", "respawn",
                                               "respawn_delay", "respawn_max_retries", "host", "launch-prefix"};

std::vector<std::string> process_keys_and(const std::vector<std::string>& more) {
  std::vector<std::string> keys = kProcessKeys;
  keys.insert(keys.end(), more.begin(), more.end());
  return keys;
}

}  // namespace

void Loader::process_fields(const Scope& scope, const Fields& fields, const YAML::Node& key, const std::string& context,
                            ProcessSpec& p) {
  p.source = source_of(scope, key);
  p.pkg = required_string(scope, fields, "pkg", context);
  p.exec = required_string(scope, fields, "exec", context);
  p.name = node_name(scope, fields, context);
  p.ns = namespace_field(scope, fields, context, "/");
  p.host = string_field(scope, fields, "host", context).value_or("");
  p.prefix = words(scope, fields, "launch-prefix", context);
  p.required = bool_field(scope, fields, "required", context, p.required);
  p.respawn = respawn_policy(scope, fields, context);
}

void Loader::check_container_exec(const Scope& scope, const Fields& fields, const ContainerSpec& c,
                                  const std::string& context) const {
  if (c.pkg != "gpipm_container") return;
  static const std::vector<std::string> kExecutables = {"component_container", "component_container_mt",
                                                        "component_container_isolated"};
  if (std::find(kExecutables.begin(), kExecutables.end(), c.exec) == kExecutables.end()) {
    fail(scope, fields.find("exec")->value,
         context + ": 'exec' value '" + c.exec + "' is not a gpipm_container executable " + "(expected one of " +
             join(kExecutables) + ")");
  }
}

ComposableNodeSpec Loader::composable_node(const Scope& scope, const YAML::Node& item, const YAML::Node& list_key,
                                           const std::string& where, const std::string& container_ns) {
  const Fields entry = read_fields(scope, item, list_key, where,
                                   {"pkg", "plugin", "name", "namespace", "param", "remap", "extra_arg"},
                                   {"pkg", "plugin", "name"});
  ComposableNodeSpec spec;
  spec.source = source_of(scope, item);
  spec.pkg = required_string(scope, entry, "pkg", where);
  spec.plugin = required_string(scope, entry, "plugin", where);
  spec.name = node_name(scope, entry, where);
  spec.ns = namespace_field(scope, entry, where, container_ns);
  spec.params = params(scope, entry, "param", where, true);
  spec.remaps = remaps(scope, entry, where);
  spec.extra_args = params(scope, entry, "extra_arg", where, false);
  register_name(scope, entry, fully_qualified_name(spec.ns, spec.name), spec.source, where);
  return spec;
}

void Loader::container_action(Scope& scope, const YAML::Node& node, const YAML::Node& key) {
  const std::string context = described("node_container", node);
  const Fields fields =
      read_fields(scope, node, key, context, process_keys_and({"composable_node"}), {"pkg", "exec", "name"});
  ContainerSpec container;
  process_fields(scope, fields, key, context, container);
  check_container_exec(scope, fields, container, context);
  register_name(scope, fields, fully_qualified_name(container.ns, container.name), container.source, context);
  const YAML::Node list = sequence_field(scope, fields, "composable_node", context, "composable node maps");
  std::size_t index = 0;
  for (const YAML::Node& item : list) {
    const std::string where = context + ": composable_node[" + std::to_string(index++) + "]";
    container.nodes.push_back(composable_node(scope, item, fields.find("composable_node")->key, where, container.ns));
  }
  plan.containers.push_back(std::move(container));
}

void Loader::node_action(Scope& scope, const YAML::Node& node, const YAML::Node& key) {
  const std::string context = described("node", node);
  const Fields fields =
      read_fields(scope, node, key, context, process_keys_and({"args", "param", "remap"}), {"pkg", "exec", "name"});
  NodeSpec spec;
  process_fields(scope, fields, key, context, spec);
  spec.args = words(scope, fields, "args", context);
  spec.params = params(scope, fields, "param", context, true);
  spec.remaps = remaps(scope, fields, context);
  register_name(scope, fields, fully_qualified_name(spec.ns, spec.name), spec.source, context);
  plan.nodes.push_back(std::move(spec));
}

void Loader::include_action(Scope& scope, const YAML::Node& node, const YAML::Node& key) {
  const std::string context = "include";
  const Fields fields = read_fields(scope, node, key, context, {"file", "arg"}, {"file"});
  const std::string path = resolve_file(scope, *fields.find("file"), context, "launch file");
  if (std::find(include_stack_.begin(), include_stack_.end(), path) != include_stack_.end()) {
    fail(scope, fields.find("file")->value,
         context + ": 'file': include cycle: " + join(include_stack_, " -> ") + " -> " + path);
  }
  std::map<std::string, GivenArg> given;
  const YAML::Node list = sequence_field(scope, fields, "arg", context, "{name: N, value: V} maps");
  std::size_t index = 0;
  for (const YAML::Node& item : list) {
    const std::string where = context + ": arg[" + std::to_string(index++) + "]";
    const Fields entry = read_fields(scope, item, fields.find("arg")->key, where, {"name", "value"},
                                     {"name", "value"});
    const std::string name = required_string(scope, entry, "name", where);
    const std::string value = string_field(scope, entry, "value", where).value_or("");
    const Site site{scope.path, line_of(item), item.Mark().is_null() ? 1 : item.Mark().column + 1};
    if (!given.emplace(name, GivenArg{value, site, "by the include at " + source_of(scope, item)})
             .second) {
      fail(scope, entry.find("name")->value, where + ": arg '" + name + "' is passed twice");
    }
  }
  load(path, path, given, false);
}

// The file's root: a map with the single key 'launch', whose value is the sequence of actions.
Field Loader::read_root(const Scope& scope) const {
  const std::string& display = scope.path;
  std::error_code ec;
  if (std::filesystem::is_directory(display, ec)) throw LaunchError(display, 1, 1, "is a directory, not a launch file");
  std::ifstream in(display, std::ios::binary);
  if (!in) {
    const int error = errno;
    throw LaunchError(display, 1, 1, "cannot open launch file: " + std::string(std::strerror(error)));
  }
  std::ostringstream text;
  text << in.rdbuf();
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw LaunchError(display, e.mark.is_null() ? 1 : e.mark.line + 1, e.mark.is_null() ? 1 : e.mark.column + 1,
                      "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    throw LaunchError(display, 1, 1,
                      "a launch file is a map with the single key 'launch' (a sequence of actions), not " + kind(root));
  }
  const Fields top_fields = read_fields(scope, root, root, "launch file", {"launch"}, {"launch"});
  const Field launch = *top_fields.find("launch");
  if (!launch.value.IsNull() && !launch.value.IsSequence()) {
    fail(scope, launch.value, "'launch' must be a sequence of actions, not " + kind(launch.value));
  }
  return launch;
}

namespace {

const std::vector<std::string> kActions = {"arg", "let", "set_env", "node_container", "node", "include"};

}  // namespace

// One item of 'launch': a map with one key, the action's name.
void Loader::action(Scope& scope, const YAML::Node& item, const YAML::Node& list_key, const std::string& where,
                    const std::map<std::string, GivenArg>& given) {
  if (!item.IsMap() || item.size() != 1) {
    std::vector<std::string> keys;
    if (item.IsMap()) {
      for (auto it = item.begin(); it != item.end(); ++it)
        keys.push_back(it->first.IsScalar() ? "'" + it->first.Scalar() + "'" : "?");
    }
    fail(scope, item.IsNull() ? list_key : item,
         where + ": an action is a map with exactly one key (one of " + join(kActions) + ")" +
             (item.IsMap() ? ", this one has " + std::to_string(item.size()) + ": " + join(keys) +
                                 " (check the indentation)"
                           : ", not " + kind(item)));
  }
  const YAML::Node key = item.begin()->first;
  const YAML::Node body = item.begin()->second;
  const std::string name = key.IsScalar() ? key.Scalar() : std::string();
  if (name == "arg") return arg_action(scope, body, key, given);
  if (name == "let") return let_action(scope, body, key);
  if (name == "set_env") return set_env_action(scope, body, key);
  if (name == "node_container") return container_action(scope, body, key);
  if (name == "node") return node_action(scope, body, key);
  if (name == "include") return include_action(scope, body, key);
  fail(scope, key, where + ": unknown action '" + name + "' (expected one of " + join(kActions) + ")");
}

namespace {

// Every arg given (on the command line or by an include) must be declared by the file.
void check_given_args_declared(const Scope& scope, const std::map<std::string, GivenArg>& given) {
  for (const auto& [name, arg] : given) {
    if (scope.declared_args.count(name) != 0) continue;
    std::vector<std::string> declared;
    for (const auto& [declared_name, line] : scope.declared_args) declared.push_back(declared_name);
    throw LaunchError(arg.site.path, arg.site.line, arg.site.column,
                      "launch argument '" + name + "' given " + arg.origin + " is not declared by " + scope.path +
                          " (declared: " + (declared.empty() ? "none" : join(declared)) + ")");
  }
}

}  // namespace

void Loader::load(const std::string& display, const std::string& absolute,
                  const std::map<std::string, GivenArg>& given, bool top) {
  Scope scope;
  scope.path = display;
  scope.absolute = absolute;
  const Field launch = read_root(scope);
  include_stack_.push_back(absolute);
  std::size_t index = 0;
  for (const YAML::Node& item : launch.value)
    action(scope, item, launch.key, "launch[" + std::to_string(index++) + "]", given);
  include_stack_.pop_back();
  check_given_args_declared(scope, given);
  if (top) plan.args = scope.arg_values;
}

}  // namespace gpipm::launch::parsing
