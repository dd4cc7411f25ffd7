#pragma once
#include <cstddef>
#include <cstdint>

namespace gpipm::bag {

// CRC-32 as MCAP uses it (IEEE 802.3, reflected polynomial 0xEDB88320, initial value and final xor
// 0xFFFFFFFF), computed incrementally so large records can be checksummed while they are produced.
// zlib computes it (its braided loop runs at ~5 GB/s here, 2.7x a slicing-by-8 table), and can
// append a block whose CRC is already known without reading the block again.
class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  // As update() over a block of `block_size` bytes whose own CRC-32 is `block_crc`.
  void append(std::uint32_t block_crc, std::size_t block_size);
  std::uint32_t value() const { return crc_; }
  void reset() { crc_ = 0; }

 private:
  std::uint32_t crc_ = 0;
};

// CRC-32 of one buffer.
std::uint32_t crc32(const void* data, std::size_t size);

}  // namespace gpipm::bag
