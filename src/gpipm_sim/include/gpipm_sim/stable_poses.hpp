#pragma once
// How an object can rest on a plane: on a face of its convex hull over which its centre of mass lies.
#include <Eigen/Geometry>

#include <vector>

#include "gpipm_sim/triangle_mesh.hpp"

namespace gpipm::sim {

struct StablePose {
  // Turns the model so that the support face's outward normal points down (-z); the face is then horizontal.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d support_normal = -Eigen::Vector3d::UnitZ();  // outward, model frame
  double margin = 0;       // metres from the centre of mass's projection to the nearest edge of the support polygon
  double probability = 0;  // solid angle of the support face seen from the centre of mass, over all stable faces
  double com_height = 0;   // centre of mass above the plane when resting
};

struct StablePoseOptions {
  double min_margin = 1e-4;            // metres; a face whose CoM projection is closer to an edge is not stable
  double coplanar_angle = 2e-3;        // radians: hull triangles this close in normal form one support face
  double min_probability = 0.0;        // drop rarer poses (after normalising)
};

// Sorted by probability, most likely first. The hull and the centre of mass are computed here (solid, uniform
// density). Throws HullError for a flat or degenerate mesh.
std::vector<StablePose> stable_poses(const TriangleMesh& mesh, const StablePoseOptions& options = {});

// The pose that puts `mesh`, turned by `rotation` and then by `yaw` about the vertical, with its lowest point on
// z = table_height and its centre of mass over `xy`.
Eigen::Isometry3d resting_pose(const TriangleMesh& mesh, const Eigen::Matrix3d& rotation, double yaw,
                               const Eigen::Vector2d& xy, double table_height);

}  // namespace gpipm::sim
