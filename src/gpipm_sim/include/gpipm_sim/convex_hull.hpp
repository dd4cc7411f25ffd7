#pragma once
// The 3D convex hull (quickhull): the surface an object rests on, and the outline of its footprint.
#include <Eigen/Core>

#include <stdexcept>
#include <vector>

#include "gpipm_sim/triangle_mesh.hpp"

namespace gpipm::sim {

class HullError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A closed triangle mesh with outward (counter-clockwise) faces, made of the hull vertices only.
// Throws HullError for fewer than 4 points or points that are (numerically) coplanar.
TriangleMesh convex_hull(const std::vector<Eigen::Vector3f>& points);
inline TriangleMesh convex_hull(const TriangleMesh& mesh) { return convex_hull(mesh.vertices); }

// 2D convex hull (Andrew's monotone chain), counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> points);

}  // namespace gpipm::sim
