#include "gpipm_bag/crc32.hpp"

#include <zlib.h>

#include <algorithm>
#include <limits>

namespace gpipm::bag {

void Crc32::update(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const Bytef*>(data);
  // zlib takes 32-bit lengths.
  constexpr std::size_t kStep = std::size_t{1} << 30;
  while (size > 0) {
    const std::size_t n = std::min(size, kStep);
    crc_ = static_cast<std::uint32_t>(::crc32(crc_, bytes, static_cast<uInt>(n)));
    bytes += n;
    size -= n;
  }
}

void Crc32::append(std::uint32_t block_crc, std::size_t block_size) {
  crc_ = static_cast<std::uint32_t>(::crc32_combine(crc_, block_crc, static_cast<z_off_t>(block_size)));
}

std::uint32_t crc32(const void* data, std::size_t size) {
  Crc32 crc;
  crc.update(data, size);
  return crc.value();
}

}  // namespace gpipm::bag
