#include "gpipm_calibration/handeye_observations.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>

#include "gpipm_calibration/apriltag_detector.hpp"
#include "gpipm_calibration/calibration_error.hpp"
#include "gpipm_calibration/pose_conversions.hpp"

namespace gpipm::calibration {

Eigen::Isometry3d estimate_target_pose(const CameraInfo& camera, const std::vector<cv::Point3f>& object_points,
                                       const std::vector<cv::Point2f>& image_points) {
  cv::Vec3d rvec, tvec;
  // IPPE is exact for planar targets (and the only good choice for a tag's four corners); refine with LM after.
  if (!cv::solvePnP(object_points, image_points, camera.camera_matrix, camera.distortion_coefficients, rvec, tvec,
                    false, cv::SOLVEPNP_IPPE))
    throw CalibrationError("PnP failed");
  cv::solvePnPRefineLM(object_points, image_points, camera.camera_matrix, camera.distortion_coefficients, rvec, tvec);
  return pose_from_rvec_tvec(rvec, tvec);
}

HandEyeObservations detect_handeye_observations(const HandEyeDataset& dataset) {
  if (!dataset.target.board && !dataset.target.apriltag) throw CalibrationError("hand-eye dataset has no target");
  HandEyeObservations out;
  out.source = dataset.source;
  out.setup = dataset.setup;
  out.camera = dataset.camera;
  const std::vector<cv::Point3f> object =
      dataset.target.board ? dataset.target.board->object_points() : apriltag_object_points(*dataset.target.apriltag);
  for (const auto& view : dataset.views) {
    if (!std::filesystem::exists(view.image_path))
      throw CalibrationError(view.image_path + ": image of view " + view.name + " does not exist");
    if (std::filesystem::is_directory(view.image_path))
      throw CalibrationError(view.image_path + ": image of view " + view.name + " is a directory, not an image");
    const cv::Mat image = cv::imread(view.image_path, cv::IMREAD_GRAYSCALE);
    if (image.empty()) throw CalibrationError(view.image_path + ": cannot decode image");
    if (image.size() != dataset.camera.image_size())
      throw CalibrationError(view.image_path + ": image is " + std::to_string(image.cols) + "x" +
                             std::to_string(image.rows) + ", the camera was calibrated for " +
                             std::to_string(dataset.camera.image_width) + "x" +
                             std::to_string(dataset.camera.image_height));
    const auto points = dataset.target.board ? detect_target_in_file(image, *dataset.target.board, view.image_path)
                                             : detect_apriltag(image, *dataset.target.apriltag);
    if (!points) {
      out.without_target.push_back(view.name);
      continue;
    }
    HandEyeObservation o{view.name, view.base_T_ee, object, *points, Eigen::Isometry3d::Identity()};
    o.camera_T_target = estimate_target_pose(dataset.camera, o.object_points, o.image_points);
    out.views.push_back(std::move(o));
  }
  return out;
}

}  // namespace gpipm::calibration
