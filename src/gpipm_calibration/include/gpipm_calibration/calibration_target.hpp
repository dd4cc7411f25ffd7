#pragma once
// A planar calibration target: its kind, its grid and the 3D positions of its feature points in the board frame
// (z = 0, in the unit of square_size).
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace gpipm::calibration {

enum class TargetType { chessboard, circles_symmetric, circles_asymmetric, charuco };

struct CalibrationTarget {
  TargetType type = TargetType::chessboard;
  int cols = 9;              // inner corners (chessboard, ChArUco: squares - 1) or circles per row
  int rows = 6;              // inner corners or circle rows
  double square_size = 1.0;  // corner spacing (circles: centre spacing); any unit, it is the unit of every result
  // ChArUco only: marker side in the unit of square_size and the predefined dictionary (cv::aruco id).
  double marker_size = 0.5;
  int aruco_dictionary = 0;

  std::vector<cv::Point3f> object_points() const;
  cv::Size pattern_size() const { return {cols, rows}; }
};

TargetType parse_target_type(const std::string& name);  // "chessboard", "circles", "acircles", "charuco"
std::string to_string(TargetType type);

// Feature points of the target found in one grey or colour image, sub-pixel refined for a chessboard; nullopt when
// the whole target is not visible. For ChArUco the detection must see every inner corner.
std::optional<std::vector<cv::Point2f>> detect_target(const cv::Mat& image, const CalibrationTarget& target);

// detect_target on an image read from `path`: throws CalibrationError naming the file when the image is too small
// to show the target at all (e.g. 1x1) or OpenCV rejects it, instead of OpenCV's bare assertion text.
std::optional<std::vector<cv::Point2f>> detect_target_in_file(const cv::Mat& image, const CalibrationTarget& target,
                                                              const std::string& path);

// True when this build can detect ChArUco boards (OpenCV's contrib aruco module was found).
bool charuco_available();

}  // namespace gpipm::calibration
