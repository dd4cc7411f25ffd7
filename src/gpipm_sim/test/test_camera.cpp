// The virtual RGB-D camera: exact geometry without noise, the noise model's statistics, occlusion, ids, cloud.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "gpipm_sim/mesh_builders.hpp"
#include "gpipm_sim/frame_picture.hpp"
#include "gpipm_sim/rgbd_camera.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "test_data.hpp"

using namespace gpipm::sim;

namespace {

const double kHeight = 0.75;

World big_table() {
  World world;
  world.table.size = {4.0, 4.0};
  world.table.height = kHeight;
  return world;
}

// Camera straight above the table centre, `distance` over its top, image x along world x.
Eigen::Isometry3d looking_down(double distance, const Eigen::Vector2d& xy = Eigen::Vector2d::Zero()) {
  return look_at({xy.x(), xy.y(), kHeight + distance}, {xy.x(), xy.y(), kHeight}, Eigen::Vector3d::UnitY());
}

DepthNoiseOptions no_noise() {
  DepthNoiseOptions o;
  o.enabled = false;
  return o;
}

DepthNoiseOptions only(bool axial, bool lateral, bool quantisation, bool grazing, bool edges) {
  DepthNoiseOptions o;
  o.axial = axial;
  o.lateral = lateral;
  o.quantisation = quantisation;
  o.grazing_dropout = grazing;
  o.edge_dropout = edges;
  return o;
}

WorldObject box_object(int id, const Eigen::Vector3d& size, const Eigen::Vector3d& bottom_centre) {
  WorldObject o;
  o.id = id;
  o.model.category = "box";
  auto mesh = std::make_shared<TriangleMesh>(make_box(size, {0, 0, 0.5 * size.z()}));
  o.mesh = mesh;
  o.hull = mesh;
  o.pose.translation() = bottom_centre;
  return o;
}

struct Stats {
  double mean = 0, std = 0;
  std::size_t n = 0;
};

Stats stats_of(const RgbdFrame& frame, double truth) {
  Stats s;
  double sum = 0, sum2 = 0;
  for (float z : frame.depth) {
    if (std::isnan(z)) continue;
    sum += z - truth;
    sum2 += (z - truth) * (z - truth);
    ++s.n;
  }
  s.mean = sum / s.n;
  s.std = std::sqrt(sum2 / s.n - s.mean * s.mean);
  return s;
}

}  // namespace

TEST(RgbdCamera, PlaneFacingTheCameraHasItsDistance) {
  RgbdCamera camera({}, looking_down(1.0), no_noise());
  const RgbdFrame frame = camera.render(big_table());
  ASSERT_EQ(frame.depth.size(), 640u * 480u);
  for (std::size_t i = 0; i < frame.depth.size(); ++i) {
    ASSERT_EQ(frame.object_id[i], kTableId);
    ASSERT_NEAR(frame.depth[i], 1.0, 1e-4);
  }
}

TEST(RgbdCamera, TiltedViewMatchesRayPlaneIntersection) {
  const World world = big_table();
  const Eigen::Isometry3d pose = default_camera_pose(world.table, 0.9, 50.0);
  RgbdCamera camera({}, pose, no_noise());
  const RgbdFrame frame = camera.render(world);
  const CameraIntrinsics& k = frame.intrinsics;
  double worst = 0;
  std::size_t checked = 0;
  for (int v = 0; v < k.height; v += 3) {
    for (int u = 0; u < k.width; u += 3) {
      const Eigen::Vector3d ray = pose.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const double t = (kHeight - pose.translation().z()) / ray.z();  // depth along the optical axis
      const std::size_t i = frame.index(u, v);
      if (t <= 0 || frame.object_id[i] != kTableId) continue;
      const Eigen::Vector3d hit = pose.translation() + t * ray;
      if (std::abs(hit.x()) > 1.99 || std::abs(hit.y()) > 1.99) continue;
      worst = std::max(worst, std::abs(frame.depth[i] - t));
      ++checked;
    }
  }
  EXPECT_GT(checked, 30000u);
  EXPECT_LT(worst, 1e-3);
}

TEST(RgbdCamera, KnownBoxDepthAndIds) {
  World world = big_table();
  world.table.size = {0.8, 0.6};
  world.objects.push_back(box_object(7, {0.2, 0.2, 0.1}, {0, 0, kHeight}));
  RgbdCamera camera({}, looking_down(1.0), no_noise());
  const RgbdFrame frame = camera.render(world);
  // Box top: 0.9 m; the box spans +-0.1 m = +-52.5 px around the centre.
  for (int v = 200; v <= 279; ++v) {
    for (int u = 280; u <= 359; ++u) {
      ASSERT_EQ(frame.object_id[frame.index(u, v)], 7);
      ASSERT_NEAR(frame.depth[frame.index(u, v)], 0.9, 1e-3);
    }
  }
  // Table beside the box at 1.0 m; beyond the table (0.4 m = 210 px) nothing.
  EXPECT_EQ(frame.object_id[frame.index(150, 240)], kTableId);
  EXPECT_NEAR(frame.depth[frame.index(150, 240)], 1.0, 1e-3);
  EXPECT_EQ(frame.object_id[frame.index(5, 240)], kNoObject);
  EXPECT_TRUE(std::isnan(frame.depth[frame.index(5, 240)]));
  EXPECT_TRUE(std::isnan(frame.cloud.points[frame.index(5, 240)].z));
  // Box edge in the image where the geometry puts it: x = 0.1 m at depth 0.9 -> u = 319.5 + 525 * 0.1 / 0.9.
  const double edge = 319.5 + 525.0 * 0.1 / 0.9;
  EXPECT_EQ(frame.object_id[frame.index(static_cast<int>(std::floor(edge)), 240)], 7);
  EXPECT_NE(frame.object_id[frame.index(static_cast<int>(std::ceil(edge)) + 1, 240)], 7);
}

TEST(RgbdCamera, NearObjectHidesFarObject) {
  World world = big_table();
  world.objects.push_back(box_object(1, {0.3, 0.3, 0.02}, {0, 0, kHeight}));  // far, on the table
  RgbdCamera camera({}, looking_down(1.0), no_noise());
  const RgbdFrame alone = camera.render(world);
  world.objects.push_back(box_object(2, {0.05, 0.05, 0.05}, {0, 0, kHeight + 0.475}));  // near, in the air
  const RgbdFrame both = camera.render(world);
  const std::size_t centre = both.index(320, 240);
  EXPECT_EQ(alone.object_id[centre], 1);
  EXPECT_NEAR(alone.depth[centre], 0.98, 1e-3);
  EXPECT_EQ(both.object_id[centre], 2);
  EXPECT_NEAR(both.depth[centre], 0.475, 1e-3);
  std::size_t far_alone = 0, far_both = 0, near = 0;
  for (std::size_t i = 0; i < both.depth.size(); ++i) {
    far_alone += alone.object_id[i] == 1;
    far_both += both.object_id[i] == 1;
    near += both.object_id[i] == 2;
    if (both.object_id[i] == 2) {
      ASSERT_LT(both.depth[i], 0.55);
    }
  }
  // The near box's top (0.05 m at 0.475 m -> ~55 px wide) covers part of the far one, and nothing else changes.
  EXPECT_NEAR(static_cast<double>(near), std::pow(525 * 0.05 / 0.475, 2), 300);
  EXPECT_EQ(far_alone - far_both, near);
}

TEST(RgbdCamera, CloudIsTheBackProjectedDepth) {
  const World world = generate_world(3, 6);
  RgbdCamera camera({}, default_camera_pose(world.table), no_noise());
  const RgbdFrame frame = camera.render(world);
  ASSERT_EQ(frame.cloud.width, 640u);
  ASSERT_EQ(frame.cloud.height, 480u);
  ASSERT_EQ(frame.cloud.points.size(), 640u * 480u);
  EXPECT_FALSE(frame.cloud.is_dense);
  std::size_t table_points = 0, object_points = 0;
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      const std::size_t i = frame.index(u, v);
      const CloudPoint& p = frame.cloud.points[i];
      if (std::isnan(frame.depth[i])) {
        ASSERT_TRUE(std::isnan(p.z));
        continue;
      }
      ASSERT_FLOAT_EQ(p.z, frame.depth[i]);
      ASSERT_NEAR(p.x, (u - 319.5) * p.z / 525.0, 1e-6);
      ASSERT_NEAR(p.y, (v - 239.5) * p.z / 525.0, 1e-6);
      const Eigen::Vector3d world_point = frame.world_T_camera * Eigen::Vector3d(p.x, p.y, p.z);
      if (frame.object_id[i] == kTableId) {
        ++table_points;
        ASSERT_NEAR(world_point.z(), world.table.height, 1e-3);
      } else if (frame.object_id[i] > 0) {
        ++object_points;
        ASSERT_GT(world_point.z(), world.table.height - 1e-3);
      }
      ASSERT_EQ(p.r, frame.colour[i].r);
    }
  }
  EXPECT_GT(table_points, 50000u);
  EXPECT_GT(object_points, 2000u);
}

TEST(DepthNoise, AxialNoiseMatchesTheModelAtOneMetre) {
  RgbdCamera camera({}, looking_down(1.0), only(true, false, false, false, false), 17);
  const RgbdFrame frame = camera.render(big_table());
  const Stats s = stats_of(frame, 1.0);
  const double model = 0.0012 + 0.0019 * 0.36;
  EXPECT_EQ(s.n, 640u * 480u);
  EXPECT_NEAR(s.std, model, 0.1 * model) << s.std;
  EXPECT_NEAR(s.std, model, 0.02 * model) << s.std;  // with 300k samples it is in fact much closer
  EXPECT_NEAR(s.mean, 0.0, 1e-4);
  // And at 2 m, where the model gives about 6 mm.
  camera.set_pose(looking_down(2.0));
  const Stats far = stats_of(camera.render(big_table()), 2.0);
  EXPECT_NEAR(far.std, axial_sigma(camera.noise(), 2.0), 0.1 * axial_sigma(camera.noise(), 2.0));
}

TEST(DepthNoise, QuantisationStepsGrowWithTheSquareOfDepth) {
  DepthNoiseOptions o;
  // 1 m is on the grid (disparity 43.5 px = 348 eighths); the next level down is 347 eighths.
  EXPECT_DOUBLE_EQ(quantise_depth(o, 1.0), 1.0);
  const double step_1m = 580 * 0.075 * 8 / 347 - 1.0;
  EXPECT_NEAR(step_1m, 1.0 / (8 * 580 * 0.075), 1e-5);  // dz ~ z^2 q: 2.87 mm
  EXPECT_NEAR(quantise_depth(o, 1.0 + 0.6 * step_1m), 1.0 + step_1m, 1e-12);
  EXPECT_NEAR(quantise_depth(o, 1.0 + 0.4 * step_1m), 1.0, 1e-12);
  // At 2 m the step is four times as large.
  const double at_2m = quantise_depth(o, 2.0);
  const double step_2m = 580 * 0.075 * 8 / (580 * 0.075 * 8 / at_2m - 1) - at_2m;
  EXPECT_NEAR(step_2m / step_1m, 4.0, 0.05);
  // Rendered with axial noise and quantisation: every depth is on the disparity grid.
  RgbdCamera camera({}, looking_down(1.0), only(true, false, true, false, false), 3);
  const RgbdFrame frame = camera.render(big_table());
  for (float z : frame.depth) {
    const double disparity = 580 * 0.075 / z * 8;
    ASSERT_NEAR(disparity, std::round(disparity), 1e-3);
  }
  // The spread is axial and quantisation noise together.
  const Stats s = stats_of(frame, 1.0);
  const double expected = std::sqrt(std::pow(axial_sigma(o, 1.0), 2) + step_1m * step_1m / 12);
  EXPECT_NEAR(s.std, expected, 0.1 * expected);
}

TEST(DepthNoise, AllEffectsOnAPlaneMatchTheModel) {
  RgbdCamera camera({}, looking_down(1.0), DepthNoiseOptions{}, 5);
  const Stats s = stats_of(camera.render(big_table()), 1.0);
  const double step = 1.0 / (8 * 580 * 0.075);
  const double expected = std::sqrt(std::pow(0.0012 + 0.0019 * 0.36, 2) + step * step / 12);
  EXPECT_NEAR(s.std, expected, 0.1 * expected);
  EXPECT_GT(s.n, 640u * 470u);  // a plane filling the view has no edges and no grazing angles
}

TEST(DepthNoise, GrazingAnglesLoseDepth) {
  const World world = big_table();
  // From 8 degrees above the table the rays meet it at about 82 degrees from its normal.
  const Eigen::Isometry3d low = default_camera_pose(world.table, 1.0, 8.0);
  RgbdCamera with({}, low, only(false, false, false, true, false));
  RgbdCamera without({}, low, no_noise());
  const RgbdFrame a = with.render(world), b = without.render(world);
  std::size_t steep = 0, lost = 0;
  const CameraIntrinsics& k = a.intrinsics;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = a.index(u, v);
      if (b.object_id[i] != kTableId) continue;
      ASSERT_FALSE(std::isnan(b.depth[i]));
      // Angle between the ray and the table normal (world z).
      const Eigen::Vector3d ray = (low.linear() * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1)).normalized();
      const double incidence = std::acos(std::abs(ray.z())) * 180 / M_PI;
      if (incidence > 78.5) {
        ++steep;
        lost += std::isnan(a.depth[i]);
      } else if (incidence < 77.5) {
        ASSERT_FALSE(std::isnan(a.depth[i])) << incidence;
      }
    }
  }
  EXPECT_GT(steep, 10000u);
  EXPECT_EQ(lost, steep);
  // Seen from 50 degrees, nothing is lost.
  with.set_pose(default_camera_pose(world.table, 1.0, 50.0));
  const RgbdFrame c = with.render(world);
  for (std::size_t i = 0; i < c.depth.size(); ++i) {
    if (c.object_id[i] == kTableId) {
      ASSERT_FALSE(std::isnan(c.depth[i]));
    }
  }
}

TEST(DepthNoise, EdgesLoseDepthInteriorsDoNot) {
  World world = big_table();
  world.objects.push_back(box_object(1, {0.2, 0.2, 0.1}, {0, 0, kHeight}));
  DepthNoiseOptions edges = only(false, false, false, false, true);
  edges.edge_dropout_probability = 1.0;
  RgbdCamera camera({}, looking_down(1.0), edges);
  const RgbdFrame frame = camera.render(world);
  std::size_t lost = 0;
  for (int v = 1; v < 479; ++v) {
    for (int u = 1; u < 639; ++u) {
      if (!std::isnan(frame.depth[frame.index(u, v)])) continue;
      ++lost;
      // Every lost pixel is next to a change of object.
      bool boundary = false;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          boundary |= frame.object_id[frame.index(u + du, v + dv)] != frame.object_id[frame.index(u, v)];
        }
      }
      ASSERT_TRUE(boundary) << u << "," << v;
    }
  }
  // The box outline is ~4 x 117 px long; both sides of it go.
  EXPECT_GT(lost, 600u);
  EXPECT_LT(lost, 2500u);
  EXPECT_FALSE(std::isnan(frame.depth[frame.index(320, 240)]));
}

TEST(DepthNoise, LateralNoiseRoughensEdgesOnly) {
  World world = big_table();
  world.objects.push_back(box_object(1, {0.2, 0.2, 0.1}, {0, 0, kHeight}));
  RgbdCamera noisy({}, looking_down(1.0), only(false, true, false, false, false), 9);
  RgbdCamera clean({}, looking_down(1.0), no_noise());
  const RgbdFrame a = noisy.render(world), b = clean.render(world);
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i) {
    if (std::abs(a.depth[i] - b.depth[i]) > 1e-4f) {  // below: float rounding between neighbouring pixels
      ++changed;
      ASSERT_TRUE(std::abs(a.depth[i] - b.depth[i]) > 0.05f);  // a neighbour's depth: only at the box outline
    }
  }
  EXPECT_GT(changed, 100u);
  EXPECT_LT(changed, 3000u);
}

TEST(DepthNoise, SameSeedSameNoise) {
  const World world = generate_world(2, 5);
  RgbdCamera a({}, default_camera_pose(world.table), {}, 77), b({}, default_camera_pose(world.table), {}, 77);
  RgbdCamera c({}, default_camera_pose(world.table), {}, 78);
  const RgbdFrame fa = a.render(world), fb = b.render(world), fc = c.render(world);
  EXPECT_EQ(std::memcmp(fa.depth.data(), fb.depth.data(), fa.depth.size() * sizeof(float)), 0);
  EXPECT_NE(std::memcmp(fa.depth.data(), fc.depth.data(), fa.depth.size() * sizeof(float)), 0);
  EXPECT_EQ(fa.object_id, fc.object_id);  // ground truth does not depend on noise
}

TEST(Rasteriser, SharedEdgesNeitherGapNorOverlapTopLeftRule) {
  CameraIntrinsics k;
  Rasteriser rasteriser(k);
  DepthBuffer buffer;
  buffer.reset(k.width, k.height);
  // A square with corners exactly on pixel centres 100 and 200, split along a diagonal, at z = 1.
  auto at = [&](double u, double v) {
    return Eigen::Vector3f(static_cast<float>((u - k.cx) / k.fx), static_cast<float>((v - k.cy) / k.fy), 1.0f);
  };
  rasteriser.draw_triangle(at(100, 100), at(200, 100), at(200, 200), 1, buffer);
  rasteriser.draw_triangle(at(100, 100), at(200, 200), at(100, 200), 2, buffer);
  std::size_t first = 0, second = 0;
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const int32_t id = buffer.triangle[static_cast<std::size_t>(v) * k.width + u];
      const bool inside = u >= 100 && u < 200 && v >= 100 && v < 200;  // top and left edges in, others out
      ASSERT_EQ(id >= 0, inside) << u << "," << v;
      first += id == 1;
      second += id == 2;
    }
  }
  EXPECT_EQ(first + second, 10000u);
  // The diagonal is the left edge of triangle 1 and the right edge of triangle 2: its 100 pixels go to 1 only.
  EXPECT_EQ(first, 5050u);
  EXPECT_EQ(second, 4950u);
}

TEST(Rasteriser, TrianglesThroughTheNearPlaneAreClipped) {
  CameraIntrinsics k;
  Rasteriser rasteriser(k);
  DepthBuffer buffer;
  buffer.reset(k.width, k.height);
  // A floor under the camera reaching behind it: only the part in front is drawn, with correct depth.
  rasteriser.draw_triangle({-5, 0.5f, -2}, {5, 0.5f, -2}, {0, 0.5f, 10}, 1, buffer);
  const float z = buffer.depth(320, 479);  // lowest row: ray (0, 239.5/525, 1) meets y = 0.5 at z = 1.096
  EXPECT_NEAR(z, 0.5 * 525 / 239.5, 1e-3);
  EXPECT_EQ(buffer.triangle[static_cast<std::size_t>(100) * k.width + 320], -1);  // above the horizon
}

TEST(PngWriter, WritesColourDepthAndIdsSideBySide) {
  const World world = generate_world(4, 6);
  RgbdCamera camera;
  const RgbdFrame frame = camera.render(world);
  const RgbImage panel = frame_panel(frame);
  EXPECT_EQ(panel.width, 1920);
  EXPECT_EQ(panel.height, 480);
  const std::string path = test::temp_path("frame.png").string();
  write_frame_png(frame, path);
  std::ifstream in(path, std::ios::binary);
  unsigned char head[24];
  in.read(reinterpret_cast<char*>(head), 24);
  const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  EXPECT_EQ(std::memcmp(head, signature, 8), 0);
  EXPECT_EQ(std::memcmp(head + 12, "IHDR", 4), 0);
  EXPECT_EQ((head[16] << 24 | head[17] << 16 | head[18] << 8 | head[19]), 1920);
  EXPECT_GT(std::filesystem::file_size(path), 10000u);
  std::filesystem::remove(path);
  EXPECT_THROW(write_frame_png(frame, "/no/such/dir/frame.png"), std::runtime_error);
}

TEST(CameraView, SeesWhatProjectsInsideTheImageOnly) {
  CameraView view = default_camera_view(Table{});
  const Eigen::Vector3d centre(0, 0, Table{}.height);
  EXPECT_TRUE(view.sees({centre}));
  // The default camera does not see the table's near corners: why placing objects anywhere on it is not enough.
  EXPECT_FALSE(view.sees({Eigen::Vector3d(-0.55, -0.35, Table{}.height)}));
  EXPECT_FALSE(view.sees({centre, Eigen::Vector3d(-0.55, -0.35, Table{}.height)}));
  // Behind the camera, even if it would project inside the image.
  const Eigen::Vector3d behind = view.world_T_camera * Eigen::Vector3d(0, 0, -0.5);
  EXPECT_FALSE(view.sees({behind}));
  // Four pixels from the left border: out with the default 8-pixel margin, in without one.
  const Eigen::Vector3d near_border = view.world_T_camera * Eigen::Vector3d((4.0 - 319.5) * 0.8 / 525.0, 0, 0.8);
  EXPECT_FALSE(view.sees({near_border}));
  view.margin_pixels = 0;
  EXPECT_TRUE(view.sees({near_border}));
}

TEST(CameraView, AnObjectItSeesWholeIsRenderedClearOfTheBorder) {
  // Agreement with the renderer: every object CameraView calls seen has no pixel within its margin of the border,
  // and the worlds hold objects of both kinds.
  RgbdCamera camera({}, default_camera_pose(Table{}), no_noise());
  CameraView view{camera.intrinsics(), camera.pose()};
  int seen = 0, unseen = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    World world = generate_world(seed, 8);
    prepare(world);
    const RgbdFrame frame = camera.render(world);
    for (const auto& o : world.objects) {
      if (!view.sees(o)) {
        ++unseen;
        continue;
      }
      ++seen;
      for (int v = 0; v < frame.height(); ++v) {
        for (int u = 0; u < frame.width(); ++u) {
          const bool border = u < 8 || v < 8 || u >= frame.width() - 8 || v >= frame.height() - 8;
          if (border) {
            ASSERT_NE(frame.object_id[frame.index(u, v)], o.id) << "object " << o.id << " at " << u << "," << v;
          }
        }
      }
    }
  }
  EXPECT_GT(seen, 20);
  EXPECT_GT(unseen, 0);
}
