#pragma once
// A recorded sorting session replayed through perception, classification, the scene model and a coordinator
// that only follows (bringup/sorting_replay.launch.yaml), as the demo tests check it.
#include <string>
#include <vector>

namespace gpipm::system_tests {

// Plays `session`'s views, camera poses, actions and results at half speed into the replay launched with
// `launch_args` (model:=, codebook:=, record:=, ...), checks (gtest) that every view the session decided on got a
// decision in the replay and that the replay ended cleanly, and sets `compare` to `gpipm sort compare SESSION
// REPLAY`'s output. Half speed: each action must reach the replay's scene model after the view it was decided on,
// even when the replay's chain is slower.
void replay_session(const std::string& session, const std::string& replay, const std::vector<std::string>& launch_args,
                    std::string& compare);

}  // namespace gpipm::system_tests
