#pragma once
// "did you mean ...?" for a misspelt name: the known names within a few edits of it.
#include <string>
#include <vector>

namespace gpipm {

// Levenshtein distance (insertions, deletions, substitutions).
std::size_t edit_distance(const std::string& a, const std::string& b);

// "did you mean 'rate'?" (up to three names, closest first) for candidates within max(2, |name|/3)
// edits of `name`, or "" when none is that close.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace gpipm
