#include "gpipm_bag/topic_selection.hpp"

#include <algorithm>
#include <stdexcept>

namespace gpipm::bag {
namespace {

std::optional<std::regex> compile(const std::string& expression, const char* what) {
  if (expression.empty()) return std::nullopt;
  try {
    return std::regex(expression, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument(std::string(what) + " '" + expression + "' is not a valid regular expression: " +
                                e.what());
  }
}

}  // namespace

TopicSelection::TopicSelection(std::vector<std::string> topics, const std::string& include,
                               const std::string& exclude)
    : topics_(std::move(topics)), include_(compile(include, "--regex")), exclude_(compile(exclude, "--exclude")) {}

bool TopicSelection::selects(const std::string& topic) const {
  if (exclude_ && std::regex_search(topic, *exclude_)) return false;
  const bool listed = std::find(topics_.begin(), topics_.end(), topic) != topics_.end();
  if (listed) return true;
  if (include_) return std::regex_search(topic, *include_);
  return topics_.empty();
}

}  // namespace gpipm::bag
