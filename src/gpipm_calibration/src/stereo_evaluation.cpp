#include "gpipm_calibration/stereo_evaluation.hpp"

#include <opencv2/calib3d.hpp>

#include "gpipm_calibration/rigid_transform.hpp"

namespace gpipm::calibration {

std::vector<Eigen::Vector3d> triangulate_pair(const StereoResult& stereo, const StereoPair& pair) {
  std::vector<cv::Point2f> l, r;
  rectify_pair_points(stereo, pair, l, r);
  cv::Mat homogeneous;
  cv::triangulatePoints(cv::Mat(stereo.left.projection_matrix), cv::Mat(stereo.right.projection_matrix), l, r,
                        homogeneous);
  homogeneous.convertTo(homogeneous, CV_64F);
  // Triangulation happens in the rectified left frame; R1 rotates the left camera frame into it.
  const cv::Matx33d back = stereo.left.rectification_matrix.t();
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < homogeneous.cols; ++i) {
    const double w = homogeneous.at<double>(3, i);
    const cv::Vec3d rect(homogeneous.at<double>(0, i) / w, homogeneous.at<double>(1, i) / w,
                         homogeneous.at<double>(2, i) / w);
    const cv::Vec3d cam = back * rect;
    points.emplace_back(cam[0], cam[1], cam[2]);
  }
  return points;
}

ErrorTable evaluate_stereo(const StereoResult& stereo, const CalibrationTarget& target,
                           const std::vector<StereoPair>& pairs, double square_size_mm) {
  std::vector<Eigen::Vector3d> board;
  for (const auto& p : target.object_points()) board.emplace_back(p.x, p.y, p.z);
  ErrorTable table;
  table.unit = "units";
  for (const auto& pair : pairs) {
    const auto points = triangulate_pair(stereo, pair);
    const Eigen::Isometry3d fit = fit_rigid_transform(board, points);
    std::vector<double> errors;
    for (size_t i = 0; i < points.size(); ++i) errors.push_back((fit * board[i] - points[i]).norm());
    table.add(pair.name, errors);
  }
  return square_size_mm > 0 ? table.scaled(square_size_mm / target.square_size, "mm") : table;
}

}  // namespace gpipm::calibration
