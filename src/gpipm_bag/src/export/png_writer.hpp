#pragma once

// A minimal PNG encoder (IHDR, one IDAT of zlib-deflated scanlines with filter 0, IEND).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gpipm::bag::detail {

enum class PngColor : std::uint8_t { gray = 0, rgb = 2, rgba = 6 };

struct PngImage {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  int bit_depth = 8;  // 8 or 16; 16-bit samples are big-endian in `pixels`
  PngColor color = PngColor::gray;
  // height rows of width * channels * bit_depth / 8 bytes, no padding.
  std::vector<std::uint8_t> pixels;
};

std::size_t png_channels(PngColor color);
std::vector<std::uint8_t> encode_png(const PngImage& image);
// Throws std::runtime_error naming the path when the file cannot be written.
void write_png_file(const std::string& path, const PngImage& image);

}  // namespace gpipm::bag::detail
