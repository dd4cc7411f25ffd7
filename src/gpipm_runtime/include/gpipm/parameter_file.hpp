// Loading *.params.yaml files in the ROS 2 layout:
//
//   /ns/node:                 # node name pattern
//     ros__parameters:
//       rate: 10
//       filter: {leaf: 0.01}  # nested maps become dotted names: filter.leaf
//
// Node name patterns: "/ns/node" (exact), "node" (= "/node"), "/**" (every node), "/**/node"
// (node in any namespace), "/ns/*" ('*' is exactly one name token, '**' zero or more). Only
// whole tokens may be wildcards.
//
// Precedence (for one node, per parameter): the value of the most specific matching entry wins.
// An exact pattern (no wildcard) is more specific than any wildcard pattern; among wildcard
// patterns, one with more literal tokens is more specific ("/**/sensor" over "/**"). Between
// equally specific entries the later one in the file wins. Across files and the command line,
// later overrides win (see ParameterStore).
#pragma once

#include <string>
#include <vector>

#include "gpipm/parameter_value.hpp"

namespace gpipm {

// A value for a parameter that comes from outside the node's code.
struct ParameterOverride {
  std::string name;
  ParameterValue value;
  std::string source;     // "path:line", "launch file path:line" or "command line"
  bool wildcard = false;  // came from a pattern that ends in a wildcard ("/**", "/ns/*"), i.e. was
                          // addressed to nodes of every kind, so one node not declaring it is no error
                          // by itself (a launch checks that some node it matches declares it).
                          // "/**/segmenter" names its node: it is not a wildcard in this sense.
};

// One node entry of a parameter file as written: its pattern and its parameters in file order.
struct ParameterFileEntry {
  std::string pattern;
  int line = 0;
  bool names_its_node = false;  // the last token is a literal ("/**/segmenter"), not '*' or '**'
  std::vector<ParameterOverride> parameters;
};

// what() begins with "path:line:column: " and names the offending key.
class ParameterFileError : public ParameterError {
 public:
  ParameterFileError(const std::string& path, int line, int column, const std::string& message);
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  int column() const { return column_; }
  // The message without the "path:line:column: " prefix.
  const std::string& message() const { return message_; }

 private:
  std::string path_;
  int line_;
  int column_;
  std::string message_;
};

// The overrides of `path` that apply to the node with fully qualified name `node_fqn` ("/ns/name";
// "name" means "/name"), one per parameter after precedence, in file order. Throws
// ParameterFileError for: a missing or unreadable file, a YAML syntax error, a top level that is
// not a map, an invalid node name pattern, a node entry without `ros__parameters` or with other
// keys, `ros__parameters` not a map, a null value, an empty map, a nested sequence or a map inside
// an array, a mixed array, an invalid or duplicate parameter name, a duplicate key.
std::vector<ParameterOverride> load_parameter_file(const std::string& path,
                                                   const std::string& node_fqn);

// Checks the whole file (every entry, whatever node it addresses) with the same rules as
// load_parameter_file; throws ParameterFileError on the first problem.
void validate_parameter_file(const std::string& path);

// Every entry of the file, checked as by validate_parameter_file.
std::vector<ParameterFileEntry> read_parameter_file(const std::string& path);

// True when the node name pattern (as written in a parameter file) matches `node_fqn`.
// Throws ParameterError for an invalid pattern.
bool node_pattern_matches(const std::string& pattern, const std::string& node_fqn);

}  // namespace gpipm
