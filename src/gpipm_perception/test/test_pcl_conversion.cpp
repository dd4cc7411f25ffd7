#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/synthetic_tabletop.hpp"

using namespace gpipm::perception;
namespace fs = std::filesystem;

namespace {
std::string data_dir() {
  const char* d = std::getenv("GPIPM_DATA");
  return d && *d ? d : "../shared/data";
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, 4) == 0; }

sensor_msgs::msg::PointField field(const std::string& name, uint32_t offset, uint8_t type) {
  sensor_msgs::msg::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  return f;
}

// Two points in a deliberately odd 24-byte layout: rgba first, z before x, padding between.
sensor_msgs::msg::PointCloud2 odd_layout() {
  sensor_msgs::msg::PointCloud2 m;
  m.width = 2;
  m.height = 1;
  m.fields = {field("rgba", 0, sensor_msgs::msg::PointField::UINT32), field("z", 4, sensor_msgs::msg::PointField::FLOAT32),
              field("x", 12, sensor_msgs::msg::PointField::FLOAT32), field("y", 20, sensor_msgs::msg::PointField::FLOAT32)};
  m.point_step = 24;
  m.row_step = 48;
  m.data.assign(48, 0);
  const float xs[] = {1.5f, -2.0f}, ys[] = {0.25f, 3.0f}, zs[] = {0.75f, 4.5f};
  const uint32_t colours[] = {0x80112233u, 0xff445566u};
  for (int i = 0; i < 2; ++i) {
    uint8_t* p = m.data.data() + 24 * i;
    std::memcpy(p, &colours[i], 4);
    std::memcpy(p + 4, &zs[i], 4);
    std::memcpy(p + 12, &xs[i], 4);
    std::memcpy(p + 20, &ys[i], 4);
  }
  return m;
}

void expect_cloud_error(const sensor_msgs::msg::PointCloud2& m, const std::string& fragment) {
  try {
    to_pcl(m);
    FAIL() << "no error, expected one mentioning '" << fragment << "'";
  } catch (const CloudError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(PclConversion, SyntheticRoundTripKeepsEveryPointAndTheOrganization) {
  const sensor_msgs::msg::PointCloud2 original = make_synthetic_tabletop();
  const auto cloud = to_pcl(original);
  ASSERT_EQ(cloud->width, 640u);
  ASSERT_EQ(cloud->height, 480u);
  EXPECT_TRUE(cloud->isOrganized());
  const sensor_msgs::msg::PointCloud2 message = to_message(*cloud, "camera_optical");
  EXPECT_EQ(message.header.frame_id, "camera_optical");
  EXPECT_NO_THROW(validate_cloud(message));
  const auto back = to_pcl(message);
  ASSERT_EQ(back->size(), cloud->size());
  EXPECT_EQ(back->width, cloud->width);
  EXPECT_EQ(back->height, cloud->height);
  size_t finite = 0;
  for (size_t i = 0; i < cloud->size(); ++i) {
    const auto &a = (*cloud)[i], &b = (*back)[i];
    ASSERT_TRUE(same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z)) << "point " << i;
    ASSERT_EQ(a.rgba, b.rgba) << "point " << i;
    finite += std::isfinite(a.z);
  }
  EXPECT_EQ(finite, count_finite_points(original));
}

TEST(PclConversion, RgbFieldGivesItsColourWithOpaqueAlpha) {
  const sensor_msgs::msg::PointCloud2 m = make_synthetic_tabletop();
  const auto cloud = to_pcl(m);
  bool saw_table = false;
  for (size_t i = 0; i < cloud->size(); ++i) {
    uint32_t packed;
    std::memcpy(&packed, m.data.data() + i * m.point_step + 12, 4);
    const auto& p = (*cloud)[i];
    ASSERT_EQ(p.r, (packed >> 16) & 0xff);
    ASSERT_EQ(p.g, (packed >> 8) & 0xff);
    ASSERT_EQ(p.b, packed & 0xff);
    ASSERT_EQ(p.a, 255);
    saw_table |= std::isfinite(p.z) && (packed & 0xffffff) == 0x9c7a54;
  }
  EXPECT_TRUE(saw_table);
}

TEST(PclConversion, FieldsAreFoundByNameAtAnyOffset) {
  const auto cloud = to_pcl(odd_layout());
  ASSERT_EQ(cloud->size(), 2u);
  EXPECT_FLOAT_EQ((*cloud)[0].x, 1.5f);
  EXPECT_FLOAT_EQ((*cloud)[0].y, 0.25f);
  EXPECT_FLOAT_EQ((*cloud)[0].z, 0.75f);
  EXPECT_EQ((*cloud)[0].rgba, 0x80112233u);  // an rgba field keeps its alpha
  EXPECT_FLOAT_EQ((*cloud)[1].x, -2.0f);
  EXPECT_FLOAT_EQ((*cloud)[1].y, 3.0f);
  EXPECT_FLOAT_EQ((*cloud)[1].z, 4.5f);
  EXPECT_EQ((*cloud)[1].rgba, 0xff445566u);
}

TEST(PclConversion, MissingColourIsWhite) {
  sensor_msgs::msg::PointCloud2 m = odd_layout();
  m.fields.erase(m.fields.begin());  // drop rgba
  const auto cloud = to_pcl(m);
  for (const auto& p : cloud->points) {
    EXPECT_EQ(p.r, 255);
    EXPECT_EQ(p.g, 255);
    EXPECT_EQ(p.b, 255);
  }
}

TEST(PclConversion, BadCloudsAreErrorsNamingTheProblem) {
  sensor_msgs::msg::PointCloud2 m = odd_layout();
  m.fields.erase(m.fields.begin() + 2);  // no x
  expect_cloud_error(m, "'x'");

  m = odd_layout();
  m.fields[1].datatype = sensor_msgs::msg::PointField::FLOAT64;  // z 8 bytes wide
  expect_cloud_error(m, "'z'");

  m = odd_layout();
  m.fields[0].datatype = sensor_msgs::msg::PointField::UINT16;
  expect_cloud_error(m, "'rgba'");

  m = odd_layout();
  m.width = 3;  // data holds only two points
  expect_cloud_error(m, "row_step");

  m = odd_layout();
  m.data.pop_back();
  expect_cloud_error(m, "data has");

  m = odd_layout();
  m.is_bigendian = true;
  expect_cloud_error(m, "big-endian");
}

TEST(PclConversion, ToMessageRejectsAnInconsistentPclCloud) {
  pcl::PointCloud<pcl::PointXYZRGBA> cloud;
  cloud.resize(10);
  cloud.width = 4;
  cloud.height = 2;
  EXPECT_THROW(to_message(cloud, "f"), CloudError);
}

TEST(PclConversion, RealScenesConvert) {
  for (const char* name : {"scenes/pcl/table_scene_mug_stereo_textured.pcd", "scenes/mosd/test0.pcd"}) {
    const fs::path p = fs::path(data_dir()) / name;
    if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
    const sensor_msgs::msg::PointCloud2 m = load_pcd(p.string());
    const auto cloud = to_pcl(m);
    EXPECT_EQ(cloud->width, 640u) << name;
    EXPECT_EQ(cloud->height, 480u) << name;
    size_t finite = 0, coloured = 0;
    for (const auto& q : cloud->points) {
      finite += std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
      coloured += (q.rgba & 0xffffff) != 0xffffff && (q.rgba & 0xffffff) != 0;
    }
    EXPECT_EQ(finite, count_finite_points(m)) << name;
    EXPECT_GT(coloured, finite / 2) << name << ": colours were not read";
  }
}
