#include "gpipm_sim/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace gpipm::sim {

void TriangleMesh::append(const TriangleMesh& other) {
  const auto offset = static_cast<uint32_t>(vertices.size());
  const std::size_t first = faces.size();
  if (face_colours.empty() && (other.colour != colour || !other.face_colours.empty())) {
    face_colours.assign(faces.size(), colour);
  }
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const Face& f : other.faces) faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  if (!face_colours.empty()) {
    face_colours.resize(faces.size());
    for (std::size_t i = first; i < faces.size(); ++i) face_colours[i] = other.face_colour(i - first);
  }
}

void TriangleMesh::paint(Rgb8 c, std::size_t first_face, std::size_t end_face) {
  if (face_colours.empty()) face_colours.assign(faces.size(), colour);
  end_face = std::min(end_face, faces.size());
  for (std::size_t i = first_face; i < end_face; ++i) face_colours[i] = c;
}

Bounds bounds(const TriangleMesh& mesh) {
  Bounds b;
  if (mesh.vertices.empty()) return b;
  b.min = b.max = mesh.vertices.front().cast<double>();
  for (const auto& v : mesh.vertices) {
    b.min = b.min.cwiseMin(v.cast<double>());
    b.max = b.max.cwiseMax(v.cast<double>());
  }
  return b;
}

namespace {

// Sums over faces relative to a reference point near the mesh, which keeps the tetrahedron sums well conditioned
// for meshes far from the origin.
struct SolidIntegrals {
  double volume = 0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
};

SolidIntegrals integrate(const TriangleMesh& mesh, const Eigen::Vector3d& ref) {
  SolidIntegrals s;
  for (const Face& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>() - ref;
    const Eigen::Vector3d b = mesh.vertices[f[1]].cast<double>() - ref;
    const Eigen::Vector3d c = mesh.vertices[f[2]].cast<double>() - ref;
    const double v = a.dot(b.cross(c)) / 6.0;
    s.volume += v;
    s.first_moment += v * (a + b + c) / 4.0;
  }
  return s;
}

}  // namespace

double volume(const TriangleMesh& mesh) {
  return integrate(mesh, bounds(mesh).centre()).volume;
}

double surface_area(const TriangleMesh& mesh) {
  double area = 0;
  for (const Face& f : mesh.faces) {
    const Eigen::Vector3d a = mesh.vertices[f[0]].cast<double>();
    area += 0.5 * (mesh.vertices[f[1]].cast<double>() - a).cross(mesh.vertices[f[2]].cast<double>() - a).norm();
  }
  return area;
}

Eigen::Vector3d centre_of_mass(const TriangleMesh& mesh) {
  const Bounds b = bounds(mesh);
  const Eigen::Vector3d ref = b.centre();
  const SolidIntegrals s = integrate(mesh, ref);
  const double box_volume = std::max(b.size().prod(), 1e-300);
  if (std::abs(s.volume) > 1e-6 * box_volume) return ref + s.first_moment / s.volume;
  // No enclosed volume to speak of: the shell's area centroid is the best guess.
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double area = 0;
  for (const Face& f : mesh.faces) {
    const Eigen::Vector3d p = mesh.vertices[f[0]].cast<double>();
    const Eigen::Vector3d q = mesh.vertices[f[1]].cast<double>();
    const Eigen::Vector3d r = mesh.vertices[f[2]].cast<double>();
    const double a = 0.5 * (q - p).cross(r - p).norm();
    weighted += a * (p + q + r) / 3.0;
    area += a;
  }
  return area > 0 ? Eigen::Vector3d(weighted / area) : ref;
}

TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& pose) {
  TriangleMesh out = mesh;
  const Eigen::Isometry3f p = pose.cast<float>();
  for (auto& v : out.vertices) v = p * v;
  return out;
}

Eigen::Vector3f face_normal(const TriangleMesh& mesh, std::size_t f) {
  const Face& face = mesh.faces[f];
  const Eigen::Vector3f& a = mesh.vertices[face[0]];
  const Eigen::Vector3f n = (mesh.vertices[face[1]] - a).cross(mesh.vertices[face[2]] - a);
  const float len = n.norm();
  return len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f::Zero();
}

ManifoldReport check_manifold(const TriangleMesh& mesh) {
  ManifoldReport report;
  std::unordered_map<uint64_t, uint32_t> uses;  // undirected edge -> number of faces
  uses.reserve(mesh.faces.size() * 2);
  for (const Face& f : mesh.faces) {
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
      ++report.degenerate_faces;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      uint32_t a = f[k], b = f[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      ++uses[(static_cast<uint64_t>(a) << 32) | b];
    }
  }
  uint64_t smallest = ~0ull;  // the smallest offending edge, so the report does not depend on hash order
  for (const auto& [key, n] : uses) {
    if (n == 1) ++report.boundary_edges;
    if (n > 2) {
      ++report.non_manifold_edges;
      if (key < smallest) {
        smallest = key;
        report.first_non_manifold_edge = {static_cast<uint32_t>(key >> 32), static_cast<uint32_t>(key & 0xffffffffu)};
      }
    }
  }
  return report;
}

}  // namespace gpipm::sim
