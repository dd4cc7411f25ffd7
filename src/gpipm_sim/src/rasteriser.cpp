#include "gpipm_sim/rasteriser.hpp"

#include <algorithm>
#include <cmath>

namespace gpipm::sim {

namespace {

constexpr int kSubpixelBits = 8;
constexpr int64_t kOne = int64_t(1) << kSubpixelBits;
// Vertices further out than this (pixels) are not snapped safely into 64-bit edge functions; such triangles
// only arise from surfaces grazing the near plane far off the image and are skipped.
constexpr double kMaxCoordinate = double(int64_t(1) << 21);

int64_t floor_div(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
int64_t ceil_div(int64_t a, int64_t b) { return -floor_div(-a, b); }

}  // namespace

void DepthBuffer::reset(int w, int h) {
  width = w;
  height = h;
  inverse_depth.assign(static_cast<std::size_t>(w) * h, 0.0f);
  triangle.assign(static_cast<std::size_t>(w) * h, -1);
}

Rasteriser::Rasteriser(const CameraIntrinsics& intrinsics) : k_(intrinsics) { k_.validate(); }

void Rasteriser::draw(const std::vector<Eigen::Vector3f>& v, const std::vector<Face>& faces, int32_t first_id,
                      DepthBuffer& buffer) const {
  for (std::size_t f = 0; f < faces.size(); ++f) {
    draw_triangle(v[faces[f][0]], v[faces[f][1]], v[faces[f][2]], first_id + static_cast<int32_t>(f), buffer);
  }
}

void Rasteriser::draw_triangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                               int32_t id, DepthBuffer& buffer) const {
  const float near_z = static_cast<float>(k_.near_plane);
  const bool in_a = a.z() >= near_z, in_b = b.z() >= near_z, in_c = c.z() >= near_z;
  if (in_a && in_b && in_c) {
    const Eigen::Vector3f tri[3] = {a, b, c};
    draw_projected(tri, id, buffer);
    return;
  }
  if (!in_a && !in_b && !in_c) return;
  // Clip the polygon against z = near (Sutherland-Hodgman with one plane), then draw it as a fan.
  const Eigen::Vector3f in[3] = {a, b, c};
  Eigen::Vector3f out[4];
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3f& p = in[i];
    const Eigen::Vector3f& q = in[(i + 1) % 3];
    const bool p_in = p.z() >= near_z, q_in = q.z() >= near_z;
    if (p_in) out[n++] = p;
    if (p_in != q_in) {
      const float t = (near_z - p.z()) / (q.z() - p.z());
      out[n] = p + t * (q - p);
      out[n].z() = near_z;
      ++n;
    }
  }
  for (int i = 1; i + 1 < n; ++i) {
    const Eigen::Vector3f tri[3] = {out[0], out[i], out[i + 1]};
    draw_projected(tri, id, buffer);
  }
}

void Rasteriser::draw_projected(const Eigen::Vector3f* v, int32_t id, DepthBuffer& buffer) const {
  int64_t x[3], y[3];
  float iz[3];
  for (int i = 0; i < 3; ++i) {
    const double inv = 1.0 / v[i].z();
    const double px = k_.fx * v[i].x() * inv + k_.cx;
    const double py = k_.fy * v[i].y() * inv + k_.cy;
    if (!(std::abs(px) < kMaxCoordinate && std::abs(py) < kMaxCoordinate)) return;
    x[i] = std::llround(px * kOne);
    y[i] = std::llround(py * kOne);
    iz[i] = static_cast<float>(inv);
  }
  int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
  if (area == 0) return;
  if (area < 0) {  // both windings are drawn: the z-buffer, not culling, decides what is seen
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
    std::swap(iz[1], iz[2]);
    area = -area;
  }
  const int64_t min_x = std::max<int64_t>(0, ceil_div(std::min({x[0], x[1], x[2]}), kOne));
  const int64_t max_x = std::min<int64_t>(buffer.width - 1, floor_div(std::max({x[0], x[1], x[2]}), kOne));
  const int64_t min_y = std::max<int64_t>(0, ceil_div(std::min({y[0], y[1], y[2]}), kOne));
  const int64_t max_y = std::min<int64_t>(buffer.height - 1, floor_div(std::max({y[0], y[1], y[2]}), kOne));
  if (min_x > max_x || min_y > max_y) return;

  // Edge i runs between the two vertices other than i; its function is i's barycentric weight times the area.
  int64_t dx[3], dy[3], row[3], bias[3];
  const int64_t px0 = min_x * kOne, py0 = min_y * kOne;
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    dx[i] = x[k] - x[j];
    dy[i] = y[k] - y[j];
    row[i] = dx[i] * (py0 - y[j]) - dy[i] * (px0 - x[j]);
    // Top-left rule: a pixel centre exactly on an edge belongs to the triangle only for top and left edges.
    const bool top_left = dy[i] < 0 || (dy[i] == 0 && dx[i] > 0);
    bias[i] = top_left ? 0 : -1;
  }
  const float scale = 1.0f / static_cast<float>(area);
  const float f0 = iz[0] * scale, f1 = iz[1] * scale, f2 = iz[2] * scale;
  for (int64_t py = min_y; py <= max_y; ++py) {
    int64_t w0 = row[0], w1 = row[1], w2 = row[2];
    float* depth_row = buffer.inverse_depth.data() + py * buffer.width;
    int32_t* id_row = buffer.triangle.data() + py * buffer.width;
    for (int64_t px = min_x; px <= max_x; ++px) {
      if ((w0 + bias[0]) >= 0 && (w1 + bias[1]) >= 0 && (w2 + bias[2]) >= 0) {
        const float inv_z = static_cast<float>(w0) * f0 + static_cast<float>(w1) * f1 + static_cast<float>(w2) * f2;
        if (inv_z > depth_row[px]) {
          depth_row[px] = inv_z;
          id_row[px] = id;
        }
      }
      w0 -= dy[0] * kOne;
      w1 -= dy[1] * kOne;
      w2 -= dy[2] * kOne;
    }
    row[0] += dx[0] * kOne;
    row[1] += dx[1] * kOne;
    row[2] += dx[2] * kOne;
  }
}

}  // namespace gpipm::sim
