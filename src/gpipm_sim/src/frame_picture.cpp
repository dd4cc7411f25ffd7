#include "gpipm_sim/frame_picture.hpp"

#include <opencv2/imgproc.hpp>

#include "gpipm_viz/png_file.hpp"

#include <algorithm>
#include <cmath>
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

void write_frame_png(const RgbdFrame& frame, const std::string& path) {
  const RgbImage image = frame_panel(frame);
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(image.height, image.width, CV_8UC3, const_cast<uint8_t*>(image.pixels.data())), bgr,
               cv::COLOR_RGB2BGR);
  gpipm::viz::write_png(bgr, path);
}

}  // namespace gpipm::sim
