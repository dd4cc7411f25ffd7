// The declared parameters of one node, with the overrides (files, launch, command line) that
// configure it. Thread-safe.
#pragma once

#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gpipm/parameter_file.hpp"
#include "gpipm/parameter_value.hpp"

namespace gpipm {

struct ParameterDescriptor {
  std::string name;
  ParameterType type = ParameterType::NotSet;  // NotSet: declared without a type (accepts any)
  std::string description;
  bool read_only = false;
  std::string source;  // where the current value came from: "default", an override's source,
                       // or "set"
};

class ParameterStore {
 public:
  // Called by set() before a change is applied; return an empty string to accept, or the
  // reason for refusing (set() then throws ParameterError with it). Runs without the store's
  // lock held, so it may call get().
  using Validator =
      std::function<std::string(const std::string& name, const ParameterValue& value)>;

  // `overrides` in increasing precedence: for a name given more than once the last one wins
  // (so pass file overrides first, then launch overrides, then the command line).
  ParameterStore(std::string node_fqn, std::vector<ParameterOverride> overrides);

  ParameterStore(const ParameterStore&) = delete;
  ParameterStore& operator=(const ParameterStore&) = delete;

  const std::string& node_fqn() const { return node_fqn_; }

  // Declares `name` with the type of `default_value` and returns its value: the override when
  // one exists, else the default. The override must have the declared type (an integer is
  // accepted for a double, an integer array for a double array, an empty array for any array
  // type); a default that is not set accepts any type. Throws ParameterTypeError on a mismatch
  // ("parameter 'x' of node /a/b from file.yaml:7 is a string, declared as double") and
  // ParameterError when `name` is already declared or empty.
  ParameterValue declare(const std::string& name, const ParameterValue& default_value,
                         const std::string& description, bool read_only = false);

  // Throws ParameterError naming the node and the closest declared names when undeclared.
  ParameterValue get(const std::string& name) const;
  bool has(const std::string& name) const;

  // Type-checked like declare(); refuses read-only parameters and values the validator rejects.
  void set(const std::string& name, const ParameterValue& value);

  // Descriptors of the parameters equal to `prefix` or below it ("filter" lists "filter" and
  // "filter.leaf", not "filtering"), sorted by name. An empty prefix lists everything.
  std::vector<ParameterDescriptor> list(const std::string& prefix = "") const;

  void set_validator(Validator validator);

  // Overrides that no declare() consumed (after precedence: a shadowed override is not listed).
  std::vector<ParameterOverride> unused_overrides() const;

  // Throws ParameterError listing every unused override that was addressed to this node
  // specifically ("unknown parameter 'rat' for node /sensor (config/sim.params.yaml:4); declared:
  // rate, scene; did you mean 'rate'?"). Overrides from patterns that end in a wildcard ("/**",
  // "/ns/*") are addressed to nodes of every kind and are not reported; "/**/sensor" names its node
  // and is.
  void check_no_unused_overrides() const;

  // The value converted to `declared`, or nullopt when its type is not acceptable (the rules of
  // declare()).
  static std::optional<ParameterValue> coerce(const ParameterValue& value, ParameterType declared);

 private:
  struct Entry {
    ParameterValue value;
    ParameterType type;
    std::string description;
    bool read_only;
    std::string source;
  };

  std::string declared_names_locked() const;
  // "<separator>did you mean 'rate'?" for declared names close to `name`, or "".
  std::string suggestion_locked(const std::string& name, const char* separator) const;

  const std::string node_fqn_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> declared_;
  std::vector<ParameterOverride> overrides_;  // one per name, in first-given order
  std::map<std::string, std::size_t> override_index_;
  std::set<std::string> consumed_;
  Validator validator_;
};

}  // namespace gpipm
