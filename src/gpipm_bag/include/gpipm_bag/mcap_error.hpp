#pragma once

#include <stdexcept>
#include <string>

namespace gpipm::bag {

// Every failure of the MCAP library: the message names the file, the operation and, for malformed
// input, the byte offset and what was expected there.
class McapError : public std::runtime_error {
 public:
  explicit McapError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace gpipm::bag
