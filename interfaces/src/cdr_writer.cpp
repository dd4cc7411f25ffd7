#include "gpipm_interfaces/cdr_writer.hpp"

#include <limits>

namespace gpipm_interfaces::detail {

uint32_t cdr_length(std::size_t n, const char* where) {
  if (n > std::numeric_limits<uint32_t>::max())
    throw CdrWriteError(std::string(where) + ": " + std::to_string(n) + " elements, more than CDR's 2^32-1");
  return static_cast<uint32_t>(n);
}

void check_bound(std::size_t size, std::size_t bound, const char* where) {
  if (size > bound)
    throw CdrWriteError(std::string(where) + ": " + std::to_string(size) + " elements, more than its bound of " +
                        std::to_string(bound));
}

}  // namespace gpipm_interfaces::detail
