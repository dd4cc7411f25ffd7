#include "gpipm/parameter_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <utility>

namespace gpipm {

ParameterFileError::ParameterFileError(const std::string& path, int line, int column,
                                       const std::string& message)
    : ParameterError(path + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                     message),
      path_(path),
      line_(line),
      column_(column),
      message_(message) {}

namespace {

const char* const kRosParameters = "ros__parameters";

bool is_name_token(const std::string& token) {
  if (token.empty()) return false;
  if (std::isdigit(static_cast<unsigned char>(token[0]))) return false;
  for (char c : token) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

bool is_parameter_name_segment(const std::string& segment) {
  if (segment.empty()) return false;
  for (char c : segment) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string current;
  for (char c : text) {
    if (c == separator) {
      parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(current);
  return parts;
}

// "/ns/node" -> {"ns", "node"}; "node" -> {"node"}. Throws ParameterError naming the problem.
std::vector<std::string> pattern_tokens(const std::string& pattern) {
  if (pattern.empty()) throw ParameterError("empty node name pattern");
  if (pattern == "/") throw ParameterError("node name pattern '/' names no node");
  std::string body = pattern.front() == '/' ? pattern.substr(1) : pattern;
  std::vector<std::string> tokens = split(body, '/');
  for (const std::string& token : tokens) {
    if (token.empty()) {
      throw ParameterError("node name pattern '" + pattern + "' has an empty name token");
    }
    if (token == "*" || token == "**") continue;
    if (token.find('*') != std::string::npos) {
      throw ParameterError("node name pattern '" + pattern + "': token '" + token +
                           "' mixes '*' with other characters; only whole tokens may be '*' or "
                           "'**'");
    }
    if (!is_name_token(token)) {
      throw ParameterError("node name pattern '" + pattern + "': '" + token +
                           "' is not a valid name token (letters, digits and '_', not starting "
                           "with a digit)");
    }
  }
  return tokens;
}

bool match_tokens(const std::vector<std::string>& pattern, std::size_t p,
                  const std::vector<std::string>& name, std::size_t n) {
  if (p == pattern.size()) return n == name.size();
  if (pattern[p] == "**") {
    for (std::size_t skip = n; skip <= name.size(); ++skip) {
      if (match_tokens(pattern, p + 1, name, skip)) return true;
    }
    return false;
  }
  if (n == name.size()) return false;
  if (pattern[p] != "*" && pattern[p] != name[n]) return false;
  return match_tokens(pattern, p + 1, name, n + 1);
}

std::vector<std::string> fqn_tokens(const std::string& node_fqn) {
  std::vector<std::string> tokens = pattern_tokens(node_fqn);
  for (const std::string& token : tokens) {
    if (token == "*" || token == "**") {
      throw ParameterError("node name '" + node_fqn + "' contains a wildcard");
    }
  }
  return tokens;
}

// Higher wins: exact patterns over wildcard ones, then more literal tokens.
std::pair<int, int> specificity(const std::vector<std::string>& tokens) {
  int literals = 0;
  bool wildcard = false;
  for (const std::string& token : tokens) {
    if (token == "*" || token == "**") {
      wildcard = true;
    } else {
      ++literals;
    }
  }
  return {wildcard ? 0 : 1, literals};
}

struct ParsedParameter {
  std::string name;
  ParameterValue value;
  int line;
};

struct ParsedEntry {
  std::string pattern;
  int line = 0;
  std::vector<std::string> tokens;
  bool wildcard = false;  // the last token is '*' or '**': addressed to nodes of every kind
  std::pair<int, int> rank;
  std::vector<ParsedParameter> parameters;
};

class FileParser {
 public:
  explicit FileParser(std::string path) : path_(std::move(path)) {}

  std::vector<ParsedEntry> parse() {
    const YAML::Node root = load();
    if (!root.IsMap()) {
      fail(root, 1, 1,
           std::string("top level is ") + kind(root) +
               "; a parameter file is a map of node name patterns ('/ns/node:', '/**:') to "
               "{ros__parameters: {...}}");
    }
    std::vector<ParsedEntry> entries;
    std::map<std::string, int> seen;
    for (auto it = root.begin(); it != root.end(); ++it) {
      const YAML::Node key = it->first;     // a copy: it-> yields a temporary
      const YAML::Node value = it->second;  // a copy: it-> yields a temporary
      if (!key.IsScalar()) fail(key, "node name pattern must be a string, not " + kind(key));
      const std::string pattern = key.Scalar();
      check_duplicate(seen, key, pattern, "node name pattern");
      ParsedEntry entry;
      entry.pattern = pattern;
      try {
        entry.tokens = pattern_tokens(pattern);
      } catch (const ParameterError& e) {
        fail(key, e.what());
      }
      entry.rank = specificity(entry.tokens);
      entry.line = key.Mark().is_null() ? 1 : key.Mark().line + 1;
      entry.wildcard = !entry.tokens.empty() && (entry.tokens.back() == "*" || entry.tokens.back() == "**");
      parse_node_entry(key, value, entry);
      entries.push_back(std::move(entry));
    }
    return entries;
  }

 private:
  YAML::Node load() {
    std::ifstream in(path_, std::ios::binary);
    if (!in) {
      const int error = errno;
      fail(1, 1, "cannot open parameter file: " + std::string(std::strerror(error)));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) fail(1, 1, "cannot read parameter file");
    try {
      YAML::Node root = YAML::Load(text.str());
      if (root.IsNull()) {
        fail(1, 1,
             "parameter file is empty; expected a map of node name patterns to "
             "{ros__parameters: {...}}");
      }
      return root;
    } catch (const YAML::Exception& e) {
      const int line = e.mark.is_null() ? 1 : e.mark.line + 1;
      const int column = e.mark.is_null() ? 1 : e.mark.column + 1;
      fail(line, column, "YAML syntax error: " + e.msg);
    }
  }

  void parse_node_entry(const YAML::Node& key, const YAML::Node& value, ParsedEntry& entry) {
    const std::string where = "node entry '" + entry.pattern + "'";
    if (!value.IsMap()) {
      fail(value.IsNull() ? key : value,
           where + " is " + kind(value) + "; expected a map with key 'ros__parameters'");
    }
    YAML::Node parameters;
    YAML::Node parameters_key;
    bool found = false;  // a default YAML::Node counts as defined, so track presence here
    for (auto it = value.begin(); it != value.end(); ++it) {
      const YAML::Node child_key = it->first;  // a copy: it-> yields a temporary
      const std::string name = child_key.IsScalar() ? child_key.Scalar() : std::string("?");
      if (name == kRosParameters) {
        if (found) fail(child_key, where + ": duplicate key 'ros__parameters'");
        found = true;
        parameters_key = child_key;
        parameters = it->second;
        continue;
      }
      std::string hint = " (expected 'ros__parameters')";
      const YAML::Node child = it->second;
      if (child.IsMap() && child[kRosParameters].IsDefined()) {
        hint = std::string("; nested namespace maps are not supported, write '") +
               (entry.pattern.front() == '/' ? "" : "/") + entry.pattern + "/" + name +
               ":' at the top level";
      }
      fail(child_key, where + ": unknown key '" + name + "'" + hint);
    }
    if (!found) {
      fail(key, where + " has no 'ros__parameters' key");
    }
    if (!parameters.IsMap()) {
      fail(parameters.IsNull() ? parameters_key : parameters,
           where + ": 'ros__parameters' is " + kind(parameters) +
               "; expected a map of parameter names to values");
    }
    std::map<std::string, int> seen;
    flatten(parameters, "", entry, seen);
  }

  void flatten(const YAML::Node& map, const std::string& prefix, ParsedEntry& entry,
               std::map<std::string, int>& seen) {
    std::map<std::string, int> local_keys;
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;     // a copy: it-> yields a temporary
      const YAML::Node value = it->second;  // a copy: it-> yields a temporary
      if (!key.IsScalar()) {
        fail(key,
             "parameter name under '" + entry.pattern + "' must be a string, not " + kind(key));
      }
      const std::string& key_text = key.Scalar();
      check_duplicate(local_keys, key, key_text, "key");
      for (const std::string& segment : split(key_text, '.')) {
        if (!is_parameter_name_segment(segment)) {
          fail(key, "invalid parameter name '" + prefix + key_text +
                        "' (name segments are letters, digits and '_', separated by '.')");
        }
      }
      const std::string name = prefix + key_text;
      if (value.IsMap()) {
        if (value.size() == 0) {
          fail(value, "parameter '" + name + "' is an empty map; a parameter needs a value");
        }
        flatten(value, name + ".", entry, seen);
        continue;
      }
      if (value.IsNull()) {
        fail(key, "parameter '" + name + "' has no value (null)");
      }
      ParameterValue parsed;
      try {
        parsed = parameter_value_from_yaml(value);
      } catch (const ParameterYamlError& e) {
        if (e.line() > 0) fail(e.line(), e.column(), "parameter '" + name + "': " + e.what());
        fail(value, "parameter '" + name + "': " + e.what());
      }
      const int line = key.Mark().line + 1;
      auto [existing, inserted] = seen.emplace(name, line);
      if (!inserted) {
        fail(key, "parameter '" + name + "' under '" + entry.pattern +
                      "' is given twice (first at line " + std::to_string(existing->second) + ")");
      }
      entry.parameters.push_back({name, std::move(parsed), line});
    }
  }

  void check_duplicate(std::map<std::string, int>& seen, const YAML::Node& key,
                       const std::string& text, const char* what) {
    auto [existing, inserted] = seen.emplace(text, key.Mark().line + 1);
    if (!inserted) {
      fail(key, std::string("duplicate ") + what + " '" + text + "' (first at line " +
                    std::to_string(existing->second) + ")");
    }
  }

  static std::string kind(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "null";
    if (node.IsMap()) return "a map";
    if (node.IsSequence()) return "a sequence";
    return "a scalar ('" + node.Scalar() + "')";
  }

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) {
    if (node.Mark().is_null()) fail(1, 1, message);
    fail(node.Mark().line + 1, node.Mark().column + 1, message);
  }
  [[noreturn]] void fail(const YAML::Node& node, int fallback_line, int fallback_column,
                         const std::string& message) {
    if (node.Mark().is_null()) fail(fallback_line, fallback_column, message);
    fail(node, message);
  }
  [[noreturn]] void fail(int line, int column, const std::string& message) {
    throw ParameterFileError(path_, line, column, message);
  }

  std::string path_;
};

}  // namespace

bool node_pattern_matches(const std::string& pattern, const std::string& node_fqn) {
  return match_tokens(pattern_tokens(pattern), 0, fqn_tokens(node_fqn), 0);
}

std::vector<ParameterOverride> load_parameter_file(const std::string& path,
                                                   const std::string& node_fqn) {
  const std::vector<std::string> node = fqn_tokens(node_fqn);
  const std::vector<ParsedEntry> entries = FileParser(path).parse();

  struct Winner {
    std::pair<int, int> rank;
    const ParsedEntry* entry;
    const ParsedParameter* parameter;
  };
  std::map<std::string, Winner> winners;
  for (const ParsedEntry& entry : entries) {
    if (!match_tokens(entry.tokens, 0, node, 0)) continue;
    for (const ParsedParameter& parameter : entry.parameters) {
      auto it = winners.find(parameter.name);
      // ">=": among equally specific entries the later one wins.
      if (it == winners.end() || entry.rank >= it->second.rank) {
        winners[parameter.name] = Winner{entry.rank, &entry, &parameter};
      }
    }
  }
  std::vector<const Winner*> ordered;
  for (const auto& [name, winner] : winners) ordered.push_back(&winner);
  std::stable_sort(ordered.begin(), ordered.end(), [](const Winner* a, const Winner* b) {
    return a->parameter->line < b->parameter->line;
  });
  std::vector<ParameterOverride> overrides;
  overrides.reserve(ordered.size());
  for (const Winner* winner : ordered) {
    overrides.push_back(ParameterOverride{winner->parameter->name, winner->parameter->value,
                                          path + ":" + std::to_string(winner->parameter->line),
                                          winner->entry->wildcard});
  }
  return overrides;
}

void validate_parameter_file(const std::string& path) { (void)FileParser(path).parse(); }

std::vector<ParameterFileEntry> read_parameter_file(const std::string& path) {
  std::vector<ParameterFileEntry> entries;
  for (const ParsedEntry& parsed : FileParser(path).parse()) {
    ParameterFileEntry entry{parsed.pattern, parsed.line, !parsed.wildcard, {}};
    for (const ParsedParameter& p : parsed.parameters)
      entry.parameters.push_back({p.name, p.value, path + ":" + std::to_string(p.line), parsed.wildcard});
    entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace gpipm
