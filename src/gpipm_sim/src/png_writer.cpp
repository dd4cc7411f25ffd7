#include "gpipm_sim/png_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace gpipm::sim {

namespace {

Rgb8 depth_colour(float t) {
  // A blue-cyan-green-yellow-red ramp, near = red.
  t = std::clamp(1.0f - t, 0.0f, 1.0f);
  const float r = std::clamp(1.5f - std::abs(4.0f * t - 3.0f), 0.0f, 1.0f);
  const float g = std::clamp(1.5f - std::abs(4.0f * t - 2.0f), 0.0f, 1.0f);
  const float b = std::clamp(1.5f - std::abs(4.0f * t - 1.0f), 0.0f, 1.0f);
  return {static_cast<uint8_t>(255 * r), static_cast<uint8_t>(255 * g), static_cast<uint8_t>(255 * b)};
}

Rgb8 id_colour(int32_t id) {
  if (id == kNoObject) return {0, 0, 0};
  if (id == kTableId) return {110, 110, 110};
  // Golden-angle hues: neighbouring ids get clearly different colours.
  const double hue = std::fmod(id * 137.508, 360.0) / 60.0;
  const double x = 1 - std::abs(std::fmod(hue, 2.0) - 1);
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0: r = 1, g = x; break;
    case 1: r = x, g = 1; break;
    case 2: g = 1, b = x; break;
    case 3: g = x, b = 1; break;
    case 4: r = x, b = 1; break;
    default: r = 1, b = x; break;
  }
  return {static_cast<uint8_t>(55 + 200 * r), static_cast<uint8_t>(55 + 200 * g), static_cast<uint8_t>(55 + 200 * b)};
}

void put_u32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

void chunk(std::ofstream& file, const char* type, const std::vector<uint8_t>& data) {
  std::vector<uint8_t> bytes;
  put_u32(bytes, static_cast<uint32_t>(data.size()));
  bytes.insert(bytes.end(), type, type + 4);
  bytes.insert(bytes.end(), data.begin(), data.end());
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), bytes.data() + 4, static_cast<uInt>(bytes.size() - 4));
  put_u32(bytes, static_cast<uint32_t>(crc));
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

RgbImage frame_panel(const RgbdFrame& frame) {
  const int w = frame.width(), h = frame.height();
  RgbImage image;
  image.width = 3 * w;
  image.height = h;
  image.pixels.assign(static_cast<std::size_t>(image.width) * h * 3, 0);
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float z : frame.depth) {
    if (std::isnan(z)) continue;
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  const float span = hi > lo ? hi - lo : 1.0f;
  auto put = [&](int x, int y, Rgb8 c) {
    uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  };
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = frame.index(u, v);
      put(u, v, frame.colour[i]);
      const float z = frame.depth[i];
      put(w + u, v, std::isnan(z) ? Rgb8{0, 0, 0} : depth_colour((z - lo) / span));
      put(2 * w + u, v, id_colour(frame.object_id[i]));
    }
  }
  return image;
}

void write_png(const RgbImage& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::runtime_error("write_png " + path + ": image size does not match its pixels");
  }
  std::ofstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error("write_png: cannot open '" + path + "' for writing");
  static const uint8_t signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  file.write(reinterpret_cast<const char*>(signature), 8);
  std::vector<uint8_t> header;
  put_u32(header, static_cast<uint32_t>(image.width));
  put_u32(header, static_cast<uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8-bit RGB, deflate, no filter method extras, no interlace
  chunk(file, "IHDR", header);
  // Each row starts with filter type 0 (none).
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  std::vector<uint8_t> raw;
  raw.reserve((stride + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), image.pixels.begin() + y * stride, image.pixels.begin() + (y + 1) * stride);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> compressed(size);
  if (compress2(compressed.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK) {
    throw std::runtime_error("write_png " + path + ": compression failed");
  }
  compressed.resize(size);
  chunk(file, "IDAT", compressed);
  chunk(file, "IEND", {});
  if (!file) throw std::runtime_error("write_png: write error on '" + path + "'");
}

}  // namespace gpipm::sim
