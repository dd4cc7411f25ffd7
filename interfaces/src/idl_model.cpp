#include "gpipm_interfaces/idl_model.hpp"

#include <map>
#include <set>
#include <string>

#include "gpipm_interfaces/idl_walk.h"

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

// What has no ROS 2 form is refused here, not in the walk: gpipm_bag's schema model reads it from foreign schemas.
const char* const kNoEnums = "enums are not supported; use integer constants in a <Struct>_Constants module";
const char* const kKeyless = "keys are not supported: ROS 2 messages are keyless";

class Builder {
 public:
  gpipm_idl_callbacks_t callbacks() {
    gpipm_idl_callbacks_t cb{};
    cb.context = this;
    cb.on_struct = [](void* c, const gpipm_idl_where_t* where, const char* file, const char* scope, const char* name,
                      const gpipm_idl_struct_info_t* info) {
      return static_cast<Builder*>(c)->on_struct(where->text, file, scope, name, *info);
    };
    cb.on_member = [](void* c, const gpipm_idl_where_t* where, const char* name, const gpipm_idl_type_t* type,
                      const gpipm_idl_member_info_t* info) {
      return static_cast<Builder*>(c)->on_member(where->text, name, *type, *info);
    };
    cb.on_enum = [](void* c, const gpipm_idl_where_t* where, const char*, const char*, uint32_t) {
      return static_cast<Builder*>(c)->refuse(where->text, kNoEnums);
    };
    cb.on_enumerator = [](void*, const gpipm_idl_where_t*, const char*, uint32_t) { return 0; };
    cb.on_constant = [](void* c, const gpipm_idl_where_t* where, const char* scope, const char* module,
                        const char* name, const gpipm_idl_type_t* type, const char* literal) {
      return static_cast<Builder*>(c)->on_constant(where->text, scope, module, name, *type, literal);
    };
    cb.on_error = [](void* c, const gpipm_idl_where_t* where, const char* message) {
      static_cast<Builder*>(c)->refuse(where->text, message);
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
  int refuse(const std::string& where, const std::string& message) {
    if (error_.empty()) error_ = where + ": error: " + message;
    return 1;
  }

  int on_struct(const char* where, const char* file, const char* scope, const char* name,
                const gpipm_idl_struct_info_t& info) {
    if (info.base_name) return refuse(where, "struct inheritance has no ROS 2 form");
    if (info.has_keylist) return refuse(where, kKeyless);
    Message m;
    if (!ros_name(scope, name, m.package, m.kind, m.name))
      return refuse(where, std::string("struct '") + name + "' must be inside two modules, package and kind " +
                               "(module pkg { module msg { struct " + name + " {...}; }; };), not '" + scope + "'");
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

  // A single (not array, not sequence) type.
  bool to_ref(const char* where, const gpipm_idl_type_t& t, TypeRef& out) {
    if (t.kind == GPIPM_IDL_ENUM) return !refuse(where, kNoEnums);
    if (t.kind == GPIPM_IDL_SEQUENCE) return !refuse(where, "a sequence of sequences has no ROS 2 form; wrap the inner one in a struct");
    if (t.kind == GPIPM_IDL_ARRAY) return !refuse(where, "multi-dimensional arrays (or arrays in a sequence) have no ROS 2 form");
    out.kind = static_cast<Primitive>(t.kind);
    out.string_bound = t.bound;
    if (out.kind != Primitive::Struct) return true;
    std::string package, kind, name;
    if (!ros_name(t.scope, t.name, package, kind, name))
      return !refuse(where, std::string("uses struct '") + t.name + "' outside module pkg::msg");
    out.struct_name = package + "::" + kind + "::" + name;
    return true;
  }

  int on_member(const char* where, const char* name, const gpipm_idl_type_t& type,
                const gpipm_idl_member_info_t& info) {
    if (info.key) return refuse(where, kKeyless);
    if (info.optional) return refuse(where, "@optional members have no ROS 2 form");
    Field f;
    f.name = name;
    f.where = where;
    const gpipm_idl_type_t* single = &type;
    if (type.kind == GPIPM_IDL_ARRAY || type.kind == GPIPM_IDL_SEQUENCE) {
      if (type.kind == GPIPM_IDL_ARRAY && type.element->kind == GPIPM_IDL_SEQUENCE)
        return refuse(where, "an array of sequences has no ROS 2 form");
      f.container = type.kind == GPIPM_IDL_ARRAY ? Container::Array : Container::Sequence;
      f.size = type.bound;
      single = type.element;
    }
    if (!to_ref(where, *single, f.type)) return 1;
    if (info.default_literal) {
      if (f.container != Container::None) return refuse(where, "@default on an array or sequence is not supported");
      f.default_value = info.default_literal;
    }
    messages_.back().fields.push_back(std::move(f));
    return 0;
  }

  int on_constant(const char* where, const char* scope, const char* module, const char* name,
                  const gpipm_idl_type_t& type, const char* literal) {
    const std::string mod = module;
    const std::string suffix = "_Constants";
    if (mod.size() <= suffix.size() || mod.compare(mod.size() - suffix.size(), suffix.size(), suffix) != 0)
      return refuse(where, "constants belong in a module named <Struct>_Constants beside the struct");
    Constant c;
    c.name = name;
    if (!to_ref(where, type, c.type)) return 1;
    if (c.type.kind == Primitive::Struct || c.type.kind == Primitive::WString)
      return refuse(where, "constants must be of a primitive type or string");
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
  if (gpipm_idl_walk_text(text.c_str(), &cb) != 0 || !b.error().empty()) throw IdlModelError(what + ": " + b.error());
  auto out = b.finish();
  if (!b.error().empty()) throw IdlModelError(what + ": " + b.error());
  return out;
}

}  // namespace gpipm_interfaces::model
