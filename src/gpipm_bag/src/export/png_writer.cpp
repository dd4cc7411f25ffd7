#include "png_writer.hpp"

#include <zlib.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace gpipm::bag::detail {

namespace {

void put_u32_be(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

// length, type, data, CRC-32 of type and data
void put_chunk(std::vector<std::uint8_t>& out, const char type[4], const std::uint8_t* data, std::size_t size) {
  put_u32_be(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  if (size) out.insert(out.end(), data, data + size);
  const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(4 + size));
  put_u32_be(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::size_t png_channels(PngColor color) {
  switch (color) {
    case PngColor::gray: return 1;
    case PngColor::rgb: return 3;
    case PngColor::rgba: return 4;
  }
  return 1;
}

std::vector<std::uint8_t> encode_png(const PngImage& image) {
  const std::size_t row_bytes = image.width * png_channels(image.color) * static_cast<std::size_t>(image.bit_depth / 8);
  if (image.width == 0 || image.height == 0) throw std::runtime_error("PNG: an image needs a nonzero width and height");
  if (image.pixels.size() != row_bytes * image.height)
    throw std::runtime_error("PNG: " + std::to_string(image.pixels.size()) + " pixel bytes for " +
                             std::to_string(image.width) + "x" + std::to_string(image.height) + " (expected " +
                             std::to_string(row_bytes * image.height) + ")");
  // Each scanline is preceded by its filter type (0: none).
  std::vector<std::uint8_t> raw((row_bytes + 1) * image.height);
  for (std::uint32_t y = 0; y < image.height; ++y) {
    raw[y * (row_bytes + 1)] = 0;
    std::memcpy(&raw[y * (row_bytes + 1) + 1], &image.pixels[y * row_bytes], row_bytes);
  }
  uLongf deflated_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> deflated(deflated_size);
  if (compress2(deflated.data(), &deflated_size, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error("PNG: zlib compression failed");
  deflated.resize(deflated_size);

  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<std::uint8_t> ihdr;
  put_u32_be(ihdr, image.width);
  put_u32_be(ihdr, image.height);
  ihdr.push_back(static_cast<std::uint8_t>(image.bit_depth));
  ihdr.push_back(static_cast<std::uint8_t>(image.color));
  ihdr.push_back(0);  // compression: deflate
  ihdr.push_back(0);  // filter method 0
  ihdr.push_back(0);  // no interlace
  put_chunk(out, "IHDR", ihdr.data(), ihdr.size());
  put_chunk(out, "IDAT", deflated.data(), deflated.size());
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

void write_png_file(const std::string& path, const PngImage& image) {
  const std::vector<std::uint8_t> bytes = encode_png(image);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

}  // namespace gpipm::bag::detail
