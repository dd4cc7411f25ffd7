#include "gpipm_sim/footprint.hpp"

#include <algorithm>
#include <limits>

#include "gpipm_sim/convex_hull.hpp"

namespace gpipm::sim {

Polygon2 footprint(const TriangleMesh& hull, const Eigen::Isometry3d& pose) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(hull.vertices.size());
  for (const auto& v : hull.vertices) points.push_back((pose * v.cast<double>()).head<2>());
  return convex_hull_2d(std::move(points));
}

namespace {

// Gap along the outward normals of a's edges: how far b lies beyond a's sides.
double gap_along_edges(const Polygon2& a, const Polygon2& b) {
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector2d edge = a[(i + 1) % a.size()] - a[i];
    if (edge.squaredNorm() <= 0) continue;
    const Eigen::Vector2d outward = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    double a_max = -std::numeric_limits<double>::infinity();
    for (const auto& p : a) a_max = std::max(a_max, outward.dot(p));
    double b_min = std::numeric_limits<double>::infinity();
    for (const auto& p : b) b_min = std::min(b_min, outward.dot(p));
    best = std::max(best, b_min - a_max);
  }
  return best;
}

}  // namespace

double polygon_gap(const Polygon2& a, const Polygon2& b) {
  return std::max(gap_along_edges(a, b), gap_along_edges(b, a));
}

double margin_inside_rectangle(const Polygon2& polygon, const Eigen::Vector2d& half_size) {
  double margin = std::numeric_limits<double>::infinity();
  for (const auto& p : polygon) {
    margin = std::min({margin, half_size.x() - p.x(), half_size.x() + p.x(), half_size.y() - p.y(),
                       half_size.y() + p.y()});
  }
  return margin;
}

}  // namespace gpipm::sim
