#pragma once
// A sorting session as one picture: per cycle, the confidence of every object on the table (dots) and the action
// taken (a green bar for a sort into the right bin, red for a wrong bin, blue for an isolation, grey for a refused
// or empty cycle), with the session's score in the title.
#include <string>

#include "gpipm_sorting/sorting_session.hpp"

namespace gpipm::sorting {

// Throws std::runtime_error naming the path when it cannot be written.
void write_session_png(const SessionResult& session, const std::string& path, double confidence_threshold);

}  // namespace gpipm::sorting
