#pragma once
// The one PNG writer of the workspace, on OpenCV's encoder: every picture a tool, test or component saves (plots,
// segmentations, rendered frames, exported camera images) is written here, with one error type.
#include <opencv2/core/mat.hpp>

#include <stdexcept>
#include <string>
#include <utility>

namespace gpipm::viz {

// Why a PNG file was not written; what() names the file and the cause, path() is the file.
class PngWriteError : public std::runtime_error {
 public:
  PngWriteError(std::string path, const std::string& message) : std::runtime_error(message), path_(std::move(path)) {}
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// `image` as OpenCV keeps pictures: 8-bit grey, BGR or BGRA, or 16-bit grey. Throws PngWriteError when the image
// is empty or cannot be encoded, or the file cannot be written (a missing folder, a folder in the way).
void write_png(const cv::Mat& image, const std::string& path);

}  // namespace gpipm::viz
