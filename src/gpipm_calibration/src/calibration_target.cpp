#include "gpipm_calibration/calibration_target.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#ifdef GPIPM_CALIBRATION_HAVE_ARUCO
#include <opencv2/aruco/charuco.hpp>
#endif

#include <algorithm>

#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/corner_refinement.hpp"

namespace gpipm::calibration {

namespace {

// No printed board has a thousand corners a side; a larger grid is a typo (and would ask for gigabytes).
constexpr int kMaxCornersPerSide = 1000;

void check_grid(int cols, int rows) {
  if (cols < 2 || rows < 2)
    throw CalibrationError("calibration target: grid " + std::to_string(cols) + "x" + std::to_string(rows) +
                           " is too small (need at least 2x2)");
  if (cols > kMaxCornersPerSide || rows > kMaxCornersPerSide)
    throw CalibrationError("calibration target: grid " + std::to_string(cols) + "x" + std::to_string(rows) +
                           " is too large (at most " + std::to_string(kMaxCornersPerSide) + " a side)");
}

}  // namespace

std::vector<cv::Point3f> CalibrationTarget::object_points() const {
  check_grid(cols, rows);
  if (!(square_size > 0))
    throw CalibrationError("calibration target: square size " + std::to_string(square_size) + " must be > 0");
  std::vector<cv::Point3f> points;
  points.reserve(static_cast<size_t>(cols * rows));
  const auto s = static_cast<float>(square_size);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      // The asymmetric grid shifts every other row by half a spacing (OpenCV's layout).
      const float x = type == TargetType::circles_asymmetric ? static_cast<float>(2 * c + r % 2) * s
                                                             : static_cast<float>(c) * s;
      points.emplace_back(x, static_cast<float>(r) * s, 0.0f);
    }
  return points;
}

TargetType parse_target_type(const std::string& name) {
  if (name == "chessboard") return TargetType::chessboard;
  if (name == "circles") return TargetType::circles_symmetric;
  if (name == "acircles") return TargetType::circles_asymmetric;
  if (name == "charuco") return TargetType::charuco;
  throw CalibrationError("unknown target type '" + name + "' (expected chessboard, circles, acircles or charuco)");
}

std::string to_string(TargetType type) {
  switch (type) {
    case TargetType::chessboard: return "chessboard";
    case TargetType::circles_symmetric: return "circles";
    case TargetType::circles_asymmetric: return "acircles";
    case TargetType::charuco: return "charuco";
  }
  return "?";
}

bool charuco_available() {
#ifdef GPIPM_CALIBRATION_HAVE_ARUCO
  return true;
#else
  return false;
#endif
}

namespace {

cv::Mat to_grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

#ifdef GPIPM_CALIBRATION_HAVE_ARUCO
std::optional<std::vector<cv::Point2f>> detect_charuco(const cv::Mat& grey, const CalibrationTarget& t) {
  check_grid(t.cols, t.rows);
  auto dictionary = cv::aruco::getPredefinedDictionary(t.aruco_dictionary);
  auto board = cv::aruco::CharucoBoard::create(t.cols + 1, t.rows + 1, static_cast<float>(t.square_size),
                                               static_cast<float>(t.marker_size), dictionary);
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> markers;
  cv::aruco::detectMarkers(grey, dictionary, markers, ids);
  if (ids.empty()) return std::nullopt;
  std::vector<cv::Point2f> corners;
  std::vector<int> corner_ids;
  cv::aruco::interpolateCornersCharuco(markers, ids, grey, board, corners, corner_ids);
  const size_t n = static_cast<size_t>(t.cols * t.rows);
  if (corner_ids.size() != n) return std::nullopt;
  // Corner ids run row by row like object_points(); order the detections by id.
  std::vector<cv::Point2f> ordered(n);
  for (size_t i = 0; i < n; ++i) ordered[static_cast<size_t>(corner_ids[i])] = corners[i];
  return ordered;
}
#endif

}  // namespace

std::optional<std::vector<cv::Point2f>> detect_target(const cv::Mat& image, const CalibrationTarget& target) {
  if (image.empty()) throw CalibrationError("detect_target: empty image");
  const cv::Mat grey = to_grey(image);
  std::vector<cv::Point2f> points;
  switch (target.type) {
    case TargetType::chessboard: {
      const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
      if (!cv::findChessboardCorners(grey, target.pattern_size(), points, flags)) return std::nullopt;
      refine_grid_corners(grey, points, target.pattern_size());
      return points;
    }
    case TargetType::circles_symmetric:
      if (!cv::findCirclesGrid(grey, target.pattern_size(), points, cv::CALIB_CB_SYMMETRIC_GRID)) return std::nullopt;
      return points;
    case TargetType::circles_asymmetric:
      if (!cv::findCirclesGrid(grey, target.pattern_size(), points, cv::CALIB_CB_ASYMMETRIC_GRID))
        return std::nullopt;
      return points;
    case TargetType::charuco:
#ifdef GPIPM_CALIBRATION_HAVE_ARUCO
      return detect_charuco(grey, target);
#else
      throw CalibrationError("ChArUco target: this build has no OpenCV aruco module");
#endif
  }
  return std::nullopt;
}

std::optional<std::vector<cv::Point2f>> detect_target_in_file(const cv::Mat& image, const CalibrationTarget& target,
                                                              const std::string& path) {
  // Three pixels per square is below anything a detector resolves; 20 px keeps OpenCV's threshold blocks valid.
  const int lo = std::min(target.cols, target.rows) + 1, hi = std::max(target.cols, target.rows) + 1;
  const int small = std::min(image.cols, image.rows), large = std::max(image.cols, image.rows);
  if (small < std::max(20, 3 * lo) || large < 3 * hi)
    throw CalibrationError(path + ": image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                           " px, too small to show a " + std::to_string(target.cols) + "x" +
                           std::to_string(target.rows) + " " + to_string(target.type));
  try {
    return detect_target(image, target);
  } catch (const cv::Exception& e) {
    throw CalibrationError(path + ": target detection failed (OpenCV: " + e.err + " in " + e.func + ")");
  }
}

}  // namespace gpipm::calibration
