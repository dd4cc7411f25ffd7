#include "gpipm/component_parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <algorithm>
#include <map>
#include <sstream>

#include "gpipm/suggestion.hpp"

namespace gpipm {

namespace fs = std::filesystem;

namespace {

const std::map<std::string, ParameterType>& type_names() {
  static const std::map<std::string, ParameterType> names = {
      {"any", ParameterType::NotSet},          {"bool", ParameterType::Bool},
      {"integer", ParameterType::Integer},     {"double", ParameterType::Double},
      {"string", ParameterType::String},       {"byte_array", ParameterType::ByteArray},
      {"bool_array", ParameterType::BoolArray}, {"integer_array", ParameterType::IntegerArray},
      {"double_array", ParameterType::DoubleArray}, {"string_array", ParameterType::StringArray}};
  return names;
}

std::string type_name(ParameterType type) {
  for (const auto& [name, t] : type_names())
    if (t == type) return name;
  return "any";
}

class DeclarationFileReader {
 public:
  explicit DeclarationFileReader(std::string path) : path_(std::move(path)) {}

  ComponentParameters read() {
    YAML::Node root;
    try {
      root = YAML::LoadFile(path_);
    } catch (const YAML::BadFile&) {
      fail(0, "cannot read the component's parameter declarations");
    } catch (const YAML::Exception& e) {
      fail(e.mark.is_null() ? 0 : e.mark.line + 1, "YAML syntax error: " + e.msg);
    }
    if (!root.IsMap()) fail(1, "expected a map with keys class, node_name, parameters");
    ComponentParameters out;
    out.file = path_;
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string key = key_of(it->first);
      if (key == "class") {
        out.class_name = scalar(it->second, key);
      } else if (key == "node_name") {
        out.node_name = scalar(it->second, key);
      } else if (key == "parameters") {
        if (!it->second.IsMap() && !it->second.IsNull()) fail(line(it->second), "'parameters' must be a map");
        for (auto p = it->second.begin(); p != it->second.end(); ++p)
          out.parameters.push_back(parameter(key_of(p->first), p->second));
      } else {
        fail(line(it->first), "unknown key '" + key + "' (expected class, node_name, parameters)");
      }
    }
    return out;
  }

 private:
  DeclaredParameter parameter(const std::string& name, const YAML::Node& node) {
    DeclaredParameter p;
    p.name = name;
    p.line = line(node);
    if (!node.IsMap()) fail(p.line, "parameter '" + name + "' must be a map {type, default, description}");
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = key_of(it->first);
      const YAML::Node value = it->second;
      try {
        if (key == "type") {
          const auto t = type_names().find(scalar(value, key));
          if (t == type_names().end()) fail(line(value), "parameter '" + name + "': unknown type '" + value.Scalar() + "'");
          p.type = t->second;
        } else if (key == "default") {
          p.default_value = parameter_value_from_yaml(value);
        } else if (key == "description") {
          p.description = scalar(value, key);
        } else if (key == "read_only") {
          p.read_only = value.as<bool>();
        } else if (key == "min") {
          p.min = value.as<double>();
        } else if (key == "max") {
          p.max = value.as<double>();
        } else {
          fail(line(it->first), "parameter '" + name + "': unknown key '" + key +
                                    "' (expected type, default, description, read_only, min, max)");
        }
      } catch (const YAML::Exception& e) {
        fail(line(value), "parameter '" + name + "': '" + key + "': " + e.msg);
      } catch (const ParameterError& e) {
        fail(line(value), "parameter '" + name + "': '" + key + "': " + e.what());
      }
    }
    if (node["type"].IsDefined()) {
      if (p.default_value.is_set() && !ParameterStore::coerce(p.default_value, p.type))
        fail(p.line, "parameter '" + name + "': the default is " + with_article(p.default_value.type()) +
                         ", the type " + to_string(p.type));
    } else {
      p.type = p.default_value.type();
    }
    return p;
  }

  std::string scalar(const YAML::Node& node, const std::string& key) {
    if (node.IsNull()) return "";
    if (!node.IsScalar()) fail(line(node), "'" + key + "' must be a string");
    return node.Scalar();
  }
  // YAML allows maps and lists as keys ("? a: b"); as<std::string> would throw yaml-cpp's conversion error.
  std::string key_of(const YAML::Node& key) {
    if (!key.IsScalar()) fail(line(key), "a key must be a plain name, not a map or a list");
    return key.Scalar();
  }
  static int line(const YAML::Node& node) { return node.Mark().is_null() ? 0 : node.Mark().line + 1; }
  [[noreturn]] void fail(int line, const std::string& message) {
    throw ComponentError(path_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message);
  }

  std::string path_;
};

std::string out_of_range(const DeclaredParameter& d, double x) {
  std::ostringstream text;
  if (d.min && x < *d.min) text << "is " << x << ", below the minimum " << *d.min;
  if (d.max && x > *d.max) text << "is " << x << ", above the maximum " << *d.max;
  return text.str();
}

std::string range_problem(const DeclaredParameter& d, const ParameterValue& value) {
  if (!d.min && !d.max) return "";
  switch (value.type()) {
    case ParameterType::Integer: return out_of_range(d, static_cast<double>(value.get<std::int64_t>()));
    case ParameterType::Double: return out_of_range(d, value.get<double>());
    case ParameterType::IntegerArray:
    case ParameterType::DoubleArray:
      for (double x : value.get<std::vector<double>>())
        if (const std::string why = out_of_range(d, x); !why.empty()) return "has an element that " + why;
      return "";
    default: return "";
  }
}

// A double that came from a float (0.019999999552965164) as the float was written (0.02).
std::string shown(const ParameterValue& value) {
  if (value.type() != ParameterType::Double) return value.to_string();
  const double x = value.get<double>();
  if (static_cast<double>(static_cast<float>(x)) != x) return value.to_string();
  std::ostringstream text;
  text.precision(7);
  text << x;
  const std::string s = text.str();
  return s.find_first_of(".eEn") == std::string::npos ? s + ".0" : s;  // stays a double when read back
}

}  // namespace

const DeclaredParameter* ComponentParameters::find(const std::string& name) const {
  for (const DeclaredParameter& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> ComponentParameters::names() const {
  std::vector<std::string> out;
  for (const DeclaredParameter& p : parameters) out.push_back(p.name);
  return out;
}

ComponentParameters load_component_parameters(const std::string& path) {
  return DeclarationFileReader(path).read();
}

std::optional<ComponentParameters> find_component_parameters(const ComponentInfo& info) {
  const std::string short_name = info.class_name.substr(info.class_name.rfind(':') + 1);
  const fs::path file =
      fs::path(info.index_file).parent_path().parent_path() / "component_parameters" / (short_name + ".yaml");
  std::error_code ec;
  if (!fs::exists(file, ec)) return std::nullopt;
  ComponentParameters declared = load_component_parameters(file.string());
  if (declared.class_name != info.class_name)
    throw ComponentError(file.string() + ": declares the parameters of '" + declared.class_name + "', not of '" +
                         info.class_name + "'");
  return declared;
}

std::string check_declared_value(const DeclaredParameter& declaration, const ParameterValue& value) {
  const auto coerced = ParameterStore::coerce(value, declaration.type);
  if (!coerced) return "is " + with_article(value.type()) + ", declared as " + to_string(declaration.type);
  return range_problem(declaration, *coerced);
}

std::vector<std::string> check_overrides(const ComponentParameters& declared, const std::string& node_fqn,
                                         const std::vector<ParameterOverride>& overrides) {
  std::vector<std::string> problems;
  for (const ParameterOverride& o : overrides) {
    const std::string where = (o.source.empty() ? std::string() : o.source + ": ") + "parameter '" + o.name +
                              "' of node " + node_fqn + " (" + declared.class_name + ")";
    const DeclaredParameter* d = declared.find(o.name);
    if (d == nullptr) {
      if (o.wildcard) continue;
      const std::string hint = did_you_mean(o.name, declared.names());
      problems.push_back(where + " is not declared" + (hint.empty() ? "" : "; " + hint));
      continue;
    }
    if (const std::string why = check_declared_value(*d, o.value); !why.empty())
      problems.push_back(where + " " + why);
  }
  return problems;
}

std::vector<std::string> compare_declarations(const ComponentParameters& declared,
                                              const std::vector<ParameterDescriptor>& actual) {
  std::vector<std::string> problems;
  const std::string what = declared.class_name + " (" + declared.file + ")";
  for (const ParameterDescriptor& a : actual) {
    const DeclaredParameter* d = declared.find(a.name);
    if (d == nullptr) {
      problems.push_back(what + " declares '" + a.name + "', which its file does not list");
    } else if (d->type != a.type) {
      problems.push_back(what + ": '" + a.name + "' is declared as " + to_string(a.type) + ", the file says " +
                         to_string(d->type));
    }
  }
  for (const DeclaredParameter& d : declared.parameters) {
    const bool made = std::any_of(actual.begin(), actual.end(), [&](const ParameterDescriptor& a) {
      return a.name == d.name;
    });
    if (!made) problems.push_back(what + " lists '" + d.name + "', which the component does not declare");
  }
  return problems;
}

std::string to_yaml(const ComponentParameters& declared) {
  // Block style, one key a line: ParameterValue::to_string() is YAML that reads back to the same value there.
  std::ostringstream out;
  out << "# The parameters " << declared.class_name << " declares (see gpipm/component_parameters.hpp).\n";
  out << "class: " << declared.class_name << "\nnode_name: " << declared.node_name << "\nparameters:\n";
  for (const DeclaredParameter& p : declared.parameters) {
    out << "  " << p.name << ":\n    type: " << type_name(p.type) << "\n";
    if (p.default_value.is_set()) out << "    default: " << shown(p.default_value) << "\n";
    if (p.read_only) out << "    read_only: true\n";
    if (p.min) out << "    min: " << *p.min << "\n";
    if (p.max) out << "    max: " << *p.max << "\n";
    std::string quoted;
    for (char c : p.description) {
      if (c == '\n') quoted += "\\n";
      else quoted += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
    }
    out << "    description: \"" << quoted << "\"\n";
  }
  return out.str();
}

}  // namespace gpipm
