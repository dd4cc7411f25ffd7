#pragma once
// Unknown keys in a YAML mapping are errors, not silently ignored: a misspelt optional key would otherwise quietly
// fall back to its default. (Private: yaml-cpp is not part of the library's interface.)
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/nearest_name.hpp"

namespace gpipm::calibration {

// Throws "<where>: unknown key 'k' (line n); did you mean 'x'? (known: a, b, c)" for the first key of `map` not in
// `known`. Nodes that are not mappings are left to the caller's own checks.
inline void reject_unknown_keys(const YAML::Node& map, const std::vector<std::string>& known,
                                const std::string& where) {
  if (!map.IsMap()) return;
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string message = where + ": unknown key '" + key + "' (line " + std::to_string(entry.first.Mark().line + 1) +
                          ")";
    const std::string guess = nearest_name(key, known);
    if (!guess.empty()) message += "; did you mean '" + guess + "'?";
    message += " (known:";
    for (size_t i = 0; i < known.size(); ++i) message += (i ? ", " : " ") + known[i];
    throw CalibrationError(message + ")");
  }
}

}  // namespace gpipm::calibration
