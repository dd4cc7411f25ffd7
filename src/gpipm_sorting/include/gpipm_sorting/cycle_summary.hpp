#pragma once
// One cycle of a sorting session told the way a reader of its picture wants it: which action, on which track and
// object, how it went and why the policy chose it; and a session's actions counted by kind.
#include <string>

#include "gpipm_sorting/sorting_session.hpp"

namespace gpipm::sorting {

// How a cycle's action went. `done`: executed and not judged (an isolation, a look, or a sort whose object's
// category is unknown, as in a recording without the simulator's world).
enum class CycleOutcome { right_bin, wrong_bin, set_aside, refused, corrected, done, none };
CycleOutcome cycle_outcome(const CycleRecord& cycle);
// A word or two for it: "right bin", "refused", "isolated", "seen again", ...; empty for a cycle without action.
std::string outcome_name(const CycleRecord& cycle);

// "sort track 4 (object 7, mug) into the bowl bin: wrong bin  | why: confidence 0.93 >= threshold 0.8": what
// was done, on what, how it went; and why, the policy's reason (empty for a cycle without an action, whose
// reason is what it says).
std::string cycle_what(const CycleRecord& cycle);
std::string cycle_why(const CycleRecord& cycle);
std::string cycle_line(const CycleRecord& cycle);

// The actions the policy chose (a refused one counts: it took its cycle), over the objects on the table.
struct ActionCounts {
  int sorts = 0, isolations = 0, looks = 0, refused = 0, corrected = 0;
  int actions() const { return sorts + isolations + looks; }
};
ActionCounts count_actions(const SessionResult& session);

}  // namespace gpipm::sorting
