#pragma once
// The host's byte order, which decides whether stored values need swapping.
#include <cstdint>
#include <cstring>

namespace gpipm::bag::detail {

inline bool host_is_little_endian() {
  const std::uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

}  // namespace gpipm::bag::detail
