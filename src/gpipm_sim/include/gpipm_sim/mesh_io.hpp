#pragma once
// Mesh files: PLY (ASCII, binary little- and big-endian) and Wavefront OBJ, read into a TriangleMesh.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "gpipm_sim/triangle_mesh.hpp"

namespace gpipm::sim {

// What is wrong and where: the message starts with "<file>:<line>:" for text, "<file>: byte <offset>:" for
// binary data, "<file>:" for whole-file problems.
class MeshError : public std::runtime_error {
 public:
  MeshError(const std::string& file, const std::string& where, const std::string& what);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

struct MeshReadOptions {
  // A declared or counted size beyond these is refused before anything is allocated for it.
  std::size_t max_vertices = 2'000'000;
  std::size_t max_faces = 4'000'000;
  std::size_t max_file_bytes = std::size_t(512) << 20;
  // Edges shared by more than two faces make inside and outside ambiguous: refused unless allowed.
  bool allow_non_manifold = false;
  // Open surfaces (boundary edges: scans with holes) are allowed unless this is set.
  bool require_closed = false;
};

TriangleMesh read_ply(const std::string& path, const MeshReadOptions& options = {});
TriangleMesh read_obj(const std::string& path, const MeshReadOptions& options = {});
// By extension (.ply, .obj, any case); MeshError for anything else.
TriangleMesh read_mesh(const std::string& path, const MeshReadOptions& options = {});

// Writes vertices, faces and (when the mesh has several colours) per-vertex colours. Throws MeshError naming the
// path when the file cannot be written.
void write_ply(const TriangleMesh& mesh, const std::string& path, bool binary = true);
void write_obj(const TriangleMesh& mesh, const std::string& path);

}  // namespace gpipm::sim
