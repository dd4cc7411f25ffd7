#include "gpipm/suggestion.hpp"

#include <algorithm>
#include <utility>

namespace gpipm {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& candidates) {
  const std::size_t threshold = std::max<std::size_t>(2, name.size() / 3);
  std::vector<std::pair<std::size_t, std::string>> close;
  for (const std::string& candidate : candidates) {
    const std::size_t d = edit_distance(name, candidate);
    if (d <= threshold) close.emplace_back(d, candidate);
  }
  if (close.empty()) return "";
  std::sort(close.begin(), close.end());
  std::string text = "did you mean ";
  for (std::size_t i = 0; i < close.size() && i < 3; ++i) {
    if (i > 0) text += " or ";
    text += "'" + close[i].second + "'";
  }
  return text + "?";
}

}  // namespace gpipm
