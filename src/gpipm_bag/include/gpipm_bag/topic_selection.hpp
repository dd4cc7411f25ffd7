#pragma once
// Which topics a recorder or player takes: every topic, a list of names, or a regular expression,
// minus the excluded ones.
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace gpipm::bag {

class TopicSelection {
 public:
  TopicSelection() = default;
  // Throws std::invalid_argument naming the expression when `include` or `exclude` is not a valid
  // ECMAScript regular expression.
  TopicSelection(std::vector<std::string> topics, const std::string& include, const std::string& exclude);

  // True when `topic` (a ROS-style name, "/a/b") is selected.
  bool selects(const std::string& topic) const;
  bool selects_everything() const { return topics_.empty() && !include_ && !exclude_; }
  const std::vector<std::string>& topics() const { return topics_; }

 private:
  std::vector<std::string> topics_;
  std::optional<std::regex> include_, exclude_;
};

}  // namespace gpipm::bag
