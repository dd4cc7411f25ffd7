#include "correction_tally.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gpipm::sorting {

void CorrectionTally::add(const SessionResult& session) {
  std::map<std::string, int> mistakes;
  for (const CycleRecord& c : session.cycles) {
    if (c.decision.kind != Decision::Kind::sort || c.object_id == 0) continue;
    const bool attempted = c.executed || !c.corrected_to.empty();
    if (!attempted || c.operator_label) continue;
    const bool right = c.bin == c.true_category;
    Counts& counts = by_category[c.true_category][mistakes[c.true_category] >= after ? 1 : 0];
    ++counts.total;
    if (right) ++counts.right;
    else ++mistakes[c.true_category];
  }
  corrections += session.corrections;
  views_learnt += session.views_learnt;
  ++sessions;
}

namespace {
std::string share(const CorrectionTally::Counts& c) {
  if (c.total == 0) return "-";
  char s[64];
  std::snprintf(s, sizeof s, "%zu / %zu (%.1f %%)", c.right, c.total, 100.0 * double(c.right) / double(c.total));
  return s;
}
}  // namespace

void print_correction_table(const std::vector<std::pair<std::string, CorrectionTally>>& rows,
                            const std::vector<std::string>& categories) {
  if (rows.empty()) return;
  const int after = rows.front().second.after;
  std::printf("\nthe robot's own sorts per category, right bin / sorts, before and after the session's %d%s mistake "
              "with that category:\n\n", after, after == 1 ? "st" : after == 2 ? "nd" : after == 3 ? "rd" : "th");
  std::printf("| policy | category | before | after | corrections (views learnt) in all sessions |\n|---|---|---|---|---|\n");
  for (const auto& [policy, tally] : rows)
    for (const auto& [category, counts] : tally.by_category) {
      if (!categories.empty() && std::find(categories.begin(), categories.end(), category) == categories.end()) continue;
      std::printf("| %s | %s | %s | %s | %d (%d) |\n", policy.c_str(), category.c_str(), share(counts[0]).c_str(),
                  share(counts[1]).c_str(), tally.corrections, tally.views_learnt);
    }
}

std::map<std::string, double> parse_category_weights(const std::string& text, const std::string& option) {
  std::map<std::string, double> weights;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::size_t eq = item.find('=');
    double w = 0;
    std::size_t used = 0;
    try {
      if (eq != std::string::npos && eq > 0) w = std::stod(item.substr(eq + 1), &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (eq == std::string::npos || eq == 0 || used == 0 || used != item.size() - eq - 1 || !(w > 0) || !std::isfinite(w))
      throw std::invalid_argument(option + ": '" + item + "' is not CATEGORY=WEIGHT with a weight > 0");
    weights[item.substr(0, eq)] = w;
    start = end + 1;
  }
  return weights;
}

}  // namespace gpipm::sorting
