#include "gpipm_viz/png_file.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cstdint>
#include <fstream>
#include <vector>

#include "write_failure.hpp"

namespace gpipm::viz {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& cause = "") {
  throw PngWriteError(path, detail::write_failure("PNG file", path, cause));
}

// Encoded in memory first, so that an image OpenCV cannot encode leaves no file behind.
std::vector<std::uint8_t> encode(const cv::Mat& image, const std::string& path) {
  if (image.empty()) fail(path, "the image is empty");
  std::vector<std::uint8_t> bytes;
  try {
    if (!cv::imencode(".png", image, bytes)) fail(path, "OpenCV cannot encode the image as PNG");
  } catch (const cv::Exception& e) {
    fail(path, e.what());
  }
  return bytes;
}

}  // namespace

void write_png(const cv::Mat& image, const std::string& path) {
  const std::vector<std::uint8_t> bytes = encode(image, path);
  std::ofstream out(path, std::ios::binary);
  if (!out) fail(path);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) fail(path, "the write failed");
}

}  // namespace gpipm::viz
