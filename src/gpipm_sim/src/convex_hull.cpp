#include "gpipm_sim/convex_hull.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

namespace gpipm::sim {

namespace {

struct HullFace {
  int v[3];
  Eigen::Vector3d normal;
  double offset;  // normal . x + offset = signed distance
  bool alive = true;
  std::vector<int> outside;  // points above this face, not yet on the hull
};

uint64_t edge_key(int a, int b) { return (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) | static_cast<uint32_t>(b); }

class Quickhull {
 public:
  explicit Quickhull(const std::vector<Eigen::Vector3f>& input) {
    points_.reserve(input.size());
    for (const auto& p : input) points_.push_back(p.cast<double>());
  }

  TriangleMesh run() {
    if (points_.size() < 4) {
      throw HullError("convex hull: need at least 4 points, got " + std::to_string(points_.size()));
    }
    Eigen::Vector3d lo = points_[0], hi = points_[0];
    for (const auto& p : points_) {
      if (!p.allFinite()) throw HullError("convex hull: a point is not finite");
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    // Float input: points on one plane scatter by float rounding, so the tolerance follows the extent.
    eps_ = 1e-6 * std::max((hi - lo).norm(), 1e-12);
    initial_simplex();
    for (std::size_t fi = 0; fi < faces_.size(); ++fi) {
      if (!faces_[fi].alive || faces_[fi].outside.empty()) continue;
      add_point(static_cast<int>(fi));
    }
    return to_mesh();
  }

 private:
  double distance(const HullFace& f, const Eigen::Vector3d& p) const { return f.normal.dot(p) + f.offset; }

  int make_face(int a, int b, int c) {
    HullFace f;
    f.v[0] = a;
    f.v[1] = b;
    f.v[2] = c;
    Eigen::Vector3d n = (points_[b] - points_[a]).cross(points_[c] - points_[a]);
    const double len = n.norm();
    f.normal = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
    f.offset = -f.normal.dot(points_[a]);
    const int id = static_cast<int>(faces_.size());
    faces_.push_back(std::move(f));
    for (int k = 0; k < 3; ++k) edges_[edge_key(faces_[id].v[k], faces_[id].v[(k + 1) % 3])] = id;
    return id;
  }

  void initial_simplex() {
    const int n = static_cast<int>(points_.size());
    // The two most distant of the six axis extremes, then the point furthest from their line and from their plane.
    int extremes[6] = {0, 0, 0, 0, 0, 0};
    for (int i = 0; i < n; ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        if (points_[i][axis] < points_[extremes[2 * axis]][axis]) extremes[2 * axis] = i;
        if (points_[i][axis] > points_[extremes[2 * axis + 1]][axis]) extremes[2 * axis + 1] = i;
      }
    }
    int a = extremes[0], b = extremes[1];
    double best = -1;
    for (int i = 0; i < 6; ++i) {
      for (int j = i + 1; j < 6; ++j) {
        const double d = (points_[extremes[i]] - points_[extremes[j]]).squaredNorm();
        if (d > best) {
          best = d;
          a = extremes[i];
          b = extremes[j];
        }
      }
    }
    if (std::sqrt(best) <= eps_) throw HullError("convex hull: all points coincide");
    const Eigen::Vector3d ab = (points_[b] - points_[a]).normalized();
    int c = -1;
    best = eps_;
    for (int i = 0; i < n; ++i) {
      const double d = (points_[i] - points_[a]).cross(ab).norm();
      if (d > best) {
        best = d;
        c = i;
      }
    }
    if (c < 0) throw HullError("convex hull: all points are collinear");
    const Eigen::Vector3d normal = (points_[b] - points_[a]).cross(points_[c] - points_[a]).normalized();
    int d = -1;
    best = eps_;
    for (int i = 0; i < n; ++i) {
      const double dist = std::abs(normal.dot(points_[i] - points_[a]));
      if (dist > best) {
        best = dist;
        d = i;
      }
    }
    if (d < 0) throw HullError("convex hull: all points are coplanar (a flat object has no solid hull)");
    // Orient the tetrahedron so that every face looks away from its centroid.
    if (normal.dot(points_[d] - points_[a]) > 0) std::swap(b, c);
    make_face(a, b, c);
    make_face(a, d, b);
    make_face(b, d, c);
    make_face(c, d, a);
    for (int i = 0; i < n; ++i) {
      if (i == a || i == b || i == c || i == d) continue;
      assign(i, 0, faces_.size());
    }
  }

  // Gives point i to the face among [first, end) it is furthest above; points above none are inside.
  void assign(int i, std::size_t first, std::size_t end) {
    int best_face = -1;
    double best = eps_;
    for (std::size_t f = first; f < end; ++f) {
      if (!faces_[f].alive) continue;
      const double d = distance(faces_[f], points_[i]);
      if (d > best) {
        best = d;
        best_face = static_cast<int>(f);
      }
    }
    if (best_face >= 0) faces_[best_face].outside.push_back(i);
  }

  void add_point(int start) {
    // The furthest outside point of this face is certainly a hull vertex.
    const auto& out = faces_[start].outside;
    int apex = out.front();
    double best = -1;
    for (int i : out) {
      const double d = distance(faces_[start], points_[i]);
      if (d > best) {
        best = d;
        apex = i;
      }
    }
    const Eigen::Vector3d& p = points_[apex];

    // The faces the apex sees, grown from `start` across shared edges; the edges to faces it does not see form
    // the horizon, each kept in the direction of its visible face.
    std::vector<int> visible{start};
    std::vector<std::pair<int, int>> horizon;
    std::unordered_map<int, bool> seen{{start, true}};
    for (std::size_t k = 0; k < visible.size(); ++k) {
      const HullFace& f = faces_[visible[k]];
      for (int e = 0; e < 3; ++e) {
        const int a = f.v[e], b = f.v[(e + 1) % 3];
        const auto it = edges_.find(edge_key(b, a));
        if (it == edges_.end()) continue;  // cannot happen on a closed hull
        const int nb = it->second;
        if (seen.count(nb)) {
          if (!seen[nb]) horizon.emplace_back(a, b);
          continue;
        }
        const bool sees = distance(faces_[nb], p) > eps_;
        seen[nb] = sees;
        if (sees) {
          visible.push_back(nb);
        } else {
          horizon.emplace_back(a, b);
        }
      }
    }
    // A face first met as not visible from one side may be reached again: every edge towards it is horizon.
    std::vector<int> orphans;
    for (int fi : visible) {
      HullFace& f = faces_[fi];
      f.alive = false;
      for (int e = 0; e < 3; ++e) {
        const auto it = edges_.find(edge_key(f.v[e], f.v[(e + 1) % 3]));
        if (it != edges_.end() && it->second == fi) edges_.erase(it);
      }
      for (int i : f.outside) {
        if (i != apex) orphans.push_back(i);
      }
      f.outside.clear();
      f.outside.shrink_to_fit();
    }
    const std::size_t first_new = faces_.size();
    for (const auto& [a, b] : horizon) make_face(a, b, apex);
    for (int i : orphans) assign(i, first_new, faces_.size());
  }

  TriangleMesh to_mesh() const {
    TriangleMesh mesh;
    std::vector<int> remap(points_.size(), -1);
    for (const HullFace& f : faces_) {
      if (!f.alive) continue;
      Face out;
      for (int k = 0; k < 3; ++k) {
        int& r = remap[f.v[k]];
        if (r < 0) {
          r = static_cast<int>(mesh.vertices.size());
          mesh.vertices.push_back(points_[f.v[k]].cast<float>());
        }
        out[k] = static_cast<uint32_t>(r);
      }
      mesh.faces.push_back(out);
    }
    return mesh;
  }

  std::vector<Eigen::Vector3d> points_;
  std::vector<HullFace> faces_;
  std::unordered_map<uint64_t, int> edges_;  // directed edge -> the face it belongs to
  double eps_ = 0;
};

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

TriangleMesh convex_hull(const std::vector<Eigen::Vector3f>& points) { return Quickhull(points).run(); }

std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace gpipm::sim
