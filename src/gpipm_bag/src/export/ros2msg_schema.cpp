// The ros2msg front end of the schema model: rosbag2's concatenated .msg definitions (the root type's text, then
// each type it uses after a line of '=' and "MSG: pkg/Name"), parsed into the same model the omgidl front end
// builds, so that one CDR decoder reads both. Constants and default values are not on the wire and are skipped.
#include <cctype>
#include <map>
#include <string>
#include <vector>

#include "gpipm_bag/message_schema.hpp"

namespace gpipm::bag {
namespace {

struct Line {
  std::string text;  // comment and surrounding blanks removed
  int number = 0;    // 1-based, in the whole schema text
};

struct Section {
  std::string name;  // "pkg/Name" as given after MSG: (or the root's), normalised to "pkg::msg::Name"
  std::vector<Line> lines;
  int line = 0;
  bool repeated = false;  // a second definition of a type (some converters repeat them): the first one counts
};

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// '#' starts a comment unless it is inside a quoted string value.
std::string strip_comment(const std::string& s) {
  char quote = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (quote) {
      if (s[i] == '\\') ++i;
      else if (s[i] == quote) quote = 0;
    } else if (s[i] == '"' || s[i] == '\'') {
      quote = s[i];
    } else if (s[i] == '#') {
      return s.substr(0, i);
    }
  }
  return s;
}

bool is_separator(const std::string& s) {
  if (s.size() < 3) return false;
  for (char c : s)
    if (c != '=') return false;
  return true;
}

// "pkg/Name", "pkg/msg/Name" -> "pkg::msg::Name"; "Name" -> in `package`.
std::string qualified(const std::string& ros_name, const std::string& package) {
  const std::size_t first = ros_name.find('/');
  if (first == std::string::npos) return package + "::msg::" + ros_name;
  const std::size_t last = ros_name.rfind('/');
  return ros_name.substr(0, first) + "::" + (first == last ? "msg" : ros_name.substr(first + 1, last - first - 1)) +
         "::" + ros_name.substr(last + 1);
}

std::string package_of(const std::string& qualified_name) { return qualified_name.substr(0, qualified_name.find("::")); }

const std::map<std::string, PrimitiveKind>& primitives() {
  static const std::map<std::string, PrimitiveKind> p = {
      {"bool", PrimitiveKind::boolean}, {"byte", PrimitiveKind::octet},    {"char", PrimitiveKind::uint8},
      {"int8", PrimitiveKind::int8},    {"uint8", PrimitiveKind::uint8},   {"int16", PrimitiveKind::int16},
      {"uint16", PrimitiveKind::uint16}, {"int32", PrimitiveKind::int32},  {"uint32", PrimitiveKind::uint32},
      {"int64", PrimitiveKind::int64},  {"uint64", PrimitiveKind::uint64}, {"float32", PrimitiveKind::float32},
      {"float64", PrimitiveKind::float64}};
  return p;
}

}  // namespace

class Ros2MsgParser {
 public:
  Ros2MsgParser(std::string_view text, std::string_view root_name) : root_(qualified(std::string(root_name), "")) {
    if (root_name.find('/') == std::string_view::npos)
      throw SchemaError("schema name '" + std::string(root_name) + "' is not a ROS 2 type name (pkg/msg/Name)", 0, 0,
                        std::string(root_name));
    split(text);
  }

  MessageSchema run() {
    // Every struct first, so that members can point at structs defined further down.
    for (Section& s : sections_) {
      auto& slot = schema_.structs_[s.name];
      if (slot) {
        s.repeated = true;
        continue;
      }
      slot = std::make_unique<StructDef>();
      slot->name = s.name;
      slot->line = s.line;
      slot->column = 1;
    }
    define_builtin("builtin_interfaces::msg::Time", {{"sec", PrimitiveKind::int32}, {"nanosec", PrimitiveKind::uint32}});
    define_builtin("builtin_interfaces::msg::Duration",
                   {{"sec", PrimitiveKind::int32}, {"nanosec", PrimitiveKind::uint32}});
    for (const Section& s : sections_)
      if (!s.repeated) fill(s);
    return std::move(schema_);
  }

 private:
  void split(std::string_view text) {
    sections_.push_back(Section{root_, {}, 1});
    int number = 0;
    std::size_t pos = 0;
    bool expect_header = false;
    while (pos <= text.size()) {
      const std::size_t end = std::min(text.find('\n', pos), text.size());
      const std::string raw(text.substr(pos, end - pos));
      pos = end + 1;
      ++number;
      const std::string line = trim(strip_comment(raw));
      if (is_separator(trim(raw))) {
        expect_header = true;
        continue;
      }
      if (expect_header) {
        if (line.empty()) continue;
        if (line.rfind("MSG:", 0) != 0) {
          const std::string what = line.rfind("IDL:", 0) == 0 ? "an IDL section (ros2idl), which is not decoded"
                                                               : "'" + line + "' where \"MSG: pkg/Name\" was expected";
          throw SchemaError("schema " + root_ + " has " + what, number, 1, line);
        }
        const std::string name = trim(line.substr(4));
        sections_.push_back(Section{qualified(name, package_of(root_)), {}, number});
        expect_header = false;
        continue;
      }
      if (!line.empty()) sections_.back().lines.push_back(Line{line, number});
      if (end == text.size()) break;
    }
  }

  void define_builtin(const std::string& name, std::vector<std::pair<std::string, PrimitiveKind>> fields) {
    auto& slot = schema_.structs_[name];
    if (slot) return;
    slot = std::make_unique<StructDef>();
    slot->name = name;
    for (const auto& [field, kind] : fields) slot->members.push_back(MemberDef{field, primitive(kind), false, false, 0, 0});
    slot->defined = true;
    schema_.struct_order_.push_back(slot.get());
  }

  const TypeNode* node(TypeNode n) { return schema_.add_node(std::move(n)); }
  const TypeNode* primitive(PrimitiveKind kind) { return schema_.add_primitive(kind); }

  // "uint8", "string<=10", "std_msgs/Header", "Point" (this package) as a type node.
  const TypeNode* base_type(const std::string& spelling, const Section& s, const Line& l) {
    const auto p = primitives().find(spelling);
    if (p != primitives().end()) return primitive(p->second);
    if (spelling == "string" || spelling.rfind("string<=", 0) == 0) {
      TypeNode n;
      n.kind = TypeNode::Kind::string;
      if (spelling.size() > 6) n.bound = number(spelling.substr(8), l, spelling);
      return node(n);
    }
    if (spelling == "wstring" || spelling.rfind("wstring<=", 0) == 0) {
      TypeNode n;
      n.kind = TypeNode::Kind::string;
      n.wide = true;
      if (spelling.size() > 7) n.bound = number(spelling.substr(9), l, spelling);
      return node(n);
    }
    std::string name = qualified(spelling, package_of(s.name));
    // ROS 1's implicit std_msgs/Header, in files converted from ROS 1.
    if (spelling == "Header" && !schema_.structs_.count(name)) name = "std_msgs::msg::Header";
    const auto it = schema_.structs_.find(name);
    if (it == schema_.structs_.end())
      throw SchemaError(s.name + " uses type " + spelling + ", which the schema does not define", l.number, 1,
                        spelling);
    TypeNode n;
    n.kind = TypeNode::Kind::structure;
    n.structure = it->second.get();
    return node(n);
  }

  static std::uint64_t number(const std::string& digits, const Line& l, const std::string& token) {
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
      throw SchemaError("'" + token + "' has no valid bound", l.number, 1, token);
    return std::stoull(digits);
  }

  void fill(const Section& s) {
    StructDef& def = *schema_.structs_.at(s.name);
    for (const Line& l : s.lines) {
      std::size_t sp = 0;
      while (sp < l.text.size() && !std::isspace(static_cast<unsigned char>(l.text[sp]))) ++sp;
      const std::string type = l.text.substr(0, sp);
      const std::string rest = trim(l.text.substr(sp));
      std::size_t name_end = 0;
      while (name_end < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[name_end])) || rest[name_end] == '_'))
        ++name_end;
      const std::string name = rest.substr(0, name_end);
      if (type.empty() || name.empty())
        throw SchemaError(s.name + ": cannot read '" + l.text + "' as 'type name'", l.number, 1, l.text);
      const std::string after = trim(rest.substr(name_end));
      if (!after.empty() && after[0] == '=') continue;  // a constant: not on the wire
      def.members.push_back(MemberDef{name, field_type(type, s, l), false, false, l.number, 1});
    }
    def.defined = true;
    schema_.struct_order_.push_back(&def);
  }

  const TypeNode* field_type(const std::string& type, const Section& s, const Line& l) {
    const std::size_t bracket = type.find('[');
    if (bracket == std::string::npos) return base_type(type, s, l);
    if (type.back() != ']') throw SchemaError(s.name + ": '" + type + "' has an unclosed '['", l.number, 1, type);
    const TypeNode* element = base_type(type.substr(0, bracket), s, l);
    const std::string inside = type.substr(bracket + 1, type.size() - bracket - 2);
    TypeNode n;
    n.element = element;
    if (inside.empty()) {
      n.kind = TypeNode::Kind::sequence;
    } else if (inside.rfind("<=", 0) == 0) {
      n.kind = TypeNode::Kind::sequence;
      n.bound = number(inside.substr(2), l, type);
    } else {
      n.kind = TypeNode::Kind::array;
      n.dimensions = {number(inside, l, type)};
    }
    return node(n);
  }

  std::string root_;
  std::vector<Section> sections_;
  MessageSchema schema_;
};

MessageSchema MessageSchema::from_ros2msg(std::string_view text, std::string_view root_name) {
  return Ros2MsgParser(text, root_name).run();
}

}  // namespace gpipm::bag
