#include "schema_text.hpp"

#include <functional>
#include <set>
#include <stdexcept>
#include <vector>

namespace gpipm_idlc {

using namespace gpipm_interfaces::model;

namespace {

// "std_msgs::msg::Header" -> {"std_msgs", "msg", "Header"}
std::vector<std::string> split_name(const std::string& full) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t p; (p = full.find("::", start)) != std::string::npos; start = p + 2) parts.push_back(full.substr(start, p - start));
  parts.push_back(full.substr(start));
  return parts;
}

const Message& lookup(const Messages& all, const std::string& name) {
  auto it = all.find(name);
  if (it == all.end()) throw std::runtime_error("message '" + name + "' is used but not defined");
  return *it->second;
}

std::string ros_type(const TypeRef& t) {
  if (t.kind == Primitive::Struct) {
    const auto p = split_name(t.struct_name);
    return p.front() + "/" + p.back();
  }
  std::string s = ros_primitive_name(t.kind);
  if (t.string_bound) s += "<=" + std::to_string(t.string_bound);
  return s;
}

// A .msg default or constant value: strings keep their quotes, integers lose C++'s suffixes.
std::string ros_value(const std::string& cxx_literal) {
  std::string v = cxx_literal;
  if (!v.empty() && v.front() != '"') {
    if (v.front() == '(') return "-9223372036854775808";
    while (!v.empty() && (v.back() == 'L' || v.back() == 'U' || v.back() == 'f')) v.pop_back();
  }
  return v;
}

// rosbag2's order: each type's dependencies sorted by "pkg/Name", depth first, each at its first encounter.
void each_dependency(const Message& m, const Messages& all, std::set<std::string>& seen,
                     const std::function<void(const Message&)>& f) {
  std::map<std::string, const Message*> direct;
  for (const Field& field : m.fields) {
    if (field.type.kind != Primitive::Struct) continue;
    const Message& dep = lookup(all, field.type.struct_name);
    direct[dep.package + "/" + dep.name] = &dep;
  }
  for (const auto& [name, dep] : direct) {
    if (!seen.insert(name).second) continue;
    f(*dep);
    each_dependency(*dep, all, seen, f);
  }
}

std::string idl_type(const TypeRef& t) {
  if (t.kind == Primitive::Struct) {
    const auto p = split_name(t.struct_name);
    return "::" + p[0] + "::" + p[1] + "::dds_::" + p[2] + "_";
  }
  std::string s = idl_primitive_name(t.kind);
  if (t.string_bound) s += "<" + std::to_string(t.string_bound) + ">";
  return s;
}

std::string idl_struct(const Message& m) {
  std::string out = "module " + m.package + " {\nmodule " + m.kind + " {\nmodule dds_ {\n";
  if (!m.constants.empty()) {
    out += "module " + m.name + "_Constants {\n";
    for (const Constant& c : m.constants)
      out += "const " + idl_type(c.type) + " " + c.name + " = " + ros_value(c.value) + ";\n";
    out += "};\n";
  }
  out += "@final\nstruct " + m.name + "_ {\n";
  for (const Field& f : m.fields) {
    std::string type = idl_type(f.type);
    if (f.container == Container::Sequence)
      type = "sequence<" + type + (f.size ? ", " + std::to_string(f.size) : "") + ">";
    out += "  " + type + " " + f.name;
    if (f.container == Container::Array) out += "[" + std::to_string(f.size) + "]";
    out += ";\n";
  }
  return out + "};\n};\n};\n};\n";
}

}  // namespace

std::string msg_text(const Message& m) {
  std::string out;
  for (const Constant& c : m.constants) out += ros_type(c.type) + " " + c.name + "=" + ros_value(c.value) + "\n";
  if (!m.constants.empty() && !m.fields.empty()) out += "\n";
  for (const Field& f : m.fields) {
    out += ros_type(f.type);
    if (f.container == Container::Array) out += "[" + std::to_string(f.size) + "]";
    if (f.container == Container::Sequence) out += f.size ? "[<=" + std::to_string(f.size) + "]" : "[]";
    out += " " + f.name;
    if (f.default_value) out += " " + ros_value(*f.default_value);
    out += "\n";
  }
  return out;
}

std::string ros2msg_schema(const Message& m, const Messages& all) {
  std::string out = msg_text(m);
  std::set<std::string> seen;
  each_dependency(m, all, seen, [&](const Message& dep) {
    out += "\n" + std::string(80, '=') + "\nMSG: " + dep.package + "/" + dep.name + "\n" + msg_text(dep);
  });
  return out;
}

std::string omgidl_schema(const Message& m, const Messages& all) {
  // Dependencies first, deepest first, each once.
  std::vector<const Message*> order;
  std::set<std::string> seen;
  std::function<void(const Message&)> visit = [&](const Message& x) {
    for (const Field& f : x.fields)
      if (f.type.kind == Primitive::Struct && seen.insert(f.type.struct_name).second)
        visit(lookup(all, f.type.struct_name));
    order.push_back(&x);
  };
  visit(m);
  std::string out;
  for (const Message* x : order) out += idl_struct(*x) + "\n";
  return out;
}

}  // namespace gpipm_idlc
