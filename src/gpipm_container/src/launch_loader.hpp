#pragma once
// The launch file parser's insides, shared by its files: the YAML field readers (launch_fields.cpp), one parse
// function per action (launch_actions.cpp), and the entry points (launch_description.cpp). Not installed.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gpipm/parameter_value.hpp"
#include "gpipm_container/launch_description.hpp"

namespace gpipm::launch::parsing {

inline bool is_name_token(const std::string& token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token[0]))) return false;
  return std::all_of(token.begin(), token.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

inline bool is_parameter_name(const std::string& name) {
  if (name.empty() || name.front() == '.' || name.back() == '.') return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] == '.') {
      if (name[i + 1] == '.') return false;
    } else if (!(std::isalnum(static_cast<unsigned char>(name[i])) || name[i] == '_')) {
      return false;
    }
  }
  return true;
}

inline std::string join(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string result;
  for (const std::string& item : items) {
    if (!result.empty()) result += separator;
    result += item;
  }
  return result;
}

inline std::string kind(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a sequence";
  return "a scalar ('" + node.Scalar() + "')";
}

inline int line_of(const YAML::Node& node) { return node.Mark().is_null() ? 1 : node.Mark().line + 1; }

struct Site {
  std::string path;
  int line = 1;
  int column = 1;
};

struct Field {
  YAML::Node key;
  YAML::Node value;
};

class Fields {
 public:
  void add(const std::string& name, Field field) { fields_.emplace(name, std::move(field)); }
  const Field* find(const std::string& name) const {
    auto it = fields_.find(name);
    return it == fields_.end() ? nullptr : &it->second;
  }
  bool has(const std::string& name) const { return find(name) != nullptr; }

 private:
  std::map<std::string, Field> fields_;
};

// A value for a file's arg, from the command line or an include.
struct GivenArg {
  std::string value;
  Site site;           // where to report "not declared"
  std::string origin;  // "on the command line", "by the include at x.launch.yaml:4"
};

struct Scope {
  std::string path;      // as shown in messages and sources
  std::string absolute;  // for $(dirname) and relative paths
  std::map<std::string, std::string> variables;
  std::map<std::string, int> declared_args;  // name -> line
  std::map<std::string, std::string> arg_values;
};

class Loader {
 public:
  explicit Loader(PathResolver resolver) : resolver_(std::move(resolver)) {}

  void load(const std::string& display, const std::string& absolute,
            const std::map<std::string, GivenArg>& given, bool top);

  LaunchPlan plan;

 private:
  // --- errors -------------------------------------------------------------------------------
  [[noreturn]] static void fail(const Scope& scope, const YAML::Node& node,
                                const std::string& message, int column_offset = 0) {
    if (node.Mark().is_null()) throw LaunchError(scope.path, 1, 1, message);
    throw LaunchError(scope.path, node.Mark().line + 1, node.Mark().column + 1 + column_offset,
                      message);
  }
  // For a null value, whose mark points past it, report at its key.
  [[noreturn]] static void fail(const Scope& scope, const Field& field,
                                const std::string& message) {
    fail(scope, field.value.IsNull() ? field.key : field.value, message);
  }

  // --- YAML shape ---------------------------------------------------------------------------
  Fields read_fields(const Scope& scope, const YAML::Node& node, const YAML::Node& fallback,
                     const std::string& context, const std::vector<std::string>& allowed,
                     const std::vector<std::string>& required) const;
  std::string substituted(const Scope& scope, const YAML::Node& node,
                          const std::string& what) const;
  std::optional<std::string> string_field(const Scope& scope, const Fields& fields,
                                          const std::string& key, const std::string& context) const;
  std::string required_string(const Scope& scope, const Fields& fields, const std::string& key,
                              const std::string& context) const;
  RespawnPolicy respawn_policy(const Scope& scope, const Fields& fields, const std::string& context) const;
  bool bool_field(const Scope& scope, const Fields& fields, const std::string& key,
                  const std::string& context, bool default_value) const;
  YAML::Node sequence_field(const Scope& scope, const Fields& fields, const std::string& key,
                            const std::string& context, const char* expected) const;

  // --- pieces -------------------------------------------------------------------------------
  std::string node_name(const Scope& scope, const Fields& fields, const std::string& context) const;
  std::string namespace_field(const Scope& scope, const Fields& fields, const std::string& context,
                              const std::string& base) const;
  std::string resolve_file(const Scope& scope, const Field& field, const std::string& context,
                           const char* what) const;
  ParameterValue typed_value(const Scope& scope, const Field& field, const std::string& what) const;
  ParameterValue typed_scalar(const Scope& scope, const YAML::Node& node,
                              const std::string& what) const;
  std::vector<ParamEntry> params(const Scope& scope, const Fields& fields, const std::string& key,
                                 const std::string& context, bool files_allowed) const;
  std::vector<Remap> remaps(const Scope& scope, const Fields& fields,
                            const std::string& context) const;
  // A string split like a shell does, or a sequence of strings.
  std::vector<std::string> words(const Scope& scope, const Fields& fields, const std::string& key,
                                 const std::string& context) const;
  void register_name(const Scope& scope, const Fields& fields, const std::string& fqn,
                     const std::string& source, const std::string& what);
  std::string source_of(const Scope& scope, const YAML::Node& node) const {
    return scope.path + ":" + std::to_string(line_of(node));
  }
  static std::string described(const char* action, const YAML::Node& node) {
    if (node.IsMap()) {
      const YAML::Node name = node["name"];
      if (name && name.IsScalar()) return std::string(action) + " '" + name.Scalar() + "'";
    }
    return action;
  }

  // --- actions ------------------------------------------------------------------------------
  void arg_action(Scope& scope, const YAML::Node& node, const YAML::Node& key,
                  const std::map<std::string, GivenArg>& given);
  void let_action(Scope& scope, const YAML::Node& node, const YAML::Node& key);
  void set_env_action(Scope& scope, const YAML::Node& node, const YAML::Node& key);
  void process_fields(const Scope& scope, const Fields& fields, const YAML::Node& key, const std::string& context,
                      ProcessSpec& p);
  void check_container_exec(const Scope& scope, const Fields& fields, const ContainerSpec& c,
                            const std::string& context) const;
  ComposableNodeSpec composable_node(const Scope& scope, const YAML::Node& item, const YAML::Node& list_key,
                                     const std::string& where, const std::string& container_ns);
  void container_action(Scope& scope, const YAML::Node& node, const YAML::Node& key);
  void node_action(Scope& scope, const YAML::Node& node, const YAML::Node& key);
  void include_action(Scope& scope, const YAML::Node& node, const YAML::Node& key);
  Field read_root(const Scope& scope) const;
  void action(Scope& scope, const YAML::Node& item, const YAML::Node& list_key, const std::string& where,
              const std::map<std::string, GivenArg>& given);

  PathResolver resolver_;
  std::vector<std::string> include_stack_;    // absolute paths being loaded
  std::map<std::string, std::string> names_;  // fully qualified name -> where defined
};

}  // namespace gpipm::launch::parsing
