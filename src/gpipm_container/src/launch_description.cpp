#include "gpipm_container/launch_description.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "gpipm/names.hpp"
#include "gpipm/parameter_file.hpp"
#include "gpipm/parameter_value.hpp"

namespace gpipm::launch {

namespace fs = std::filesystem;

LaunchError::LaunchError(const std::string& path, int line, int column, const std::string& message)
    : std::runtime_error(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                         message),
      path_(path),
      line_(line),
      column_(column),
      message_(message) {}

std::string fully_qualified_name(const std::string& ns, const std::string& name) {
  if (ns.empty() || ns == "/") return "/" + name;
  return ns + "/" + name;
}

namespace {

bool is_name_token(const std::string& token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token[0]))) return false;
  return std::all_of(token.begin(), token.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

bool is_parameter_name(const std::string& name) {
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

std::string join(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string result;
  for (const std::string& item : items) {
    if (!result.empty()) result += separator;
    result += item;
  }
  return result;
}

std::string kind(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a sequence";
  return "a scalar ('" + node.Scalar() + "')";
}

int line_of(const YAML::Node& node) { return node.Mark().is_null() ? 1 : node.Mark().line + 1; }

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

Fields Loader::read_fields(const Scope& scope, const YAML::Node& node, const YAML::Node& fallback,
                           const std::string& context, const std::vector<std::string>& allowed,
                           const std::vector<std::string>& required) const {
  if (!node.IsMap()) {
    fail(scope, node.IsNull() ? fallback : node,
         context + " must be a map with keys " + join(allowed) + ", not " + kind(node));
  }
  Fields fields;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: it-> yields a temporary
    if (!key.IsScalar()) fail(scope, key, context + ": a key must be a string, not " + kind(key));
    const std::string& name = key.Scalar();
    if (fields.has(name)) {
      fail(scope, key,
           context + ": duplicate key '" + name + "' (first at line " +
               std::to_string(line_of(fields.find(name)->key)) + ")");
    }
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      fail(scope, key,
           context + ": unknown key '" + name + "' (expected one of " + join(allowed) + ")");
    }
    fields.add(name, Field{key, it->second});
  }
  for (const std::string& name : required) {
    if (!fields.has(name)) fail(scope, node, context + ": missing required key '" + name + "'");
  }
  return fields;
}

std::string Loader::substituted(const Scope& scope, const YAML::Node& node,
                                const std::string& what) const {
  SubstitutionContext context;
  context.variables = &scope.variables;
  context.current_file = scope.absolute;
  context.resolver = resolver_;
  const std::string& text = node.Scalar();
  try {
    return substitute(text, context);
  } catch (const SubstitutionError& e) {
    // Point at the failing "$(" when the scalar is on one line (plain: no quote before it).
    int offset = 0;
    if (text.find('\n') == std::string::npos) {
      if (node.Tag() == "?") offset = static_cast<int>(e.offset());
      if (node.Tag() == "!") offset = static_cast<int>(e.offset()) + 1;
    }
    fail(scope, node, what + ": " + e.what(), offset);
  }
}

std::optional<std::string> Loader::string_field(const Scope& scope, const Fields& fields,
                                                const std::string& key,
                                                const std::string& context) const {
  const Field* field = fields.find(key);
  if (field == nullptr) return std::nullopt;
  if (field->value.IsNull()) return std::string();
  if (!field->value.IsScalar()) {
    fail(scope, *field, context + ": '" + key + "' must be a string, not " + kind(field->value));
  }
  return substituted(scope, field->value, context + ": '" + key + "'");
}

std::string Loader::required_string(const Scope& scope, const Fields& fields,
                                    const std::string& key, const std::string& context) const {
  const Field* field = fields.find(key);
  if (field != nullptr && field->value.IsNull()) {
    fail(scope, field->key, context + ": '" + key + "' has no value");
  }
  std::optional<std::string> value = string_field(scope, fields, key, context);
  if (value && value->empty()) fail(scope, field->value, context + ": '" + key + "' is empty");
  return value.value_or(std::string());
}

bool Loader::bool_field(const Scope& scope, const Fields& fields, const std::string& key,
                        const std::string& context, bool default_value) const {
  const Field* field = fields.find(key);
  if (field == nullptr) return default_value;
  if (field->value.IsNull()) fail(scope, field->key, context + ": '" + key + "' has no value");
  const std::string text = string_field(scope, fields, key, context).value_or("");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  fail(scope, field->value, context + ": '" + key + "' must be true or false, not '" + text + "'");
}

RespawnPolicy Loader::respawn_policy(const Scope& scope, const Fields& fields, const std::string& context) const {
  RespawnPolicy r;
  r.enabled = bool_field(scope, fields, "respawn", context, false);
  const auto number = [&](const char* key, double lo, double hi) -> std::optional<double> {
    const Field* field = fields.find(key);
    if (field == nullptr) return std::nullopt;
    const std::string text = string_field(scope, fields, key, context).value_or("");
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(v >= lo && v <= hi))
      fail(scope, field->value, context + ": '" + key + "' must be a number in [" + std::to_string(lo).substr(0, 4) +
                                    ", " + std::to_string(hi).substr(0, 6) + "], not '" + text + "'");
    if (!r.enabled) fail(scope, field->key, context + ": '" + key + "' without 'respawn: true'");
    return v;
  };
  if (const auto d = number("respawn_delay", 0.0, 3600.0)) r.delay_s = *d;
  if (const auto m = number("respawn_max_retries", -1.0, 1e6)) {
    if (*m != static_cast<int>(*m)) fail(scope, fields.find("respawn_max_retries")->value,
                                         context + ": 'respawn_max_retries' must be a whole number");
    r.max_retries = static_cast<int>(*m);
  }
  return r;
}

YAML::Node Loader::sequence_field(const Scope& scope, const Fields& fields, const std::string& key,
                                  const std::string& context, const char* expected) const {
  const Field* field = fields.find(key);
  if (field == nullptr || field->value.IsNull()) return YAML::Node(YAML::NodeType::Sequence);
  if (!field->value.IsSequence()) {
    fail(scope, field->value,
         context + ": '" + key + "' must be a sequence of " + expected + ", not " +
             kind(field->value));
  }
  return field->value;
}

// The rules are ROS 2's, from the runtime (gpipm/names.hpp).
std::string Loader::node_name(const Scope& scope, const Fields& fields,
                              const std::string& context) const {
  const std::string name = required_string(scope, fields, "name", context);
  try {
    validate_node_name(name);
  } catch (const InvalidNameError& e) {
    fail(scope, fields.find("name")->value,
         context + ": 'name' value '" + name + "' is not a valid node name (" + e.reason() + ")");
  }
  return name;
}

// Relative (or empty) is taken from `base`; one trailing '/' is allowed.
std::string Loader::namespace_field(const Scope& scope, const Fields& fields,
                                    const std::string& context, const std::string& base) const {
  const std::string ns = string_field(scope, fields, "namespace", context).value_or("");
  const bool absolute = !ns.empty() && ns.front() == '/';
  std::string body = absolute ? ns.substr(1) : ns;
  if (body.empty()) return absolute || base.empty() ? "/" : base;
  if (body.back() == '/') body.pop_back();
  const std::string result = (absolute || base == "/" ? std::string() : base) + "/" + body;
  try {
    if (body.empty()) throw InvalidNameError("namespace", ns, "empty token", 1);
    validate_namespace(result);
  } catch (const InvalidNameError& e) {
    fail(scope, fields.find("namespace")->value,
         context + ": 'namespace' value '" + ns + "' is not a valid namespace (" + e.reason() + ")");
  }
  return result;
}

std::string Loader::resolve_file(const Scope& scope, const Field& field, const std::string& context,
                                 const char* what) const {
  const std::string key = field.key.Scalar();
  if (field.value.IsNull()) fail(scope, field.key, context + ": '" + key + "' has no value");
  if (!field.value.IsScalar()) {
    fail(scope, field.value, context + ": '" + key + "' must be a path, not " + kind(field.value));
  }
  const std::string text = substituted(scope, field.value, context + ": '" + key + "'");
  if (text.empty()) fail(scope, field.value, context + ": '" + key + "' is empty");
  std::error_code error;
  const fs::path relative(text);
  std::vector<fs::path> candidates;
  if (relative.is_absolute()) {
    candidates.push_back(relative);
  } else {
    for (fs::path dir = fs::path(scope.absolute).parent_path();; dir = dir.parent_path()) {
      candidates.push_back(dir / relative);
      if (dir == dir.parent_path()) break;
    }
    candidates.push_back(fs::current_path(error) / relative);
  }
  for (const fs::path& candidate : candidates) {
    if (fs::is_regular_file(candidate, error)) {
      return fs::absolute(candidate, error).lexically_normal().string();
    }
  }
  const std::string looked =
      relative.is_absolute() ? std::string()
                             : " (looked in " + fs::path(scope.absolute).parent_path().string() +
                                   " and its parent directories, then in the current directory " +
                                   fs::current_path(error).string() + ")";
  fail(scope, field.value,
       context + ": '" + key + "': " + what + " '" + text + "' not found" + looked);
}

ParameterValue Loader::typed_scalar(const Scope& scope, const YAML::Node& node,
                                    const std::string& what) const {
  const std::string& tag = node.Tag();
  try {
    // A quoted literal ("30") stays a string: the quotes say so. A quoted substitution ("$(var rate)") is typed
    // by what it expands to, as ROS 2 does: quoting it is YAML hygiene, not a type request ("'$(var x)'" keeps a
    // string).
    if (tag == "!") {
      if (node.Scalar().find("$(") == std::string::npos) return ParameterValue(node.Scalar());
      const std::string text = substituted(scope, node, what);
      if (text.empty()) return ParameterValue(std::string());
      return parse_parameter_value(text);
    }
    if (tag != "?") {
      if (node.Scalar().find("$(") != std::string::npos) {
        fail(scope, node, what + ": substitutions are not supported in values with a YAML tag");
      }
      return parameter_value_from_yaml(node);
    }
    if (node.Scalar().find("$(") == std::string::npos) return parameter_value_from_yaml(node);
    const std::string text = substituted(scope, node, what);
    if (text.empty()) return ParameterValue(std::string());
    return parse_parameter_value(text);
  } catch (const ParameterYamlError& e) {
    fail(scope, node, what + ": " + e.what());
  }
}

ParameterValue Loader::typed_value(const Scope& scope, const Field& field,
                                   const std::string& what) const {
  const YAML::Node& node = field.value;
  if (node.IsNull()) fail(scope, field.key, what + ": 'value' has no value");
  if (node.IsMap()) fail(scope, node, what + ": 'value' must be a scalar or a sequence, not a map");
  if (node.IsScalar()) return typed_scalar(scope, node, what);
  // A sequence: substitute each element, then type the whole as one YAML array.
  YAML::Node elements(YAML::NodeType::Sequence);
  std::size_t index = 0;
  for (const YAML::Node& element : node) {
    const std::string where = what + ": value[" + std::to_string(index++) + "]";
    if (!element.IsScalar()) {
      fail(scope, element, where + " must be a scalar, not " + kind(element));
    }
    YAML::Node copy(element.Tag() == "?" || element.Tag() == "!"
                        ? substituted(scope, element, where)
                        : element.Scalar());
    copy.SetTag(element.Tag());
    elements.push_back(copy);
  }
  try {
    return parameter_value_from_yaml(elements);
  } catch (const ParameterYamlError& e) {
    fail(scope, node, what + ": " + e.what());
  }
}

std::vector<ParamEntry> Loader::params(const Scope& scope, const Fields& fields,
                                       const std::string& key, const std::string& context,
                                       bool files_allowed) const {
  const YAML::Node list = sequence_field(
      scope, fields, key, context,
      files_allowed ? "{from: FILE} or {name: N, value: V} maps" : "{name: N, value: V} maps");
  std::vector<ParamEntry> result;
  std::size_t index = 0;
  for (const YAML::Node& item : list) {
    const std::string where = context + ": " + key + "[" + std::to_string(index++) + "]";
    const Fields entry = files_allowed ? read_fields(scope, item, fields.find(key)->key, where,
                                                     {"from", "name", "value"}, {})
                                       : read_fields(scope, item, fields.find(key)->key, where,
                                                     {"name", "value"}, {"name", "value"});
    ParamEntry param;
    param.source = source_of(scope, item);
    if (const Field* from = entry.find("from")) {
      for (const char* other : {"name", "value"}) {
        if (const Field* conflicting = entry.find(other)) {
          fail(scope, conflicting->key,
               where + ": '" + other +
                   "' cannot be combined with 'from' (one entry is a file or a "
                   "name/value pair)");
        }
      }
      param.file = resolve_file(scope, *from, where, "parameter file");
      try {
        validate_parameter_file(param.file);
      } catch (const ParameterFileError& e) {
        fail(scope, from->value, where + ": 'from': invalid parameter file: " + e.what());
      }
      result.push_back(std::move(param));
      continue;
    }
    for (const char* needed : {"name", "value"}) {
      if (!entry.has(needed)) {
        fail(scope, item, where + ": missing required key '" + needed + "' (or use 'from: FILE')");
      }
    }
    param.name = required_string(scope, entry, "name", where);
    if (!is_parameter_name(param.name)) {
      fail(scope, entry.find("name")->value,
           where + ": 'name' value '" + param.name +
               "' is not a valid parameter name (segments of letters, digits and '_' separated by "
               "'.')");
    }
    param.value_text =
        typed_value(scope, *entry.find("value"), where + " '" + param.name + "'").to_string();
    result.push_back(std::move(param));
  }
  return result;
}

std::vector<Remap> Loader::remaps(const Scope& scope, const Fields& fields,
                                  const std::string& context) const {
  const YAML::Node list = sequence_field(scope, fields, "remap", context, "{from: A, to: B} maps");
  std::vector<Remap> result;
  std::size_t index = 0;
  for (const YAML::Node& item : list) {
    const std::string where = context + ": remap[" + std::to_string(index++) + "]";
    const Fields entry =
        read_fields(scope, item, fields.find("remap")->key, where, {"from", "to"}, {"from", "to"});
    result.push_back(
        {required_string(scope, entry, "from", where), required_string(scope, entry, "to", where)});
  }
  return result;
}

std::vector<std::string> Loader::words(const Scope& scope, const Fields& fields, const std::string& key,
                                       const std::string& context) const {
  const Field* field = fields.find(key);
  if (field == nullptr || field->value.IsNull()) return {};
  std::vector<std::string> result;
  if (field->value.IsSequence()) {
    std::size_t index = 0;
    for (const YAML::Node& item : field->value) {
      const std::string where = context + ": " + key + "[" + std::to_string(index++) + "]";
      if (!item.IsScalar()) fail(scope, item, where + " must be a string, not " + kind(item));
      result.push_back(substituted(scope, item, where));
    }
    return result;
  }
  if (!field->value.IsScalar()) {
    fail(scope, field->value,
         context + ": '" + key + "' must be a string or a sequence of strings, not " + kind(field->value));
  }
  const std::string text = substituted(scope, field->value, context + ": '" + key + "'");
  try {
    return split_words(text);
  } catch (const std::invalid_argument& e) {
    fail(scope, field->value, context + ": '" + key + "' " + e.what());
  }
}

void Loader::register_name(const Scope& scope, const Fields& fields, const std::string& fqn,
                           const std::string& source, const std::string& what) {
  auto [it, inserted] = names_.emplace(fqn, source);
  if (!inserted) {
    fail(scope, fields.find("name")->value,
         what + ": duplicate node name " + fqn + " (first defined at " + it->second + ")");
  }
}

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

// The keys of the process a container or a node is; each action adds its own.
const std::vector<std::string> kProcessKeys = {"pkg", "exec", "name", "namespace", "required", "respawn",
                                               "respawn_delay", "respawn_max_retries", "host", "launch-prefix"};

std::vector<std::string> process_keys_and(const std::vector<std::string>& more) {
  std::vector<std::string> keys = kProcessKeys;
  keys.insert(keys.end(), more.begin(), more.end());
  return keys;
}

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

const std::vector<std::string> kActions = {"arg", "let", "set_env", "node_container", "node", "include"};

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

}  // namespace

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> result;
  std::string current;
  bool in_word = false;
  char quote = 0;
  for (char c : text) {
    if (quote != 0) {
      if (c == quote) {
        quote = 0;
      } else {
        current += c;
      }
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      if (in_word) result.push_back(current);
      current.clear();
      in_word = false;
    } else {
      current += c;
      in_word = true;
    }
  }
  if (quote != 0) throw std::invalid_argument("has an unterminated " + std::string(1, quote) + " quote: " + text);
  if (in_word) result.push_back(current);
  return result;
}

LaunchPlan load_launch_file(const std::string& path,
                            const std::map<std::string, std::string>& cli_args,
                            const PathResolver& resolver) {
  Loader loader(resolver);
  loader.plan.file = path;
  std::map<std::string, GivenArg> given;
  for (const auto& [name, value] : cli_args) {
    given.emplace(name, GivenArg{value, Site{path, 1, 1}, "on the command line"});
  }
  std::error_code error;
  const std::string absolute = fs::absolute(path, error).lexically_normal().string();
  loader.load(path, absolute, given, true);
  return std::move(loader.plan);
}

std::map<std::string, std::string> parse_launch_arguments(
    const std::vector<std::string>& arguments) {
  std::map<std::string, std::string> result;
  for (const std::string& argument : arguments) {
    const std::size_t pos = argument.find(":=");
    if (pos == std::string::npos) {
      throw std::invalid_argument("launch argument '" + argument + "': expected name:=value");
    }
    const std::string name = argument.substr(0, pos);
    if (!is_name_token(name)) {
      throw std::invalid_argument("launch argument '" + argument + "': '" + name +
                                  "' is not a valid arg name (letters, digits and '_')");
    }
    if (!result.emplace(name, argument.substr(pos + 2)).second) {
      throw std::invalid_argument("launch argument '" + name + "' is given twice");
    }
  }
  return result;
}

}  // namespace gpipm::launch
