#pragma once
// Closed surfaces from a few numbers: the pieces the parametric household models are made of.
#include <Eigen/Core>

#include <vector>

#include "gpipm_sim/triangle_mesh.hpp"

namespace gpipm::sim {

// Axis-aligned box with its centre at `centre`; 12 outward faces.
TriangleMesh make_box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

// A solid of revolution about the z axis from a profile of (r, z) points. The profile must start and end on the
// axis (r = 0) and nowhere else touch it; traversed so that the solid lies on its left (bottom centre, outwards,
// up, back to the top centre), the faces point outwards. Thin-walled vessels are one profile: outside up,
// over the rim, inside down. Throws std::invalid_argument for a profile that breaks these rules.
TriangleMesh make_lathe(const std::vector<Eigen::Vector2d>& profile, int segments);

// A tube of circular cross-section swept along a polyline (at least 2 points, one radius per point, all > 0),
// closed by flat caps at both ends.
TriangleMesh make_tube(const std::vector<Eigen::Vector3d>& path, const std::vector<double>& radii, int segments);

// A sphere as a lathe of `rings` latitude steps.
TriangleMesh make_sphere(double radius, int segments, int rings, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

}  // namespace gpipm::sim
