#include "gpipm_calibration/stereo_calibration.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>

#include "gpipm_calibration/calibration_error.hpp"

namespace gpipm::calibration {

StereoViews detect_stereo_views(const std::vector<std::string>& left_images,
                                const std::vector<std::string>& right_images, const CalibrationTarget& target) {
  if (left_images.size() != right_images.size())
    throw CalibrationError("stereo: " + std::to_string(left_images.size()) + " left images but " +
                           std::to_string(right_images.size()) + " right images");
  StereoViews out;
  for (size_t i = 0; i < left_images.size(); ++i) {
    // One pair at a time through the monocular detection keeps its checks (missing file, image size).
    const TargetViews l = detect_target_views({left_images[i]}, target);
    const TargetViews r = detect_target_views({right_images[i]}, target);
    for (const TargetViews* side : {&l, &r}) {
      if (out.image_size.area() == 0) out.image_size = side->image_size;
      if (side->image_size != out.image_size)
        throw CalibrationError((side == &l ? left_images[i] : right_images[i]) + ": image size " +
                               std::to_string(side->image_size.width) + "x" + std::to_string(side->image_size.height) +
                               " differs from the first image's " + std::to_string(out.image_size.width) + "x" +
                               std::to_string(out.image_size.height));
    }
    out.without_target.insert(out.without_target.end(), l.without_target.begin(), l.without_target.end());
    out.without_target.insert(out.without_target.end(), r.without_target.begin(), r.without_target.end());
    if (l.views.empty() || r.views.empty()) continue;
    const auto base = [](const std::string& p) { return std::filesystem::path(p).filename().string(); };
    out.pairs.push_back({base(left_images[i]) + "|" + base(right_images[i]), l.views[0].image_points,
                         r.views[0].image_points});
  }
  return out;
}

namespace {

CameraInfo calibrate_side(const StereoViews& views, bool left, const CalibrationTarget& target,
                          const IntrinsicOptions& options) {
  TargetViews side;
  side.image_size = views.image_size;
  for (const auto& p : views.pairs) side.views.push_back({p.name, left ? p.left : p.right});
  IntrinsicOptions o = options;
  o.camera_name = left ? "left" : "right";
  return calibrate_intrinsic(side, target, o).camera;
}

}  // namespace

StereoResult calibrate_stereo(const StereoViews& views, const CalibrationTarget& target, const StereoOptions& options,
                              std::optional<CameraInfo> left, std::optional<CameraInfo> right) {
  if (views.pairs.size() < 3)
    throw CalibrationError("stereo calibration: " + std::to_string(views.pairs.size()) +
                           " pairs with the target in both images, need at least 3");
  const auto board = target.object_points();
  for (const auto& p : views.pairs)
    if (p.left.size() != board.size() || p.right.size() != board.size())
      throw CalibrationError("stereo calibration: pair " + p.name + " does not have " + std::to_string(board.size()) +
                             " points per image");
  StereoResult result;
  result.left = left ? *left : calibrate_side(views, true, target, options.intrinsic);
  result.right = right ? *right : calibrate_side(views, false, target, options.intrinsic);
  for (const CameraInfo* c : {&result.left, &result.right})
    if (c->image_size() != views.image_size)
      throw CalibrationError("stereo calibration: camera '" + c->camera_name + "' was calibrated for " +
                             std::to_string(c->image_width) + "x" + std::to_string(c->image_height) +
                             " images, the pairs are " + std::to_string(views.image_size.width) + "x" +
                             std::to_string(views.image_size.height));

  std::vector<std::vector<cv::Point3f>> object(views.pairs.size(), board);
  std::vector<std::vector<cv::Point2f>> l, r;
  for (const auto& p : views.pairs) {
    l.push_back(p.left);
    r.push_back(p.right);
  }
  cv::Mat k1(result.left.camera_matrix), k2(result.right.camera_matrix);
  cv::Mat d1 = result.left.distortion_coefficients.clone(), d2 = result.right.distortion_coefficients.clone();
  int flags = options.refine_intrinsics ? cv::CALIB_USE_INTRINSIC_GUESS : cv::CALIB_FIX_INTRINSIC;
  if (result.left.distortion_model == DistortionModel::rational_polynomial) flags |= cv::CALIB_RATIONAL_MODEL;
  cv::Mat rm, tm, em, fm;
  result.rms = cv::stereoCalibrate(object, l, r, k1, d1, k2, d2, views.image_size, rm, tm, em, fm, flags,
                                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-10));
  result.R = cv::Matx33d(rm);
  result.T = cv::Vec3d(tm);
  result.E = cv::Matx33d(em);
  result.F = cv::Matx33d(fm);
  result.left.camera_matrix = cv::Matx33d(k1);
  result.right.camera_matrix = cv::Matx33d(k2);
  const int n = coefficient_count(result.left.distortion_model);
  result.left.distortion_coefficients = d1.reshape(1, 1).colRange(0, n).clone();
  result.right.distortion_coefficients = d2.reshape(1, 1).colRange(0, coefficient_count(result.right.distortion_model)).clone();

  cv::Mat r1, r2, p1, p2, q;
  cv::stereoRectify(k1, result.left.distortion_coefficients, k2, result.right.distortion_coefficients,
                    views.image_size, rm, tm, r1, r2, p1, p2, q, cv::CALIB_ZERO_DISPARITY, options.rectify_alpha);
  result.left.rectification_matrix = cv::Matx33d(r1);
  result.right.rectification_matrix = cv::Matx33d(r2);
  result.left.projection_matrix = cv::Matx34d(p1);
  result.right.projection_matrix = cv::Matx34d(p2);
  result.Q = cv::Matx44d(q);
  result.pairs = views.pairs;
  return result;
}

void rectify_pair_points(const StereoResult& s, const StereoPair& pair, std::vector<cv::Point2f>& left,
                         std::vector<cv::Point2f>& right) {
  cv::undistortPoints(pair.left, left, s.left.camera_matrix, s.left.distortion_coefficients,
                      s.left.rectification_matrix, s.left.projection_matrix);
  cv::undistortPoints(pair.right, right, s.right.camera_matrix, s.right.distortion_coefficients,
                      s.right.rectification_matrix, s.right.projection_matrix);
}

double rectified_epipolar_error(const StereoResult& stereo, const std::vector<StereoPair>& pairs) {
  double sum = 0;
  size_t n = 0;
  for (const auto& p : pairs) {
    std::vector<cv::Point2f> l, r;
    rectify_pair_points(stereo, p, l, r);
    for (size_t i = 0; i < l.size(); ++i, ++n) sum += std::abs(l[i].y - r[i].y);
  }
  return n ? sum / static_cast<double>(n) : 0.0;
}

}  // namespace gpipm::calibration
