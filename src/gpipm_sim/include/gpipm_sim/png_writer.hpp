#pragma once
// Pictures of rendered frames for people: colour | depth (colour-mapped) | object ids, side by side, as PNG.
#include <cstdint>
#include <string>
#include <vector>

#include "gpipm_sim/rgbd_camera.hpp"

namespace gpipm::sim {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // r g b, row-major
};

// Depth from near (red) to far (blue) over the frame's valid range, missing depth black; ids: nothing black,
// table grey, each object a distinct colour.
RgbImage frame_panel(const RgbdFrame& frame);

// Throws std::runtime_error naming the path when it cannot be written.
void write_png(const RgbImage& image, const std::string& path);
inline void write_frame_png(const RgbdFrame& frame, const std::string& path) { write_png(frame_panel(frame), path); }

}  // namespace gpipm::sim
