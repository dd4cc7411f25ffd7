#pragma once
// The virtual RGB-D camera: renders a world into depth, colour, ground-truth object ids and an organized point
// cloud, the way a Kinect-class sensor would see it.
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/depth_noise.hpp"
#include "gpipm_sim/random.hpp"
#include "gpipm_sim/rasteriser.hpp"
#include "gpipm_sim/world.hpp"

namespace gpipm::sim {

constexpr int32_t kNoObject = -1;  // id of pixels that see nothing
constexpr int32_t kTableId = 0;    // id of pixels that see the table

struct CloudPoint {
  float x, y, z;     // camera frame, metres; NaN where there is no depth
  uint8_t r, g, b;
};

// Organized: point (u, v) is points[v * width + u]. Convert to pcl::PointXYZRGBA (or a PointCloud2) field by field.
struct OrganizedCloud {
  uint32_t width = 0, height = 0;
  std::vector<CloudPoint> points;
  bool is_dense = false;  // false: there are NaN points
};

struct RgbdFrame {
  CameraIntrinsics intrinsics;
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();
  std::vector<float> depth;        // metres along the optical axis (z), NaN = no depth; row-major width x height
  std::vector<Rgb8> colour;        // Lambert-shaded, black where nothing is seen
  std::vector<int32_t> object_id;  // kNoObject, kTableId or the WorldObject id; from the geometry, before noise
  OrganizedCloud cloud;
  double render_milliseconds = 0;  // rasterisation, shading and noise

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  std::size_t index(int u, int v) const { return static_cast<std::size_t>(v) * intrinsics.width + u; }
};

class RgbdCamera {
 public:
  // Throws std::invalid_argument for bad intrinsics.
  explicit RgbdCamera(CameraIntrinsics intrinsics = {},
                      Eigen::Isometry3d world_T_camera = default_camera_pose(Table{}),
                      DepthNoiseOptions noise = {}, uint64_t seed = 1);

  // Objects must be prepared (prepare(world)); unprepared objects are prepared on a copy. The noise draws
  // continue from frame to frame; reseed() restarts them.
  RgbdFrame render(const World& world);
  // The same into `frame`, keeping its buffers' capacity: a sensor rendering every cycle reuses one frame instead
  // of allocating megabytes each time.
  void render(const World& world, RgbdFrame& frame);

  void set_pose(const Eigen::Isometry3d& world_T_camera) { pose_ = world_T_camera; }
  const Eigen::Isometry3d& pose() const { return pose_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  DepthNoiseOptions& noise() { return noise_; }
  void reseed(uint64_t seed) { random_ = Random(seed); }

 private:
  CameraIntrinsics intrinsics_;
  Eigen::Isometry3d pose_;
  DepthNoiseOptions noise_;
  Random random_;
  Rasteriser rasteriser_;
  // Kept from frame to frame for their capacity.
  DepthBuffer buffer_;
  std::vector<std::vector<Eigen::Vector3f>> camera_vertices_;  // per drawn mesh: the table, then each object
  std::vector<float> cos_incidence_;
};

}  // namespace gpipm::sim
