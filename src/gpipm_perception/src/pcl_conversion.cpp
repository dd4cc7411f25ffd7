#include "gpipm_perception/pcl_conversion.hpp"

#include <cstring>
#include <optional>

namespace gpipm::perception {


namespace {

const sensor_msgs::msg::PointField* find_field(const sensor_msgs::msg::PointCloud2& cloud, const std::string& name) {
  for (const auto& f : cloud.fields)
    if (f.name == name) return &f;
  return nullptr;
}

uint32_t float_field_offset(const sensor_msgs::msg::PointCloud2& cloud, const std::string& name) {
  const sensor_msgs::msg::PointField* f = find_field(cloud, name);
  if (!f) throw CloudError("cloud has no field '" + name + "'");
  if (f->datatype != sensor_msgs::msg::PointField::FLOAT32 || f->count > 1)
    throw CloudError("cloud field '" + name + "' must be one FLOAT32, found datatype " +
                     std::to_string(f->datatype) + " count " + std::to_string(f->count));
  return f->offset;
}

std::optional<uint32_t> colour_field_offset(const sensor_msgs::msg::PointCloud2& cloud, bool& has_alpha) {
  for (const char* name : {"rgba", "rgb"}) {
    const sensor_msgs::msg::PointField* f = find_field(cloud, name);
    if (!f) continue;
    if ((f->datatype != sensor_msgs::msg::PointField::FLOAT32 && f->datatype != sensor_msgs::msg::PointField::UINT32) || f->count > 1)
      throw CloudError(std::string("cloud field '") + name + "' must be one FLOAT32 or UINT32, found datatype " +
                       std::to_string(f->datatype) + " count " + std::to_string(f->count));
    has_alpha = std::string(name) == "rgba";
    return f->offset;
  }
  return std::nullopt;
}

}  // namespace

pcl::PointCloud<pcl::PointXYZRGBA>::Ptr to_pcl(const sensor_msgs::msg::PointCloud2& cloud) {
  validate_cloud(cloud);
  if (cloud.is_bigendian) throw CloudError("cloud is big-endian; only little-endian data is supported");
  const uint32_t ox = float_field_offset(cloud, "x");
  const uint32_t oy = float_field_offset(cloud, "y");
  const uint32_t oz = float_field_offset(cloud, "z");
  bool has_alpha = false;
  const std::optional<uint32_t> oc = colour_field_offset(cloud, has_alpha);

  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZRGBA>>();
  out->resize(static_cast<size_t>(cloud.width) * cloud.height);
  out->width = cloud.width;
  out->height = cloud.height;
  out->is_dense = cloud.is_dense;
  out->header.frame_id = cloud.header.frame_id;
  size_t k = 0;
  for (uint32_t r = 0; r < cloud.height; ++r) {
    const uint8_t* row = cloud.data.data() + static_cast<size_t>(r) * cloud.row_step;
    for (uint32_t c = 0; c < cloud.width; ++c, ++k) {
      const uint8_t* p = row + static_cast<size_t>(c) * cloud.point_step;
      pcl::PointXYZRGBA& q = (*out)[k];
      std::memcpy(&q.x, p + ox, 4);
      std::memcpy(&q.y, p + oy, 4);
      std::memcpy(&q.z, p + oz, 4);
      if (oc) {
        std::memcpy(&q.rgba, p + *oc, 4);
        if (!has_alpha) q.a = 255;  // "rgb" leaves the top byte undefined
      } else {
        q.rgba = 0xffffffffu;
      }
    }
  }
  return out;
}

sensor_msgs::msg::PointCloud2 to_message(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const std::string& frame_id) {
  if (cloud.size() != static_cast<size_t>(cloud.width) * cloud.height)
    throw CloudError("PCL cloud has " + std::to_string(cloud.size()) + " points but width " +
                     std::to_string(cloud.width) + " x height " + std::to_string(cloud.height));
  sensor_msgs::msg::PointCloud2 m;
  m.header.frame_id = frame_id;
  m.width = cloud.width;
  m.height = cloud.height;
  set_xyz_color_layout(m, "rgba", sensor_msgs::msg::PointField::UINT32);
  m.row_step = m.point_step * m.width;
  m.is_bigendian = false;
  m.is_dense = cloud.is_dense;
  m.data.resize(static_cast<size_t>(m.row_step) * m.height);
  uint8_t* out = m.data.data();
  for (const auto& p : cloud.points) {
    std::memcpy(out, &p.x, 4);
    std::memcpy(out + 4, &p.y, 4);
    std::memcpy(out + 8, &p.z, 4);
    std::memcpy(out + 12, &p.rgba, 4);
    out += 16;
  }
  return m;
}

pcl::PointCloud<pcl::PointXYZRGBA>::Ptr load_pcd_as_pcl(const std::string& path) {
  const sensor_msgs::msg::PointCloud2 message = load_pcd(path);
  try {
    return to_pcl(message);
  } catch (const CloudError& e) {
    throw CloudError("PCD file '" + path + "': " + e.what());
  }
}

}  // namespace gpipm::perception
