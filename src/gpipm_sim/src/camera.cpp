#include "gpipm_sim/camera.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gpipm::sim {

void CameraIntrinsics::validate() const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("camera intrinsics: " + what); };
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    bad("image size " + std::to_string(width) + "x" + std::to_string(height) + " out of range 1..16384");
  }
  if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy)) bad("focal lengths must be positive");
  if (!std::isfinite(cx) || !std::isfinite(cy)) bad("principal point must be finite");
  if (!(near_plane > 0)) bad("near_plane must be positive, got " + std::to_string(near_plane));
}

Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, const Eigen::Vector3d& up) {
  const Eigen::Vector3d forward = (target - eye).normalized();
  Eigen::Vector3d right = forward.cross(up);
  if (right.norm() < 1e-9) right = forward.unitOrthogonal();  // looking straight along `up`
  right.normalize();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = right;
  pose.linear().col(1) = down;
  pose.linear().col(2) = forward;
  pose.translation() = eye;
  return pose;
}

Eigen::Isometry3d default_camera_pose(const Table& table, double distance, double elevation_degrees,
                                      double azimuth_degrees) {
  const double el = elevation_degrees * M_PI / 180.0, az = azimuth_degrees * M_PI / 180.0;
  const Eigen::Vector3d target(0.0, 0.0, table.height);
  const Eigen::Vector3d from(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  return look_at(target + distance * from, target);
}

bool CameraView::sees(const std::vector<Eigen::Vector3d>& world_points) const {
  const Eigen::Isometry3d camera_T_world = world_T_camera.inverse();
  const double lo_u = margin_pixels - 0.5, hi_u = intrinsics.width - 0.5 - margin_pixels;
  const double lo_v = margin_pixels - 0.5, hi_v = intrinsics.height - 0.5 - margin_pixels;
  for (const auto& w : world_points) {
    const Eigen::Vector3d p = camera_T_world * w;
    if (!(p.z() > intrinsics.near_plane)) return false;
    const double u = intrinsics.fx * p.x() / p.z() + intrinsics.cx;
    const double v = intrinsics.fy * p.y() / p.z() + intrinsics.cy;
    if (!(u >= lo_u && u <= hi_u && v >= lo_v && v <= hi_v)) return false;
  }
  return true;
}

CameraView default_camera_view(const Table& table, double distance, double elevation_degrees,
                               double azimuth_degrees) {
  CameraView view;
  view.world_T_camera = default_camera_pose(table, distance, elevation_degrees, azimuth_degrees);
  return view;
}

bool CameraView::sees(const WorldObject& object) const {
  if (!object.hull) throw std::invalid_argument("CameraView::sees: object " + std::to_string(object.id) + " is not prepared");
  std::vector<Eigen::Vector3d> points;
  points.reserve(object.hull->vertices.size());
  for (const auto& v : object.hull->vertices) points.push_back(object.pose * v.cast<double>());
  return sees(points);
}

}  // namespace gpipm::sim
