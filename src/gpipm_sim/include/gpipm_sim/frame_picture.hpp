#pragma once
// Pictures of rendered frames for people: colour | depth (colour-mapped) | object ids, side by side, as PNG
// (written by gpipm_viz's one PNG writer).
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

// Throws gpipm::viz::PngWriteError (a std::runtime_error) naming the path when it cannot be written.
void write_frame_png(const RgbdFrame& frame, const std::string& path);

}  // namespace gpipm::sim
