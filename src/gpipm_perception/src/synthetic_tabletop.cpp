#include "gpipm_perception/synthetic_tabletop.hpp"

#include "gpipm_perception/cloud_io.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace gpipm::perception {


namespace {

struct Shape {
  bool cylinder;
  Eigen::Vector3d centre;  // box: centre; cylinder: centre of the base
  Eigen::Vector3d half;    // box half extents; cylinder: (radius, radius, height)
  uint32_t rgb;
};

// Ray-box intersection (slab method); returns the entry distance or infinity.
double hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Shape& s) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double lo = s.centre[a] - s.half[a], hi = s.centre[a] + s.half[a];
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < lo || o[a] > hi) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0 > 0 ? t0 : std::numeric_limits<double>::infinity();
}

// Vertical cylinder standing on z = centre.z: side wall and top cap.
double hit_cylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Shape& s) {
  const double r = s.half.x(), h = s.half.z();
  const double ox = o.x() - s.centre.x(), oy = o.y() - s.centre.y();
  double best = std::numeric_limits<double>::infinity();
  const double a = d.x() * d.x() + d.y() * d.y();
  const double b = 2 * (ox * d.x() + oy * d.y());
  const double c = ox * ox + oy * oy - r * r;
  const double disc = b * b - 4 * a * c;
  if (a > 1e-12 && disc >= 0) {
    const double t = (-b - std::sqrt(disc)) / (2 * a);
    const double z = o.z() + t * d.z();
    if (t > 0 && z >= s.centre.z() && z <= s.centre.z() + h) best = t;
  }
  if (std::abs(d.z()) > 1e-12) {
    const double t = (s.centre.z() + h - o.z()) / d.z();
    const double x = ox + t * d.x(), y = oy + t * d.y();
    if (t > 0 && x * x + y * y <= r * r) best = std::min(best, t);
  }
  return best;
}

float pack_rgb(uint32_t rgb) {
  float f;
  std::memcpy(&f, &rgb, 4);
  return f;
}

}  // namespace

sensor_msgs::msg::PointCloud2 make_synthetic_tabletop(const SyntheticTabletopOptions& opt) {
  // World: table top at z = 0 spanning x in [-0.6, 0.6], y in [-0.4, 0.5]; camera 0.9 m above, 0.8 m back.
  const Eigen::Vector3d eye(0, -0.8, 0.9), target(0, 0.1, 0);
  const Eigen::Vector3d fwd = (target - eye).normalized();
  const Eigen::Vector3d right = fwd.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = fwd.cross(right);
  Eigen::Matrix3d cam_to_world;  // columns: camera x (right), y (down), z (forward) in world
  cam_to_world << right, down, fwd;

  std::mt19937 rng(opt.seed);
  std::uniform_real_distribution<double> ux(-0.4, 0.4), uy(-0.25, 0.35), usize(0.03, 0.07), uh(0.06, 0.2);
  const uint32_t palette[] = {0xd03030, 0x30a030, 0x3050d0, 0xe0c020, 0xa040c0, 0x20b0b0, 0xe07020, 0x808080};
  std::vector<Shape> shapes;
  for (uint32_t i = 0; i < opt.objects && shapes.size() < 64; ++i) {
    for (int attempt = 0; attempt < 50; ++attempt) {
      Shape s;
      s.cylinder = (rng() % 2) == 0;
      const double r = usize(rng), h = uh(rng);
      s.half = Eigen::Vector3d(r, s.cylinder ? r : usize(rng), s.cylinder ? h : h / 2);
      s.centre = Eigen::Vector3d(ux(rng), uy(rng), s.cylinder ? 0.0 : h / 2);
      s.rgb = palette[i % 8];
      bool overlaps = false;  // keep 3 cm between footprints so each object is its own cluster
      for (const auto& o : shapes)
        overlaps |= std::abs(o.centre.x() - s.centre.x()) < o.half.x() + s.half.x() + 0.03 &&
                    std::abs(o.centre.y() - s.centre.y()) < o.half.y() + s.half.y() + 0.03;
      if (!overlaps) {
        shapes.push_back(s);
        break;
      }
    }
  }

  sensor_msgs::msg::PointCloud2 m;
  m.header.frame_id = "camera_optical";
  m.width = opt.width;
  m.height = opt.height;
  set_xyz_color_layout(m, "rgb", sensor_msgs::msg::PointField::FLOAT32);
  m.row_step = m.point_step * m.width;
  m.data.resize(static_cast<size_t>(m.row_step) * m.height);
  m.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double cx = (opt.width - 1) / 2.0, cy = (opt.height - 1) / 2.0;
  for (uint32_t v = 0; v < opt.height; ++v) {
    for (uint32_t u = 0; u < opt.width; ++u) {
      const Eigen::Vector3d ray_cam((u - cx) / opt.fx, (v - cy) / opt.fy, 1.0);  // z = 1: t is the depth
      const Eigen::Vector3d d = cam_to_world * ray_cam;
      double best = std::numeric_limits<double>::infinity();
      uint32_t rgb = 0;
      if (d.z() < 0) {
        const double t = -eye.z() / d.z();
        const Eigen::Vector3d p = eye + t * d;
        if (std::abs(p.x()) <= 0.6 && p.y() >= -0.4 && p.y() <= 0.5) {
          best = t;
          rgb = 0x9c7a54;
        }
      }
      for (const auto& s : shapes) {
        const double t = s.cylinder ? hit_cylinder(eye, d, s) : hit_box(eye, d, s);
        if (t < best) {
          best = t;
          rgb = s.rgb;
        }
      }
      float pt[4] = {nan, nan, nan, 0.0f};
      if (std::isfinite(best) && best < 3.5) {
        const Eigen::Vector3d p = ray_cam * best;
        pt[0] = static_cast<float>(p.x());
        pt[1] = static_cast<float>(p.y());
        pt[2] = static_cast<float>(p.z());
        pt[3] = pack_rgb(rgb);
      }
      std::memcpy(m.data.data() + (static_cast<size_t>(v) * m.width + u) * m.point_step, pt, sizeof pt);
    }
  }
  return m;
}

}  // namespace gpipm::perception
