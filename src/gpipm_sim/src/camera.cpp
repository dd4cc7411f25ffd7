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

namespace {

// True when one point (world frame) is beyond the near plane and projects margin_pixels inside the image.
bool in_view(const CameraView& view, const Eigen::Isometry3d& camera_T_world, const Eigen::Vector3d& w) {
  const CameraIntrinsics& k = view.intrinsics;
  const Eigen::Vector3d p = camera_T_world * w;
  if (!(p.z() > k.near_plane)) return false;
  const double u = k.fx * p.x() / p.z() + k.cx;
  const double v = k.fy * p.y() / p.z() + k.cy;
  const double m = view.margin_pixels;
  return u >= m - 0.5 && u <= k.width - 0.5 - m && v >= m - 0.5 && v <= k.height - 0.5 - m;
}

std::vector<Eigen::Vector3d> hull_points(const WorldObject& object, const char* who) {
  if (!object.hull) {
    throw std::invalid_argument(std::string("CameraView::") + who + ": object " + std::to_string(object.id) +
                                " is not prepared");
  }
  std::vector<Eigen::Vector3d> points;
  points.reserve(object.hull->vertices.size());
  for (const auto& v : object.hull->vertices) points.push_back(object.pose * v.cast<double>());
  return points;
}

}  // namespace

bool CameraView::sees(const std::vector<Eigen::Vector3d>& world_points) const {
  const Eigen::Isometry3d camera_T_world = world_T_camera.inverse();
  for (const auto& w : world_points) {
    if (!in_view(*this, camera_T_world, w)) return false;
  }
  return true;
}

double CameraView::visible_fraction(const std::vector<Eigen::Vector3d>& world_points) const {
  if (world_points.empty()) return 0.0;
  const Eigen::Isometry3d camera_T_world = world_T_camera.inverse();
  std::size_t seen = 0;
  for (const auto& w : world_points) seen += in_view(*this, camera_T_world, w) ? 1 : 0;
  return static_cast<double>(seen) / static_cast<double>(world_points.size());
}

CameraView default_camera_view(const Table& table, double distance, double elevation_degrees,
                               double azimuth_degrees) {
  CameraView view;
  view.world_T_camera = default_camera_pose(table, distance, elevation_degrees, azimuth_degrees);
  return view;
}

bool CameraView::sees(const WorldObject& object) const { return sees(hull_points(object, "sees")); }

double CameraView::visible_fraction(const WorldObject& object) const {
  return visible_fraction(hull_points(object, "visible_fraction"));
}

}  // namespace gpipm::sim
