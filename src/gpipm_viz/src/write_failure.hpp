#pragma once
// The message of a failed file write: the path, and the likely cause when it can be told.
#include <string>

namespace gpipm::viz::detail {

// "cannot write <what> '<path>': <cause>", the cause being a missing directory, a directory in the way, or
// `detail` when given.
std::string write_failure(const std::string& what, const std::string& path, const std::string& detail = "");

}  // namespace gpipm::viz::detail
