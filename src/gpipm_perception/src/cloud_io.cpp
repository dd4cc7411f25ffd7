#include "gpipm_perception/cloud_io.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <filesystem>

namespace gpipm_perception {


sensor_msgs::msg::PointCloud2 load_pcd(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw CloudError("PCD file '" + path + "' does not exist");
  pcl::PCLPointCloud2 pc;
  pcl::PCDReader reader;
  // PCL prints its own diagnostics to stderr; the return code is what we act on.
  if (reader.read(path, pc) < 0) throw CloudError("cannot read PCD file '" + path + "' (malformed header or data)");
  sensor_msgs::msg::PointCloud2 m;
  m.header.frame_id = pc.header.frame_id;
  m.height = pc.height;
  m.width = pc.width;
  for (const auto& f : pc.fields) {
    sensor_msgs::msg::PointField mf;
    mf.name = f.name;
    mf.offset = f.offset;
    mf.datatype = f.datatype;
    mf.count = f.count;
    m.fields.push_back(std::move(mf));
  }
  m.is_bigendian = pc.is_bigendian != 0;
  m.point_step = pc.point_step;
  m.row_step = pc.row_step;
  m.data = std::move(pc.data);
  m.is_dense = pc.is_dense != 0;
  validate_cloud(m, "PCD file '" + path + "'");
  return m;
}

namespace {
uint32_t field_size(uint8_t datatype) {
  switch (datatype) {
    case sensor_msgs::msg::PointField::INT8: case sensor_msgs::msg::PointField::UINT8: return 1;
    case sensor_msgs::msg::PointField::INT16: case sensor_msgs::msg::PointField::UINT16: return 2;
    case sensor_msgs::msg::PointField::INT32: case sensor_msgs::msg::PointField::UINT32: case sensor_msgs::msg::PointField::FLOAT32: return 4;
    case sensor_msgs::msg::PointField::FLOAT64: return 8;
    default: return 0;
  }
}
}  // namespace

void validate_cloud(const sensor_msgs::msg::PointCloud2& c, const std::string& what) {
  for (const auto& f : c.fields) {
    const uint32_t size = field_size(f.datatype);
    if (size == 0)
      throw CloudError(what + ": field '" + f.name + "' has unknown datatype " + std::to_string(f.datatype));
    if (static_cast<uint64_t>(f.offset) + static_cast<uint64_t>(size) * std::max<uint32_t>(f.count, 1) > c.point_step)
      throw CloudError(what + ": field '" + f.name + "' ends past point_step " + std::to_string(c.point_step));
  }
  const uint64_t points = static_cast<uint64_t>(c.width) * c.height;
  if (points > 0 && c.row_step < static_cast<uint64_t>(c.width) * c.point_step)
    throw CloudError(what + ": row_step " + std::to_string(c.row_step) + " is smaller than width " +
                     std::to_string(c.width) + " x point_step " + std::to_string(c.point_step));
  const uint64_t expected = static_cast<uint64_t>(c.row_step) * c.height;
  if (c.data.size() != expected)
    throw CloudError(what + ": data has " + std::to_string(c.data.size()) + " bytes, but height " +
                     std::to_string(c.height) + " x row_step " + std::to_string(c.row_step) + " = " +
                     std::to_string(expected));
}

size_t count_finite_points(const sensor_msgs::msg::PointCloud2& c) {
  int ox = -1, oy = -1, oz = -1;
  for (const auto& f : c.fields) {
    if (f.datatype != sensor_msgs::msg::PointField::FLOAT32) continue;
    if (f.name == "x") ox = static_cast<int>(f.offset);
    if (f.name == "y") oy = static_cast<int>(f.offset);
    if (f.name == "z") oz = static_cast<int>(f.offset);
  }
  if (ox < 0 || oy < 0 || oz < 0) return 0;
  size_t n = 0;
  for (uint32_t r = 0; r < c.height; ++r) {
    const uint8_t* row = c.data.data() + static_cast<size_t>(r) * c.row_step;
    for (uint32_t i = 0; i < c.width; ++i) {
      const uint8_t* p = row + static_cast<size_t>(i) * c.point_step;
      float x, y, z;
      std::memcpy(&x, p + ox, 4);
      std::memcpy(&y, p + oy, 4);
      std::memcpy(&z, p + oz, 4);
      n += std::isfinite(x) && std::isfinite(y) && std::isfinite(z);
    }
  }
  return n;
}

void set_xyz_color_layout(sensor_msgs::msg::PointCloud2& cloud, const char* color_name, uint8_t color_datatype) {
  cloud.fields.clear();
  const char* names[] = {"x", "y", "z", color_name};
  for (uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::msg::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = i < 3 ? sensor_msgs::msg::PointField::FLOAT32 : color_datatype;
    f.count = 1;
    cloud.fields.push_back(std::move(f));
  }
  cloud.point_step = 16;
}

}  // namespace gpipm_perception
