#pragma once
// What the SortingCoordinator reads of a scene state for the policy, and the message fields it writes.
#include <gpipm_interfaces/msg/cycle_report.hpp>
#include <gpipm_interfaces/msg/scene_state.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "gpipm_sorting/policy.hpp"

namespace gpipm::sorting {

// The tracks on the table with a class belief, as the policy sees them, and what the report keeps of each.
struct TableView {
  std::vector<TrackView> tracks;  // the loop fills in their isolations and looks
  std::vector<gpipm_interfaces::msg::ClassHypothesis> hypotheses;
  std::vector<std::string> class_names;                             // of the first track with a belief
  std::map<std::uint32_t, geometry_msgs::msg::Point> positions;     // every track's, for an action's target
};

// `leave_out`: tracks not offered (refused as phantoms).
TableView table_view(const gpipm_interfaces::msg::SceneState& s, const std::function<bool(std::uint32_t)>& leave_out);

std::uint8_t action_kind(Decision::Kind kind);  // SortingAction::SORT, ISOLATE, LOOK_AGAIN or NONE
const char* action_verb(Decision::Kind kind);   // for the log: "sort", "isolate", "look again at"
gpipm_interfaces::msg::StageTiming timing(const char* stage, std::chrono::steady_clock::duration d);

}  // namespace gpipm::sorting
