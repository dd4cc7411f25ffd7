#include "gpipm_calibration/intrinsic_calibration.hpp"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

double view_rms(const std::vector<cv::Point3f>& object_points, const std::vector<cv::Point2f>& image_points,
                const CameraInfo& camera, const cv::Vec3d& rvec, const cv::Vec3d& tvec) {
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object_points, rvec, tvec, camera.camera_matrix, camera.distortion_coefficients, projected);
  double sum = 0;
  for (size_t i = 0; i < projected.size(); ++i) {
    const cv::Point2f d = projected[i] - image_points[i];
    sum += d.dot(d);
  }
  return std::sqrt(sum / static_cast<double>(projected.size()));
}

double view_rms_pnp(const std::vector<cv::Point3f>& object_points, const std::vector<cv::Point2f>& image_points,
                    const CameraInfo& camera) {
  cv::Vec3d rvec, tvec;
  cv::solvePnP(object_points, image_points, camera.camera_matrix, camera.distortion_coefficients, rvec, tvec);
  return view_rms(object_points, image_points, camera, rvec, tvec);
}

namespace {

struct Round {
  CameraInfo camera;
  double rms;
  std::vector<cv::Vec3d> rvecs, tvecs;
};

Round calibrate_once(const std::vector<TargetView>& views, const std::vector<cv::Point3f>& board,
                     const cv::Size& size, const IntrinsicOptions& options) {
  std::vector<std::vector<cv::Point3f>> object(views.size(), board);
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& v : views) image.push_back(v.image_points);
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  const int flags = options.model == DistortionModel::rational_polynomial ? cv::CALIB_RATIONAL_MODEL : 0;
  Round round;
  round.rms = cv::calibrateCamera(object, image, size, k, d, rvecs, tvecs, flags,
                                  cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
  round.camera.image_width = size.width;
  round.camera.image_height = size.height;
  round.camera.camera_name = options.camera_name;
  round.camera.camera_matrix = cv::Matx33d(k);
  round.camera.distortion_model = options.model;
  d.convertTo(d, CV_64F);
  round.camera.distortion_coefficients = d.reshape(1, 1).colRange(0, coefficient_count(options.model)).clone();
  round.camera.set_monocular_projection();
  for (size_t i = 0; i < rvecs.size(); ++i) {
    round.rvecs.emplace_back(rvecs[i]);
    round.tvecs.emplace_back(tvecs[i]);
  }
  return round;
}

}  // namespace

IntrinsicResult calibrate_intrinsic(const TargetViews& input, const CalibrationTarget& target,
                                    const IntrinsicOptions& options) {
  const auto board = target.object_points();
  if (input.image_size.area() == 0) throw CalibrationError("intrinsic calibration: image size unknown (no images)");
  if (static_cast<int>(input.views.size()) < std::max(3, options.min_views))
    throw CalibrationError("intrinsic calibration: " + std::to_string(input.views.size()) +
                           " views with the target, need at least " + std::to_string(std::max(3, options.min_views)) +
                           (input.without_target.empty()
                                ? std::string()
                                : " (no target found in " + std::to_string(input.without_target.size()) +
                                      " images, first: " + input.without_target.front() + ")"));
  for (const auto& v : input.views)
    if (v.image_points.size() != board.size())
      throw CalibrationError("intrinsic calibration: view " + v.name + " has " + std::to_string(v.image_points.size()) +
                             " points, the target has " + std::to_string(board.size()));

  IntrinsicResult result;
  std::vector<int> rejected_round(input.views.size(), 0);
  std::vector<size_t> active(input.views.size());
  for (size_t i = 0; i < active.size(); ++i) active[i] = i;
  Round round;
  for (int r = 1;; ++r) {
    std::vector<TargetView> used;
    for (size_t i : active) used.push_back(input.views[i]);
    round = calibrate_once(used, board, input.image_size, options);
    result.rounds = r;
    if (r >= options.max_rounds) break;
    std::vector<double> errors;
    for (size_t j = 0; j < used.size(); ++j)
      errors.push_back(view_rms(board, used[j].image_points, round.camera, round.rvecs[j], round.tvecs[j]));
    const std::optional<size_t> outlier = worst_outlier(errors, options.rejection);
    if (!outlier) break;
    const size_t worst = *outlier;
    std::vector<size_t> keep;
    for (size_t j = 0; j < used.size(); ++j) {
      if (j == worst)
        rejected_round[active[j]] = r;
      else
        keep.push_back(active[j]);
    }
    if (static_cast<int>(keep.size()) < std::max(3, options.min_views)) {
      // Too few would remain: keep the current calibration rather than fit a handful of views.
      rejected_round[active[worst]] = 0;
      break;
    }
    active = keep;
  }

  result.camera = round.camera;
  result.rms = round.rms;
  result.rvecs = round.rvecs;
  result.tvecs = round.tvecs;
  size_t used_index = 0;
  for (size_t i = 0; i < input.views.size(); ++i) {
    ViewError e{input.views[i].name, 0.0, rejected_round[i]};
    if (rejected_round[i] == 0) {
      e.rms = view_rms(board, input.views[i].image_points, round.camera, round.rvecs[used_index],
                       round.tvecs[used_index]);
      result.used.push_back(input.views[i]);
      ++used_index;
    } else {
      e.rms = view_rms_pnp(board, input.views[i].image_points, round.camera);
    }
    result.views.push_back(e);
  }
  return result;
}

}  // namespace gpipm::calibration
