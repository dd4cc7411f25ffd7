#include "gpipm_interfaces/idl_model.hpp"

#include <map>
#include <set>
#include <string>

#include "idl_walk.h"

namespace gpipm_interfaces::model {
namespace {

// ROS 2 names from a struct's modules: "sensor_msgs::msg" + "X", or rmw's "sensor_msgs::msg::dds_" + "X_".
bool ros_name(const std::string& scope, std::string name, std::string& package, std::string& kind, std::string& out) {
  std::string s = scope;
  const std::string dds = "::dds_";
  if (s.size() > dds.size() && s.compare(s.size() - dds.size(), dds.size(), dds) == 0 && name.size() > 1 &&
      name.back() == '_') {
    s.erase(s.size() - dds.size());
    name.pop_back();
  }
  const std::size_t sep = s.find("::");
  if (sep == std::string::npos || s.find("::", sep + 2) != std::string::npos) return false;
  package = s.substr(0, sep);
  kind = s.substr(sep + 2);
  out = name;
  return true;
}

class Builder {
 public:
  gpipm_idl_callbacks_t callbacks() {
    gpipm_idl_callbacks_t cb{};
    cb.context = this;
    cb.on_struct = [](void* c, const char* where, const char* file, const char* scope, const char* name) {
      return static_cast<Builder*>(c)->on_struct(where, file, scope, name);
    };
    cb.on_field = [](void* c, const char* where, const char* name, const gpipm_idl_type_t* type, int container,
                     uint32_t size, const char* def) {
      return static_cast<Builder*>(c)->on_field(where, name, *type, container, size, def);
    };
    cb.on_constant = [](void* c, const char* where, const char* scope, const char* module, const char* name,
                        const gpipm_idl_type_t* type, const char* literal) {
      return static_cast<Builder*>(c)->on_constant(where, scope, module, name, *type, literal);
    };
    cb.on_error = [](void* c, const char* where, const char* message) {
      static_cast<Builder*>(c)->error_ = std::string(where) + ": error: " + message;
    };
    return cb;
  }

  const std::string& error() const { return error_; }

  // Constants attached to their structs; every message after the messages it uses.
  std::vector<Message> finish() {
    for (auto& [key, list] : constants_) {
      auto it = index_.find(key);
      if (it == index_.end()) {
        error_ = constant_where_[key] + ": error: constants module for '" + key + "', but no such struct beside it";
        return {};
      }
      messages_[it->second].constants = list;
    }
    std::vector<Message> out;
    std::set<std::string> done;
    for (const Message& m : messages_) order(m, done, out);
    return out;
  }

 private:
  int on_struct(const char* where, const char* file, const char* scope, const char* name) {
    Message m;
    if (!ros_name(scope, name, m.package, m.kind, m.name)) {
      error_ = std::string(where) + ": error: struct '" + name + "' must be inside two modules, package and kind " +
               "(module pkg { module msg { struct " + name + " {...}; }; };), not '" + scope + "'";
      return 1;
    }
    m.source = file;
    // Relative to the IDL root: "sensor_msgs/msg/PointCloud2.idl".
    const std::string marker = "/" + m.package + "/" + m.kind + "/";
    const std::size_t at = m.source.rfind(marker);
    if (at != std::string::npos) m.source.erase(0, at + 1);
    index_[std::string(scope) + "::" + name] = messages_.size();
    index_[m.full_name()] = messages_.size();
    messages_.push_back(std::move(m));
    return 0;
  }

  bool to_ref(const char* where, const gpipm_idl_type_t& t, TypeRef& out) {
    out.kind = static_cast<Primitive>(t.kind);
    out.string_bound = t.string_bound;
    if (out.kind != Primitive::Struct) return true;
    std::string package, kind, name;
    if (!ros_name(t.struct_scope, t.struct_name, package, kind, name)) {
      error_ = std::string(where) + ": error: uses struct '" + t.struct_name + "' outside module pkg::msg";
      return false;
    }
    out.struct_name = package + "::" + kind + "::" + name;
    return true;
  }

  int on_field(const char* where, const char* name, const gpipm_idl_type_t& type, int container, uint32_t size,
               const char* def) {
    Field f;
    f.name = name;
    f.where = where;
    if (!to_ref(where, type, f.type)) return 1;
    f.container = container == GPIPM_IDL_ARRAY ? Container::Array
                  : container == GPIPM_IDL_SEQUENCE ? Container::Sequence : Container::None;
    f.size = size;
    if (def) f.default_value = def;
    messages_.back().fields.push_back(std::move(f));
    return 0;
  }

  int on_constant(const char* where, const char* scope, const char* module, const char* name,
                  const gpipm_idl_type_t& type, const char* literal) {
    const std::string mod = module;
    const std::string suffix = "_Constants";
    if (mod.size() <= suffix.size() || mod.compare(mod.size() - suffix.size(), suffix.size(), suffix) != 0) {
      error_ = std::string(where) + ": error: constants belong in a module named <Struct>_Constants beside the struct";
      return 1;
    }
    Constant c;
    c.name = name;
    if (!to_ref(where, type, c.type)) return 1;
    if (c.type.kind == Primitive::Struct || c.type.kind == Primitive::WString) {
      error_ = std::string(where) + ": error: constants must be of a primitive type or string";
      return 1;
    }
    c.value = literal;
    // scope is "pkg::msg::X_Constants"; the struct is "pkg::msg::X"
    std::string s = scope;
    s.erase(s.size() - mod.size());
    std::string key = s + mod.substr(0, mod.size() - suffix.size());
    // Beside rmw's DDS names the struct is X_ in module dds_, its constants module still X_Constants.
    const std::string dds = "::dds_::";
    if (s.size() >= dds.size() && s.compare(s.size() - dds.size(), dds.size(), dds) == 0) key += "_";
    constants_[key].push_back(std::move(c));
    constant_where_[key] = where;
    return 0;
  }

  void order(const Message& m, std::set<std::string>& done, std::vector<Message>& out) {
    if (!done.insert(m.full_name()).second) return;
    for (const Field& f : m.fields) {
      if (f.type.kind != Primitive::Struct) continue;
      auto it = index_.find(f.type.struct_name);
      if (it != index_.end()) order(messages_[it->second], done, out);
    }
    out.push_back(m);
  }

  std::vector<Message> messages_;
  std::map<std::string, std::size_t> index_;
  std::map<std::string, std::vector<Constant>> constants_;
  std::map<std::string, std::string> constant_where_;
  std::string error_;
};

}  // namespace

std::vector<Message> messages_from_idl(const idl_pstate* pstate) {
  Builder b;
  const gpipm_idl_callbacks_t cb = b.callbacks();
  if (gpipm_idl_walk(pstate, &cb) != 0 || !b.error().empty()) throw IdlModelError(b.error());
  auto out = b.finish();
  if (!b.error().empty()) throw IdlModelError(b.error());
  return out;
}

std::vector<Message> messages_from_idl_text(const std::string& text, const std::string& what) {
  Builder b;
  const gpipm_idl_callbacks_t cb = b.callbacks();
  const int rc = gpipm_idl_walk_text(text.c_str(), &cb);
  if (rc < 0) throw IdlModelError(what + ": the IDL does not parse");
  if (rc != 0 || !b.error().empty()) throw IdlModelError(what + ": " + b.error());
  auto out = b.finish();
  if (!b.error().empty()) throw IdlModelError(what + ": " + b.error());
  return out;
}

}  // namespace gpipm_interfaces::model
