#pragma once
// A triangle mesh in metres: what every model, file and hull becomes, and what the camera renders.
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace gpipm::sim {

struct Rgb8 {
  uint8_t r = 200, g = 200, b = 200;
  bool operator==(const Rgb8& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb8& o) const { return !(*this == o); }
};

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(0.0);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(0.0);
  Eigen::Vector3d size() const { return max - min; }
  Eigen::Vector3d centre() const { return 0.5 * (min + max); }
};

using Face = std::array<uint32_t, 3>;

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Face> faces;  // counter-clockwise seen from outside for closed surfaces
  // One colour per face, or empty: then every face has `colour`.
  std::vector<Rgb8> face_colours;
  Rgb8 colour;

  bool empty() const { return faces.empty(); }
  Rgb8 face_colour(std::size_t face) const { return face_colours.empty() ? colour : face_colours[face]; }

  // Appends `other`, keeping its colours (per face), so that a model can be assembled from parts.
  void append(const TriangleMesh& other);
  // Sets face_colours for every face appended from now on; call before append or after building.
  void paint(Rgb8 c, std::size_t first_face, std::size_t end_face);
};

// Axis-aligned bounds of the vertices; zero bounds for an empty mesh.
Bounds bounds(const TriangleMesh& mesh);

// Signed volume by the divergence theorem (positive for outward-facing closed surfaces), cubic metres.
double volume(const TriangleMesh& mesh);

// Centre of mass of the solid enclosed by the surface, uniform density. For a surface that encloses (almost) no
// volume (open, inconsistent), the area-weighted centroid of the faces instead.
Eigen::Vector3d centre_of_mass(const TriangleMesh& mesh);

double surface_area(const TriangleMesh& mesh);

// A copy with every vertex moved by `pose`.
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& pose);

// Unit normal of face `f` (zero for a degenerate face), from the winding order.
Eigen::Vector3f face_normal(const TriangleMesh& mesh, std::size_t f);

// Edges used by more than two faces, boundary edges (used once) and faces with repeated or out-of-range
// vertex indices: what makes a surface unfit to be a solid.
struct ManifoldReport {
  std::size_t non_manifold_edges = 0;  // shared by more than two faces
  std::size_t boundary_edges = 0;      // used by exactly one face
  std::size_t degenerate_faces = 0;    // two equal indices
  std::array<uint32_t, 2> first_non_manifold_edge{0, 0};
  bool closed_manifold() const { return non_manifold_edges == 0 && boundary_edges == 0; }
};
ManifoldReport check_manifold(const TriangleMesh& mesh);

}  // namespace gpipm::sim
