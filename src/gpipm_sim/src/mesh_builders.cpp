#include "gpipm_sim/mesh_builders.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gpipm::sim {

TriangleMesh make_box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  TriangleMesh mesh;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    mesh.vertices.push_back((centre + corner).cast<float>());
  }
  // Two triangles per side, counter-clockwise seen from outside.
  const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.faces.push_back({q[0], q[1], q[2]});
    mesh.faces.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

TriangleMesh make_lathe(const std::vector<Eigen::Vector2d>& profile, int segments) {
  if (profile.size() < 3) throw std::invalid_argument("lathe profile: need at least 3 points");
  if (segments < 3) throw std::invalid_argument("lathe: need at least 3 segments, got " + std::to_string(segments));
  const double on_axis = 1e-12;
  if (std::abs(profile.front().x()) > on_axis || std::abs(profile.back().x()) > on_axis) {
    throw std::invalid_argument("lathe profile: must start and end on the axis (r = 0)");
  }
  for (std::size_t i = 1; i + 1 < profile.size(); ++i) {
    if (profile[i].x() <= on_axis) {
      throw std::invalid_argument("lathe profile: point " + std::to_string(i) + " touches the axis");
    }
  }
  TriangleMesh mesh;
  const std::size_t rings = profile.size();
  // ring_start[i]: first vertex of ring i; the two poles are one vertex each.
  std::vector<uint32_t> ring_start(rings);
  for (std::size_t i = 0; i < rings; ++i) {
    ring_start[i] = static_cast<uint32_t>(mesh.vertices.size());
    const double r = profile[i].x(), z = profile[i].y();
    if (i == 0 || i + 1 == rings) {
      mesh.vertices.emplace_back(0.0f, 0.0f, static_cast<float>(z));
      continue;
    }
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * M_PI * j / segments;
      mesh.vertices.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)),
                                 static_cast<float>(z));
    }
  }
  auto vertex = [&](std::size_t ring, int j) -> uint32_t {
    if (ring == 0 || ring + 1 == rings) return ring_start[ring];
    return ring_start[ring] + static_cast<uint32_t>(j % segments);
  };
  for (std::size_t i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = vertex(i, j), b = vertex(i, j + 1), c = vertex(i + 1, j + 1), d = vertex(i + 1, j);
      if (a != b) mesh.faces.push_back({a, b, c});
      if (c != d) mesh.faces.push_back({a, c, d});
    }
  }
  return mesh;
}

TriangleMesh make_tube(const std::vector<Eigen::Vector3d>& path, const std::vector<double>& radii, int segments) {
  if (path.size() < 2 || radii.size() != path.size()) {
    throw std::invalid_argument("tube: need at least 2 path points and one radius per point");
  }
  if (segments < 3) throw std::invalid_argument("tube: need at least 3 segments");
  const std::size_t n = path.size();
  std::vector<Eigen::Vector3d> tangents(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d t = path[std::min(k + 1, n - 1)] - path[k == 0 ? 0 : k - 1];
    if (t.norm() <= 0) throw std::invalid_argument("tube: repeated path point " + std::to_string(k));
    tangents[k] = t.normalized();
  }
  // Parallel transport of a normal along the path, so that the rings do not twist.
  Eigen::Vector3d normal = tangents[0].unitOrthogonal();
  TriangleMesh mesh;
  for (std::size_t k = 0; k < n; ++k) {
    normal = (normal - normal.dot(tangents[k]) * tangents[k]).normalized();
    const Eigen::Vector3d binormal = tangents[k].cross(normal);
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * M_PI * j / segments;
      mesh.vertices.push_back((path[k] + radii[k] * (std::cos(a) * normal + std::sin(a) * binormal)).cast<float>());
    }
  }
  auto ring = [&](std::size_t k, int j) { return static_cast<uint32_t>(k * segments + (j % segments)); };
  for (std::size_t k = 0; k + 1 < n; ++k) {
    for (int j = 0; j < segments; ++j) {
      mesh.faces.push_back({ring(k, j), ring(k, j + 1), ring(k + 1, j + 1)});
      mesh.faces.push_back({ring(k, j), ring(k + 1, j + 1), ring(k + 1, j)});
    }
  }
  const auto start = static_cast<uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back(path.front().cast<float>());
  mesh.vertices.push_back(path.back().cast<float>());
  for (int j = 0; j < segments; ++j) {
    mesh.faces.push_back({start, ring(0, j + 1), ring(0, j)});
    mesh.faces.push_back({start + 1, ring(n - 1, j), ring(n - 1, j + 1)});
  }
  return mesh;
}

TriangleMesh make_sphere(double radius, int segments, int rings, const Eigen::Vector3d& centre) {
  std::vector<Eigen::Vector2d> profile;
  for (int i = 0; i <= rings; ++i) {
    const double a = -M_PI / 2 + M_PI * i / rings;
    profile.emplace_back(i == 0 || i == rings ? 0.0 : radius * std::cos(a), radius * std::sin(a));
  }
  TriangleMesh mesh = make_lathe(profile, segments);
  for (auto& v : mesh.vertices) v += centre.cast<float>();
  return mesh;
}

}  // namespace gpipm::sim
