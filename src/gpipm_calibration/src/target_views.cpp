#include "gpipm_calibration/target_views.hpp"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

static std::string size_text(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

TargetViews detect_target_views(const std::vector<std::string>& image_paths, const CalibrationTarget& target) {
  TargetViews result;
  for (const auto& path : image_paths) {
    if (!std::filesystem::exists(path)) throw CalibrationError(path + ": image file does not exist");
    if (std::filesystem::is_directory(path)) throw CalibrationError(path + ": is a directory, not an image");
    const cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (image.empty()) throw CalibrationError(path + ": cannot decode image");
    auto points = detect_target_in_file(image, target, path);  // before the size check: a 1x1 file is the culprit
    if (result.image_size.area() == 0) {
      result.image_size = image.size();
    } else if (image.size() != result.image_size) {
      throw CalibrationError(path + ": image size " + size_text(image.size()) + " differs from the first image's " +
                             size_text(result.image_size));
    }
    if (points)
      result.views.push_back({path, std::move(*points)});
    else
      result.without_target.push_back(path);
  }
  return result;
}

}  // namespace gpipm::calibration
