#include "gpipm/dds_error.hpp"

namespace gpipm {

DdsError::DdsError(dds_return_t code, const std::string& what)
    : std::runtime_error(what + ": " + dds_strretcode(code) + " (" + std::to_string(code) + ")"), code_(code) {}

dds_return_t dds_check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw DdsError(rc, what);
  return rc;
}

}  // namespace gpipm
