#pragma once
// `gpipm sort evaluate --operator-corrects`: did the robot learn? Per category, the robot's own sorts (the bin
// its classifier chose, not one the operator had named for that object) split by how many mistakes with that
// category the session had made before: fewer than `after` or at least `after`. A mistake is a sort into a wrong
// bin, refused and corrected by the operator or (without corrections) executed, so runs with and without
// corrections are split the same way and compare like for like.
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gpipm_sorting/sorting_session.hpp"

namespace gpipm::sorting {

struct CorrectionTally {
  struct Counts {
    std::size_t right = 0, total = 0;
  };
  int after = 3;
  std::map<std::string, std::array<Counts, 2>> by_category;  // [0]: before the after-th mistake, [1]: from it on
  int corrections = 0, views_learnt = 0, sessions = 0;
  void add(const SessionResult& session);
};

// `categories` (e.g. --mix's weighted ones; empty: every category seen), one row per (policy, category).
void print_correction_table(const std::vector<std::pair<std::string, CorrectionTally>>& rows,
                            const std::vector<std::string>& categories);

// "cup=6,bowl=2" -> weights; throws std::invalid_argument naming `option` and the item that is not NAME=W, W > 0.
std::map<std::string, double> parse_category_weights(const std::string& text, const std::string& option);

}  // namespace gpipm::sorting
