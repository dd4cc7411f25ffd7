#pragma once
// Pinhole camera model and where the camera is: the optical frame has z forward, x right, y down (as PCL clouds).
#include <Eigen/Geometry>

#include <vector>

#include "gpipm_sim/world.hpp"

namespace gpipm::sim {

struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 525.0, fy = 525.0;  // Kinect-class focal length in pixels
  double cx = 319.5, cy = 239.5;  // principal point; pixel (u, v) has its centre at (u, v)
  double near_plane = 0.05;       // metres: closer surfaces are clipped
  // Throws std::invalid_argument naming the first bad value.
  void validate() const;
};

// world_T_camera for a camera at `eye` looking at `target`, with `up` (world) pointing up in the image.
Eigen::Isometry3d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                          const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

// The default viewpoint: `distance` metres from the table centre, on the -y side, `elevation_degrees` above the
// table plane, looking at the centre of the table top (like a robot's head camera or a Kinect on a tripod).
Eigen::Isometry3d default_camera_pose(const Table& table, double distance = 0.9, double elevation_degrees = 50.0,
                                      double azimuth_degrees = 0.0);

// What one camera sees: used to keep objects where the robot can look at them again.
struct CameraView {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();
  double margin_pixels = 8.0;  // a point this close to the image border counts as out of view

  // True when every point (world frame) is beyond the near plane and projects at least margin_pixels inside the
  // image. Occlusion is not considered.
  bool sees(const std::vector<Eigen::Vector3d>& world_points) const;
  // The object's hull, at its pose, seen whole; the object must be prepared.
  bool sees(const WorldObject& object) const;
  // The share of the points (of the prepared object's hull at its pose) that sees() would accept one by one:
  // 1 = seen whole, 0 = wholly out of view (or empty). Occlusion is not considered.
  double visible_fraction(const std::vector<Eigen::Vector3d>& world_points) const;
  double visible_fraction(const WorldObject& object) const;
  // Where the camera stands, seen from above: its position on the table plane (x, y).
  Eigen::Vector2d ground_position() const { return world_T_camera.translation().head<2>(); }
};

// The default camera (default_camera_pose, default intrinsics) as a CameraView.
CameraView default_camera_view(const Table& table, double distance = 0.9, double elevation_degrees = 50.0,
                               double azimuth_degrees = 0.0);

}  // namespace gpipm::sim
