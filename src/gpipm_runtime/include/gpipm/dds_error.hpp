#pragma once
// Every failing Cyclone DDS call becomes a DdsError that spells out the return code and what we were doing.
#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace gpipm {

class DdsError : public std::runtime_error {
 public:
  DdsError(dds_return_t code, const std::string& what);
  dds_return_t code() const noexcept { return code_; }

 private:
  dds_return_t code_;
};

// Returns rc when it is not an error, otherwise throws DdsError("<what>: <DDS_RETCODE_...>").
dds_return_t dds_check(dds_return_t rc, const std::string& what);

// Entity-creating calls return a handle or a negative error code.
inline dds_entity_t dds_check_entity(dds_entity_t e, const std::string& what) {
  return static_cast<dds_entity_t>(dds_check(e, what));
}

}  // namespace gpipm
