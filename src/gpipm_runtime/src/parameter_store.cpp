#include "gpipm/parameter_store.hpp"

#include <algorithm>
#include <utility>

#include "gpipm/suggestion.hpp"

namespace gpipm {

namespace {

std::string from_source(const std::string& source) {
  return source.empty() ? std::string() : " from " + source;
}

}  // namespace

ParameterStore::ParameterStore(std::string node_fqn, std::vector<ParameterOverride> overrides)
    : node_fqn_(std::move(node_fqn)) {
  for (ParameterOverride& o : overrides) {
    auto it = override_index_.find(o.name);
    if (it == override_index_.end()) {
      override_index_.emplace(o.name, overrides_.size());
      overrides_.push_back(std::move(o));
    } else {
      overrides_[it->second] = std::move(o);
    }
  }
}

std::optional<ParameterValue> ParameterStore::coerce(const ParameterValue& value,
                                                     ParameterType declared) {
  const ParameterType actual = value.type();
  if (declared == ParameterType::NotSet || actual == declared) return value;
  if (declared == ParameterType::Double && actual == ParameterType::Integer) {
    return ParameterValue(value.get<double>());
  }
  if (declared == ParameterType::DoubleArray && actual == ParameterType::IntegerArray) {
    return ParameterValue(value.get<std::vector<double>>());
  }
  if (is_array(declared) && value.is_empty_array()) {
    // An empty array has no element type: give it the declared one.
    switch (declared) {
      case ParameterType::ByteArray: return ParameterValue(std::vector<std::uint8_t>{});
      case ParameterType::BoolArray: return ParameterValue(std::vector<bool>{});
      case ParameterType::IntegerArray: return ParameterValue(std::vector<std::int64_t>{});
      case ParameterType::DoubleArray: return ParameterValue(std::vector<double>{});
      default: return ParameterValue(std::vector<std::string>{});
    }
  }
  return std::nullopt;
}

ParameterValue ParameterStore::declare(const std::string& name, const ParameterValue& default_value,
                                       const std::string& description, bool read_only) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (name.empty()) throw ParameterError("node " + node_fqn_ + ": empty parameter name");
  if (declared_.count(name) != 0) {
    throw ParameterError("parameter '" + name + "' of node " + node_fqn_ + " is already declared");
  }
  Entry entry{default_value, default_value.type(), description, read_only, "default"};
  auto it = override_index_.find(name);
  if (it != override_index_.end()) {
    const ParameterOverride& o = overrides_[it->second];
    std::optional<ParameterValue> value = coerce(o.value, entry.type);
    if (!value) {
      throw ParameterTypeError("parameter '" + name + "' of node " + node_fqn_ +
                               from_source(o.source) + " is " + with_article(o.value.type()) +
                               ", declared as " + to_string(entry.type) +
                               " (value: " + o.value.to_string() + ")");
    }
    entry.value = std::move(*value);
    entry.source = o.source;
    consumed_.insert(name);
  }
  ParameterValue result = entry.value;
  declared_.emplace(name, std::move(entry));
  return result;
}

std::string ParameterStore::declared_names_locked() const {
  if (declared_.empty()) return "(none)";
  std::string names;
  for (const auto& [name, entry] : declared_) {
    if (!names.empty()) names += ", ";
    names += name;
  }
  return names;
}

std::string ParameterStore::suggestion_locked(const std::string& name,
                                              const char* separator) const {
  std::vector<std::string> names;
  for (const auto& [declared, entry] : declared_) names.push_back(declared);
  const std::string suggestion = did_you_mean(name, names);
  return suggestion.empty() ? suggestion : separator + suggestion;
}

ParameterValue ParameterStore::get(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = declared_.find(name);
  if (it == declared_.end()) {
    throw ParameterError("node " + node_fqn_ + " has no declared parameter '" + name + "'" +
                         suggestion_locked(name, ", ") + "; declared: " + declared_names_locked());
  }
  return it->second.value;
}

bool ParameterStore::has(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return declared_.count(name) != 0;
}

void ParameterStore::set(const std::string& name, const ParameterValue& value) {
  Validator validator;
  ParameterValue coerced;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = declared_.find(name);
    if (it == declared_.end()) {
      throw ParameterError("cannot set parameter '" + name + "': node " + node_fqn_ +
                           " has no such declared parameter" + suggestion_locked(name, ", ") +
                           "; declared: " + declared_names_locked());
    }
    if (it->second.read_only) {
      throw ParameterError("parameter '" + name + "' of node " + node_fqn_ + " is read-only");
    }
    std::optional<ParameterValue> converted = coerce(value, it->second.type);
    if (!converted) {
      throw ParameterTypeError("cannot set parameter '" + name + "' of node " + node_fqn_ + " to " +
                               with_article(value.type()) + " (" + value.to_string() +
                               "), declared as " + to_string(it->second.type));
    }
    coerced = std::move(*converted);
    validator = validator_;
  }
  if (validator) {
    const std::string reason = validator(name, coerced);
    if (!reason.empty()) {
      throw ParameterError("parameter '" + name + "' of node " + node_fqn_ + " refused value " +
                           coerced.to_string() + ": " + reason);
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  Entry& entry = declared_.at(name);
  entry.value = std::move(coerced);
  entry.source = "set";
}

std::vector<ParameterDescriptor> ParameterStore::list(const std::string& prefix) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ParameterDescriptor> result;
  for (const auto& [name, entry] : declared_) {
    const bool below = prefix.empty() || name == prefix ||
                       (name.size() > prefix.size() &&
                        name.compare(0, prefix.size(), prefix) == 0 && name[prefix.size()] == '.');
    if (!below) continue;
    result.push_back({name, entry.type, entry.description, entry.read_only, entry.source});
  }
  return result;
}

void ParameterStore::set_validator(Validator validator) {
  std::lock_guard<std::mutex> lock(mutex_);
  validator_ = std::move(validator);
}

std::vector<ParameterOverride> ParameterStore::unused_overrides() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ParameterOverride> unused;
  for (const ParameterOverride& o : overrides_) {
    if (consumed_.count(o.name) == 0) unused.push_back(o);
  }
  return unused;
}

void ParameterStore::check_no_unused_overrides() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string message;
  for (const ParameterOverride& o : overrides_) {
    if (o.wildcard || consumed_.count(o.name) != 0) continue;
    if (!message.empty()) message += "\n";
    message += "unknown parameter '" + o.name + "' for node " + node_fqn_ + " (" +
               (o.source.empty() ? std::string("unknown source") : o.source) +
               "); declared: " + declared_names_locked() + suggestion_locked(o.name, "; ");
  }
  if (!message.empty()) throw ParameterError(message);
}

}  // namespace gpipm
