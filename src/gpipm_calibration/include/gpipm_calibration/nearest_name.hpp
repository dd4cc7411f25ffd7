#pragma once
// "Did you mean" for misspelt keys: the closest known name by edit distance.
#include <string>
#include <vector>

namespace gpipm::calibration {

// Levenshtein distance (insertions, deletions, substitutions).
size_t edit_distance(const std::string& a, const std::string& b);

// The candidate closest to name, or "" when none is within max(2, |name| / 3) edits (a guess that far off would
// mislead more than help).
std::string nearest_name(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace gpipm::calibration
