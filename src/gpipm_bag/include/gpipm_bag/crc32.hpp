#pragma once

#include <cstddef>
#include <cstdint>

namespace gpipm::bag {

// CRC-32 as MCAP uses it (IEEE 802.3, reflected polynomial 0xEDB88320, initial value and final xor
// 0xFFFFFFFF), computed incrementally so large records can be checksummed while they are produced.
class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  std::uint32_t value() const { return state_ ^ 0xFFFFFFFFu; }
  void reset() { state_ = 0xFFFFFFFFu; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

// CRC-32 of one buffer.
std::uint32_t crc32(const void* data, std::size_t size);

}  // namespace gpipm::bag
