#include "frame_messages.hpp"

#include <cstring>

namespace gpipm::sim::messages {

void to_cloud(const RgbdFrame& frame, const std_msgs::msg::Header& header, sensor_msgs::msg::PointCloud2& c) {
  c.header = header;
  c.height = frame.cloud.height;
  c.width = frame.cloud.width;
  const char* names[] = {"x", "y", "z", "rgba"};
  c.fields.resize(4);
  for (uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::msg::PointField& f = c.fields[i];
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = i < 3 ? 7 : 6;  // FLOAT32, UINT32
    f.count = 1;
  }
  c.point_step = 16;
  c.row_step = 16 * c.width;
  c.is_dense = frame.cloud.is_dense;
  c.data.resize(static_cast<size_t>(c.row_step) * c.height);
  unsigned char* out = c.data.data();
  for (const CloudPoint& p : frame.cloud.points) {
    const float xyz[3] = {p.x, p.y, p.z};
    const uint32_t rgba = 0xFF000000u | (uint32_t{p.r} << 16) | (uint32_t{p.g} << 8) | p.b;
    std::memcpy(out, xyz, 12);
    std::memcpy(out + 12, &rgba, 4);
    out += 16;
  }
}

namespace {

void image(const RgbdFrame& frame, const std_msgs::msg::Header& header, const char* encoding, uint32_t bytes_per_pixel,
           sensor_msgs::msg::Image& m) {
  m.header = header;
  m.height = static_cast<uint32_t>(frame.height());
  m.width = static_cast<uint32_t>(frame.width());
  m.encoding = encoding;
  m.is_bigendian = 0;
  m.step = m.width * bytes_per_pixel;
  m.data.resize(static_cast<size_t>(m.step) * m.height);
}

}  // namespace

void to_colour_image(const RgbdFrame& frame, const std_msgs::msg::Header& header, sensor_msgs::msg::Image& m) {
  image(frame, header, "rgb8", 3, m);
  for (size_t i = 0; i < frame.colour.size(); ++i) {
    m.data[3 * i] = frame.colour[i].r;
    m.data[3 * i + 1] = frame.colour[i].g;
    m.data[3 * i + 2] = frame.colour[i].b;
  }
}

void to_depth_image(const RgbdFrame& frame, const std_msgs::msg::Header& header, sensor_msgs::msg::Image& m) {
  image(frame, header, "32FC1", 4, m);
  std::memcpy(m.data.data(), frame.depth.data(), frame.depth.size() * sizeof(float));
}

void to_id_image(const RgbdFrame& frame, const std_msgs::msg::Header& header, sensor_msgs::msg::Image& m) {
  image(frame, header, "32SC1", 4, m);
  std::memcpy(m.data.data(), frame.object_id.data(), frame.object_id.size() * sizeof(int32_t));
}

sensor_msgs::msg::CameraInfo to_camera_info(const CameraIntrinsics& in, const std_msgs::msg::Header& header) {
  sensor_msgs::msg::CameraInfo c;
  c.header = header;
  c.height = static_cast<uint32_t>(in.height);
  c.width = static_cast<uint32_t>(in.width);
  c.distortion_model = "plumb_bob";
  c.d = {0, 0, 0, 0, 0};  // the simulated camera has no lens distortion
  c.k = {in.fx, 0, in.cx, 0, in.fy, in.cy, 0, 0, 1};
  c.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  c.p = {in.fx, 0, in.cx, 0, 0, in.fy, in.cy, 0, 0, 0, 1, 0};
  return c;
}

}  // namespace gpipm::sim::messages
