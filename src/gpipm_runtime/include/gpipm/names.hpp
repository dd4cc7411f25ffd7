#pragma once
// ROS 2 naming rules: validation of node names, namespaces and topic names, expansion of relative/private
// names to fully qualified ones, remap rules ("from:=to", "node:from:=to", "__node:=", "__ns:=") and the
// mapping of fully qualified names to DDS topic names ("rt/...", "rq/...Request", "rr/...Reply").
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gpipm {

// Thrown for any name that breaks the rules. what() reads
//   invalid <kind> "<name>": <reason> (position <p>)
// where position is the 0-based index of the offending character in <name>.
class InvalidNameError : public std::invalid_argument {
 public:
  InvalidNameError(std::string kind, std::string name, std::string reason, std::size_t position);

  const std::string& kind() const noexcept { return kind_; }      // "node name", "topic name", ...
  const std::string& name() const noexcept { return name_; }      // the offending name, verbatim
  const std::string& reason() const noexcept { return reason_; }  // what rule it breaks
  std::size_t position() const noexcept { return position_; }     // 0-based index into name()

 private:
  std::string kind_;
  std::string name_;
  std::string reason_;
  std::size_t position_;
};

// Node names: non-empty, [A-Za-z0-9_] only, not starting with a digit.
void validate_node_name(std::string_view name);

// Namespaces: absolute ("/", "/a/b"); "" is accepted and means the root namespace. No trailing or
// repeated '/', tokens of [A-Za-z0-9_] not starting with a digit.
void validate_namespace(std::string_view ns);

// "" -> "/", "a/b" -> "/a/b" (as ROS does for a relative node namespace), then validated.
std::string normalize_namespace(std::string_view ns);

// Topic (and service) names before expansion: relative ("a/b") or absolute ("/a/b"); may start with '~'
// (alone or followed by '/'); may contain "{node}", "{ns}" or "{namespace}" substitutions.
void validate_topic_name(std::string_view name);

// Expands ~ (the node's private namespace "<ns>/<node>"), {node}, {ns}/{namespace} and resolves relative
// names against the node namespace. Returns the fully qualified name ("/ns/name").
std::string expand_topic_name(std::string_view name, std::string_view node_name, std::string_view node_namespace);

// "/ns/node", or "/node" for the root namespace.
std::string fully_qualified_node_name(std::string_view node_namespace, std::string_view node_name);

// One remap rule. `node` empty = applies to every node. For node-name and namespace remaps `from` is
// "__node" or "__ns" and `to` is the new node name or the new (absolute) namespace.
struct RemapRule {
  std::string node;
  std::string from;
  std::string to;
};

inline constexpr std::string_view kRemapNodeName = "__node";
inline constexpr std::string_view kRemapNamespace = "__ns";

// Parses "from:=to" and "node:from:=to". "__name" is accepted as an alias of "__node". Throws
// InvalidNameError (kind "remap rule") with the position inside the whole rule text.
RemapRule parse_remap_rule(std::string_view rule);

// Expands `name`, then applies the first rule that matches this node (rule.node empty or == node_name)
// and whose expanded `from` equals the expanded name; returns the expanded `to`, or the expanded name.
std::string resolve_topic_name(std::string_view name, std::string_view node_name, std::string_view node_namespace,
                               const std::vector<RemapRule>& rules);

// The node name after the first matching "__node" rule (or node_name unchanged).
std::string resolve_node_name(std::string_view node_name, const std::vector<RemapRule>& rules);
// The namespace after the first matching "__ns" rule (or node_namespace normalized). Rules are matched
// against node_name, the node's name before any "__node" remap.
std::string resolve_namespace(std::string_view node_namespace, std::string_view node_name,
                              const std::vector<RemapRule>& rules);

// Which DDS topic a fully qualified name maps to: plain topic, or the request/reply half of a service.
enum class NameKind { Topic, Request, Reply };

// "/a/b" -> "rt/a/b" (Topic), "rq/a/bRequest" (Request), "rr/a/bReply" (Reply). Throws InvalidNameError
// when fqn is not a valid fully qualified name.
std::string to_dds_topic_name(std::string_view fqn, NameKind kind);

// Inverse of to_dds_topic_name; nullopt for DDS topics that are not ours (DCPS*, foreign prefixes, or a
// remainder that is not a valid fully qualified name).
std::optional<std::pair<std::string, NameKind>> from_dds_topic_name(std::string_view dds_name);

}  // namespace gpipm
