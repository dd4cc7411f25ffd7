#pragma once
// `gpipm sort compare ORIGINAL.mcap REPLAY.mcap`: whether a replayed session (its recorded views played back
// through perception, classification, the scene model and a following coordinator) took the same decisions as
// the original. Decisions are matched by the stamp of the view they were made on. Exit code 0 when every one
// was reproduced, 1 otherwise (like diff).
#include <string>
#include <vector>

namespace gpipm::sorting {

int compare_command(const std::vector<std::string>& args);

}  // namespace gpipm::sorting
