// The YAML field readers of the launch parser: typed values, names, namespaces, files, params and remaps, each
// failing with the file, line and key.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "gpipm/names.hpp"
#include "gpipm/parameter_file.hpp"
#include "launch_loader.hpp"

namespace gpipm::launch::parsing {

namespace fs = std::filesystem;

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
      fail(scope, field->value, fmt::format("{}: '{}' must be a number in [{}, {}], not '{}'", context, key, lo, hi, text));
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

}  // namespace gpipm::launch::parsing
