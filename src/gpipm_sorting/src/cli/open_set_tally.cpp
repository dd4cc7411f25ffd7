#include "open_set_tally.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "gpipm_learning/open_set.hpp"

namespace gpipm::sorting {

void OpenSetTally::add(const sim::World& world, const SessionResult& session, const std::set<std::string>& unseen_categories) {
  for (const sim::WorldObject& o : world.objects) (unseen_categories.count(o.model.category) ? unseen : known)++;
  for (const CycleRecord& c : session.cycles) {
    if (!c.executed || c.decision.kind != Decision::Kind::sort) continue;
    const bool is_unseen = unseen_categories.count(c.true_category) > 0;
    const bool aside = c.bin == gpipm::learning::kUnknownClass;
    if (is_unseen) (aside ? unseen_set_aside : unseen_wrong)++;
    else if (aside) known_set_aside++;
    else (c.correct ? known_right : known_wrong)++;
  }
}

gpipm::learning::Dataset without_categories(const gpipm::learning::Dataset& data, const std::vector<std::string>& categories,
                                           const std::string& option) {
  const auto& names = data.class_names;
  for (const std::string& c : categories)
    if (std::find(names.begin(), names.end(), c) == names.end())
      throw std::invalid_argument(option + ": '" + c + "' is not a category of " + data.source);
  std::vector<int> index(names.size(), -1);
  gpipm::learning::Dataset kept;
  for (std::size_t c = 0; c < names.size(); ++c)
    if (std::find(categories.begin(), categories.end(), names[c]) == categories.end()) {
      index[c] = static_cast<int>(kept.class_names.size());
      kept.class_names.push_back(names[c]);
    }
  if (kept.class_names.size() < 2)
    throw std::invalid_argument(option + " leaves " + std::to_string(kept.class_names.size()) + " of the " +
                                std::to_string(names.size()) + " categories of " + data.source + " to train on; need 2");
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < data.size(); ++i)
    if (index[static_cast<std::size_t>(data.labels[i])] >= 0) rows.push_back(i);
  const std::vector<std::string> classes = kept.class_names;
  kept = data.subset(rows);
  kept.class_names = classes;
  for (int& l : kept.labels) l = index[static_cast<std::size_t>(l)];
  return kept;
}

namespace {
double share(std::size_t part, std::size_t whole) { return whole ? 100.0 * double(part) / double(whole) : 0.0; }
}  // namespace

void print_open_set_table(const std::vector<std::pair<std::string, OpenSetTally>>& rows) {
  std::printf("\n| policy | known objects | known right bin | known set aside | known wrong bin | unseen objects "
              "| unseen set aside | unseen wrong bin | wrong bins in total |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [name, t] : rows)
    std::printf("| %s | %zu | %zu (%.1f %%) | %zu (%.1f %%) | %zu (%.1f %%) | %zu | %zu (%.1f %%) | %zu (%.1f %%) | %zu |\n",
                name.c_str(), t.known, t.known_right, share(t.known_right, t.known), t.known_set_aside,
                share(t.known_set_aside, t.known), t.known_wrong, share(t.known_wrong, t.known), t.unseen,
                t.unseen_set_aside, share(t.unseen_set_aside, t.unseen), t.unseen_wrong, share(t.unseen_wrong, t.unseen),
                t.wrong_total());
}

}  // namespace gpipm::sorting
