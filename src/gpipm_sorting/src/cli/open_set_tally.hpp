#pragma once
// `gpipm sort evaluate --unseen A,B,C`: the classifiers are trained without those categories, the worlds still
// hold every category. What is counted per policy: where the known and the unseen objects went.
#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "gpipm_learning/dataset.hpp"
#include "gpipm_sim/world.hpp"
#include "gpipm_sorting/sorting_session.hpp"

namespace gpipm::sorting {

struct OpenSetTally {
  std::size_t known = 0, known_right = 0, known_set_aside = 0, known_wrong = 0;
  std::size_t unseen = 0, unseen_set_aside = 0, unseen_wrong = 0;
  std::size_t wrong_total() const { return known_wrong + unseen_wrong; }
  // Adds one session on `world` (as it was at the start).
  void add(const sim::World& world, const SessionResult& session, const std::set<std::string>& unseen_categories);
};

// `data` without the examples and classes of `categories`. Throws std::invalid_argument naming `option` and the
// category when one is not a class of `data`, or when fewer than two classes would remain.
gpipm::learning::Dataset without_categories(const gpipm::learning::Dataset& data, const std::vector<std::string>& categories,
                                           const std::string& option);

// The table, one row per (policy label, tally), in that order.
void print_open_set_table(const std::vector<std::pair<std::string, OpenSetTally>>& rows);

}  // namespace gpipm::sorting
