#include "gpipm/names.hpp"

#include <cstdio>

namespace gpipm {

InvalidNameError::InvalidNameError(std::string kind, std::string name, std::string reason, std::size_t position)
    : std::invalid_argument("invalid " + kind + " \"" + name + "\": " + reason + " (position " +
                            std::to_string(position) + ")"),
      kind_(std::move(kind)),
      name_(std::move(name)),
      reason_(std::move(reason)),
      position_(position) {}

namespace {

constexpr std::string_view kTopicKind = "topic name";
constexpr std::string_view kNodeKind = "node name";
constexpr std::string_view kNamespaceKind = "namespace";
constexpr std::string_view kRuleKind = "remap rule";

// What rule a name breaks and where; the checkers below return this instead of throwing so that
// from_dds_topic_name can test names without exceptions.
struct Violation {
  std::string reason;
  std::size_t position;
};

// ASCII only on purpose: DDS topic names and ROS names are ASCII, and <cctype> depends on the locale.
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool is_word_char(char c) { return is_alpha(c) || is_digit(c) || c == '_'; }

std::string describe_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string("'") + c + "'";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02x", u);
  return buf;
}

std::optional<Violation> check_node_name(std::string_view name) {
  if (name.empty()) return Violation{"must not be empty", 0};
  if (is_digit(name[0])) return Violation{"must not start with a digit", 0};
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (!is_word_char(name[i])) {
      return Violation{"character " + describe_char(name[i]) + " is not allowed (only A-Z, a-z, 0-9 and '_')", i};
    }
  }
  return std::nullopt;
}

// Absolute "/a/b" paths: namespaces (allow_root: "/" is fine) and fully qualified topic names (it is not).
std::optional<Violation> check_absolute_path(std::string_view name, bool allow_root) {
  if (name.empty()) return Violation{"must not be empty", 0};
  if (name[0] != '/') return Violation{"must be absolute (start with '/')", 0};
  if (name.size() == 1) {
    if (allow_root) return std::nullopt;
    return Violation{"must have a name after '/'", 0};
  }
  for (std::size_t i = 1; i < name.size(); ++i) {
    const char c = name[i];
    const char prev = name[i - 1];
    if (c == '/') {
      if (prev == '/') return Violation{"must not contain repeated '/'", i};
    } else if (is_word_char(c)) {
      if (is_digit(c) && prev == '/') return Violation{"a token must not start with a digit", i};
    } else {
      return Violation{"character " + describe_char(c) + " is not allowed (only A-Z, a-z, 0-9, '_' and '/')", i};
    }
  }
  if (name.back() == '/') return Violation{"must not end with '/'", name.size() - 1};
  return std::nullopt;
}

std::optional<Violation> check_namespace(std::string_view ns) {
  if (ns.empty()) return std::nullopt;  // root
  return check_absolute_path(ns, /*allow_root=*/true);
}

std::optional<Violation> check_topic_name(std::string_view name) {
  if (name.empty()) return Violation{"must not be empty", 0};
  if (is_digit(name[0])) return Violation{"must not start with a digit", 0};
  bool in_substitution = false;
  std::size_t open_brace = 0;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (in_substitution) {
      if (c == '}') {
        if (i == open_brace + 1) return Violation{"empty substitution '{}'", open_brace};
        in_substitution = false;
      } else if (!is_word_char(c)) {
        return Violation{"character " + describe_char(c) + " is not allowed inside a '{...}' substitution", i};
      }
      continue;
    }
    const char prev = i > 0 ? name[i - 1] : '\0';
    if (c == '{') {
      in_substitution = true;
      open_brace = i;
    } else if (c == '}') {
      return Violation{"'}' without a matching '{'", i};
    } else if (c == '~') {
      if (i != 0) return Violation{"'~' is only allowed as the first character", i};
      if (name.size() > 1 && name[1] != '/') return Violation{"'~' must be followed by '/'", 1};
    } else if (c == '/') {
      if (prev == '/') return Violation{"must not contain repeated '/'", i};
    } else if (is_word_char(c)) {
      if (is_digit(c) && prev == '/') return Violation{"a token must not start with a digit", i};
    } else {
      return Violation{"character " + describe_char(c) +
                           " is not allowed (only A-Z, a-z, 0-9, '_', '/', a leading '~' and '{...}')",
                       i};
    }
  }
  if (in_substitution) return Violation{"'{' without a matching '}'", open_brace};
  if (name.back() == '/') return Violation{"must not end with '/'", name.size() - 1};
  return std::nullopt;
}

void throw_if(const std::optional<Violation>& v, std::string_view kind, std::string_view name) {
  if (v) throw InvalidNameError(std::string(kind), std::string(name), v->reason, v->position);
}

std::string root_if_empty(std::string_view ns) { return ns.empty() ? std::string("/") : std::string(ns); }

std::string private_namespace(const std::string& ns, std::string_view node_name) {
  return ns == "/" ? "/" + std::string(node_name) : ns + "/" + std::string(node_name);
}

bool applies_to(const RemapRule& rule, std::string_view node_name) {
  return rule.node.empty() || rule.node == node_name;
}

bool is_special(const RemapRule& rule) { return rule.from == kRemapNodeName || rule.from == kRemapNamespace; }

// Runs a validator on a part of a remap rule and reports failures against the whole rule text.
template <typename Check>
void check_rule_part(std::string_view rule, std::size_t offset, std::string_view part_label, Check&& check) {
  try {
    check();
  } catch (const InvalidNameError& e) {
    throw InvalidNameError(std::string(kRuleKind), std::string(rule),
                           std::string(part_label) + " " + e.kind() + " \"" + e.name() + "\" " + e.reason(),
                           offset + e.position());
  }
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }
bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

constexpr std::string_view kTopicPrefix = "rt";
constexpr std::string_view kRequestPrefix = "rq";
constexpr std::string_view kReplyPrefix = "rr";
constexpr std::string_view kRequestSuffix = "Request";
constexpr std::string_view kReplySuffix = "Reply";

}  // namespace

void validate_node_name(std::string_view name) { throw_if(check_node_name(name), kNodeKind, name); }

void validate_namespace(std::string_view ns) { throw_if(check_namespace(ns), kNamespaceKind, ns); }

std::string normalize_namespace(std::string_view ns) {
  if (ns.empty()) return "/";
  if (ns[0] == '/') {
    validate_namespace(ns);
    return std::string(ns);
  }
  std::string absolute = "/" + std::string(ns);
  if (auto v = check_namespace(absolute)) {
    // Report against what the caller wrote, not the string we built.
    throw InvalidNameError(std::string(kNamespaceKind), std::string(ns), v->reason,
                           v->position > 0 ? v->position - 1 : 0);
  }
  return absolute;
}

void validate_topic_name(std::string_view name) { throw_if(check_topic_name(name), kTopicKind, name); }

std::string expand_topic_name(std::string_view name, std::string_view node_name, std::string_view node_namespace) {
  validate_topic_name(name);
  validate_node_name(node_name);
  validate_namespace(node_namespace);
  const std::string ns = root_if_empty(node_namespace);

  std::string out;
  std::size_t i = 0;
  if (name[0] == '~') {
    out = private_namespace(ns, node_name);
    i = 1;
  }
  while (i < name.size()) {
    if (name[i] != '{') {
      out += name[i++];
      continue;
    }
    const std::size_t close = name.find('}', i);  // present: validate_topic_name checked balance
    const std::string_view key = name.substr(i + 1, close - i - 1);
    if (key == "node") {
      out += node_name;
    } else if (key == "ns" || key == "namespace") {
      out += ns;
    } else {
      throw InvalidNameError(std::string(kTopicKind), std::string(name),
                             "unknown substitution '{" + std::string(key) + "}' (known: {node}, {ns}, {namespace})",
                             i);
    }
    i = close + 1;
  }
  if (out[0] != '/') out = (ns == "/" ? "/" : ns + "/") + out;

  // Substitutions can still produce an illegal name (e.g. "{ns}/a" in the root namespace gives "//a").
  if (auto v = check_absolute_path(out, /*allow_root=*/false)) {
    throw InvalidNameError("expanded topic name", out,
                           v->reason + " (expanded from \"" + std::string(name) + "\" for node \"" +
                               fully_qualified_node_name(node_namespace, node_name) + "\")",
                           v->position);
  }
  return out;
}

std::string fully_qualified_node_name(std::string_view node_namespace, std::string_view node_name) {
  validate_namespace(node_namespace);
  validate_node_name(node_name);
  return private_namespace(root_if_empty(node_namespace), node_name);
}

RemapRule parse_remap_rule(std::string_view rule) {
  const auto fail = [&](const std::string& reason, std::size_t pos) {
    throw InvalidNameError(std::string(kRuleKind), std::string(rule), reason, pos);
  };
  const std::size_t sep = rule.find(":=");
  if (sep == std::string_view::npos) fail("missing ':=' (expected \"from:=to\" or \"node:from:=to\")", rule.size());
  if (const auto again = rule.find(":=", sep + 2); again != std::string_view::npos) fail("more than one ':='", again);

  const std::string_view lhs = rule.substr(0, sep);
  const std::string_view rhs = rule.substr(sep + 2);
  const std::size_t to_offset = sep + 2;

  RemapRule out;
  std::string_view from = lhs;
  std::size_t from_offset = 0;
  if (const auto colon = lhs.find(':'); colon != std::string_view::npos) {
    const std::string_view node = lhs.substr(0, colon);
    check_rule_part(rule, 0, "node", [&] { validate_node_name(node); });
    out.node = std::string(node);
    from = lhs.substr(colon + 1);
    from_offset = colon + 1;
    if (const auto second = from.find(':'); second != std::string_view::npos) {
      fail("more than one ':' before ':='", from_offset + second);
    }
  }
  if (from.empty()) fail("nothing to remap before ':='", from_offset);
  if (rhs.empty()) fail("nothing to remap to after ':='", to_offset);
  if (const auto colon = rhs.find(':'); colon != std::string_view::npos) fail("':' after ':='", to_offset + colon);

  if (from == kRemapNodeName || from == "__name") {
    check_rule_part(rule, to_offset, "new", [&] { validate_node_name(rhs); });
    out.from = std::string(kRemapNodeName);
    out.to = std::string(rhs);
  } else if (from == kRemapNamespace) {
    check_rule_part(rule, to_offset, "new", [&] { out.to = normalize_namespace(rhs); });
    out.from = std::string(kRemapNamespace);
  } else if (starts_with(from, "__")) {
    fail("unknown special name \"" + std::string(from) + "\" (known: __node, __name, __ns)", from_offset);
  } else {
    check_rule_part(rule, from_offset, "'from'", [&] { validate_topic_name(from); });
    check_rule_part(rule, to_offset, "'to'", [&] { validate_topic_name(rhs); });
    out.from = std::string(from);
    out.to = std::string(rhs);
  }
  return out;
}

std::string resolve_topic_name(std::string_view name, std::string_view node_name, std::string_view node_namespace,
                               const std::vector<RemapRule>& rules) {
  const std::string expanded = expand_topic_name(name, node_name, node_namespace);
  for (const RemapRule& rule : rules) {
    if (is_special(rule) || !applies_to(rule, node_name)) continue;
    if (expand_topic_name(rule.from, node_name, node_namespace) == expanded) {
      return expand_topic_name(rule.to, node_name, node_namespace);
    }
  }
  return expanded;
}

std::string resolve_node_name(std::string_view node_name, const std::vector<RemapRule>& rules) {
  validate_node_name(node_name);
  for (const RemapRule& rule : rules) {
    if (rule.from == kRemapNodeName && applies_to(rule, node_name)) {
      validate_node_name(rule.to);
      return rule.to;
    }
  }
  return std::string(node_name);
}

std::string resolve_namespace(std::string_view node_namespace, std::string_view node_name,
                              const std::vector<RemapRule>& rules) {
  for (const RemapRule& rule : rules) {
    if (rule.from == kRemapNamespace && applies_to(rule, node_name)) return normalize_namespace(rule.to);
  }
  return normalize_namespace(node_namespace);
}

std::string to_dds_topic_name(std::string_view fqn, NameKind kind) {
  throw_if(check_absolute_path(fqn, /*allow_root=*/false), "fully qualified name", fqn);
  switch (kind) {
    case NameKind::Topic:
      return std::string(kTopicPrefix) + std::string(fqn);
    case NameKind::Request:
      return std::string(kRequestPrefix) + std::string(fqn) + std::string(kRequestSuffix);
    case NameKind::Reply:
      return std::string(kReplyPrefix) + std::string(fqn) + std::string(kReplySuffix);
  }
  throw std::invalid_argument("to_dds_topic_name: unknown NameKind " + std::to_string(static_cast<int>(kind)));
}

std::optional<std::pair<std::string, NameKind>> from_dds_topic_name(std::string_view dds_name) {
  std::string_view fqn;
  NameKind kind{};
  const auto has_prefix = [&](std::string_view prefix) {
    return starts_with(dds_name, prefix) && dds_name.size() > prefix.size() && dds_name[prefix.size()] == '/';
  };
  if (has_prefix(kTopicPrefix)) {
    fqn = dds_name.substr(kTopicPrefix.size());
    kind = NameKind::Topic;
  } else if (has_prefix(kRequestPrefix) && ends_with(dds_name, kRequestSuffix)) {
    fqn = dds_name.substr(kRequestPrefix.size(), dds_name.size() - kRequestPrefix.size() - kRequestSuffix.size());
    kind = NameKind::Request;
  } else if (has_prefix(kReplyPrefix) && ends_with(dds_name, kReplySuffix)) {
    fqn = dds_name.substr(kReplyPrefix.size(), dds_name.size() - kReplyPrefix.size() - kReplySuffix.size());
    kind = NameKind::Reply;
  } else {
    return std::nullopt;
  }
  if (check_absolute_path(fqn, /*allow_root=*/false)) return std::nullopt;
  return std::make_pair(std::string(fqn), kind);
}

}  // namespace gpipm
