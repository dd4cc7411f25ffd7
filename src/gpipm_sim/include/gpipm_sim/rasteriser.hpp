#pragma once
// The z-buffer: triangles in the camera frame drawn into per-pixel depth and triangle ids. Edge functions on
// vertices snapped to 1/256 pixel, evaluated exactly in 64-bit integers (so shared edges leave neither gaps nor
// double coverage), top-left fill rule, perspective-correct depth (1/z interpolated in the image), triangles
// crossing the near plane clipped against it.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/triangle_mesh.hpp"

namespace gpipm::sim {

struct DepthBuffer {
  int width = 0, height = 0;
  std::vector<float> inverse_depth;  // 1/z, 0 = nothing drawn
  std::vector<int32_t> triangle;     // id of the nearest triangle, -1 = nothing drawn
  void reset(int w, int h);
  float depth(int u, int v) const {
    const float iz = inverse_depth[static_cast<std::size_t>(v) * width + u];
    return iz > 0 ? 1.0f / iz : 0.0f;
  }
};

class Rasteriser {
 public:
  explicit Rasteriser(const CameraIntrinsics& intrinsics);

  // Draws every face of a mesh whose vertices are already in the camera frame; face f gets id first_id + f.
  void draw(const std::vector<Eigen::Vector3f>& camera_vertices, const std::vector<Face>& faces, int32_t first_id,
            DepthBuffer& buffer) const;

  // One triangle (camera frame).
  void draw_triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, int32_t id,
                     DepthBuffer& buffer) const;

 private:
  void draw_projected(const Eigen::Vector3f* v, int32_t id, DepthBuffer& buffer) const;
  CameraIntrinsics k_;
};

}  // namespace gpipm::sim
