#pragma once
// `gpipm sort report SESSION.mcap [--png FILE]`: what a recorded sorting session did, read back from its
// recording: objects, cycles, actions, objects in the right bin (from the simulator's world, when recorded),
// time per cycle; optionally the session as a PNG.
#include <string>
#include <vector>

namespace gpipm::sorting {

int report_command(const std::vector<std::string>& args);

}  // namespace gpipm::sorting
