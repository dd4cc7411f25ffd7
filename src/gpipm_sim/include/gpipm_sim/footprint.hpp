#pragma once
// What an object covers of the table seen from above: the convex outline of its hull, used to keep objects apart.
#include <Eigen/Geometry>

#include <vector>

#include "gpipm_sim/triangle_mesh.hpp"

namespace gpipm::sim {

using Polygon2 = std::vector<Eigen::Vector2d>;  // convex, counter-clockwise

// The convex outline of `hull` (or any mesh) moved by `pose`, projected onto the x-y plane.
Polygon2 footprint(const TriangleMesh& hull, const Eigen::Isometry3d& pose);

// The largest gap between the two polygons along an edge normal of either (separating axes): negative when they
// overlap, otherwise a lower bound of their distance (exact when the closest features are an edge and a vertex).
double polygon_gap(const Polygon2& a, const Polygon2& b);

// The smallest distance from the polygon to the edges of the rectangle |x| <= half.x, |y| <= half.y; negative when
// part of the polygon is outside.
double margin_inside_rectangle(const Polygon2& polygon, const Eigen::Vector2d& half_size);

}  // namespace gpipm::sim
