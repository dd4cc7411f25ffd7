#include "test_messages.hpp"

#include <cstdint>
#include <string>

#include "rcl_interfaces/msg/log.hpp"
#include "rcl_interfaces/msg/parameter_type.hpp"

namespace gpipm_interfaces::test {

sensor_msgs::msg::PointCloud2 make_cloud(std::size_t data_bytes) {
  sensor_msgs::msg::PointCloud2 cloud;
  cloud.header.stamp.sec = 1700000000;
  cloud.header.stamp.nanosec = 123456789;
  cloud.header.frame_id = "camera_depth_optical_frame";
  const char* names[] = {"x", "y", "z", "rgb"};
  for (uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::msg::PointField field;
    field.name = names[i];
    field.offset = 4 * i;
    field.datatype = sensor_msgs::msg::PointField::FLOAT32;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.point_step = 16;
  cloud.height = 1;
  cloud.width = static_cast<uint32_t>(data_bytes / cloud.point_step);
  cloud.row_step = cloud.width * cloud.point_step;
  cloud.data.resize(cloud.row_step);
  for (std::size_t i = 0; i < cloud.data.size(); ++i) {
    cloud.data[i] = static_cast<uint8_t>((i * 131 + 7) & 0xff);
  }
  cloud.is_bigendian = false;
  cloud.is_dense = true;
  return cloud;
}

tf2_msgs::msg::TFMessage make_tf_message() {
  tf2_msgs::msg::TFMessage tf;
  for (int i = 0; i < 3; ++i) {
    geometry_msgs::msg::TransformStamped t;
    t.header.stamp.sec = 10 + i;
    t.header.stamp.nanosec = 500u * static_cast<uint32_t>(i);
    t.header.frame_id = i == 0 ? "world" : "link" + std::to_string(i - 1);
    t.child_frame_id = "link" + std::to_string(i);
    t.transform.translation.x = 0.1 * i;
    t.transform.translation.y = -0.25 * i;
    t.transform.translation.z = 1.5;
    t.transform.rotation.x = 0.0;
    t.transform.rotation.y = 0.0;
    t.transform.rotation.z = 0.7071067811865476;
    t.transform.rotation.w = 0.7071067811865476;
    tf.transforms.push_back(t);
  }
  return tf;
}

composition_interfaces::srv::LoadNode::Request make_load_node_request() {
  composition_interfaces::srv::LoadNode::Request request;
  request.package_name = "gpipm_perception";
  request.plugin_name = "gpipm_perception::TableSegmenter";
  request.node_name = "segmenter";
  request.node_namespace = "/perception";
  request.log_level = rcl_interfaces::msg::Log::DEBUG;
  request.remap_rules = {"cloud:=/sensor/points", "objects:=/perception/objects"};

  rcl_interfaces::msg::Parameter flag;
  flag.name = "use_gpu";
  flag.value.type = rcl_interfaces::msg::ParameterType::PARAMETER_BOOL;
  flag.value.bool_value = true;
  rcl_interfaces::msg::Parameter arrays;
  arrays.name = "everything";
  arrays.value.type = rcl_interfaces::msg::ParameterType::PARAMETER_STRING_ARRAY;
  arrays.value.integer_value = -9000000000LL;
  arrays.value.double_value = 0.125;
  arrays.value.string_value = "kitchen_mixed";
  arrays.value.byte_array_value = {0, 1, 254, 255};
  arrays.value.bool_array_value = {true, false, true};
  arrays.value.integer_array_value = {-1, 0, 1, INT64_MAX};
  arrays.value.double_array_value = {1.5, -2.25, 1e-300};
  arrays.value.string_array_value = {"a", "", "with space", "ünïcødé"};
  request.parameters = {flag, arrays};
  rcl_interfaces::msg::Parameter intra;
  intra.name = "use_intra_process_comms";
  intra.value.type = rcl_interfaces::msg::ParameterType::PARAMETER_BOOL;
  intra.value.bool_value = true;
  request.extra_arguments = {intra};
  return request;
}

sensor_msgs::msg::CameraInfo make_camera_info() {
  sensor_msgs::msg::CameraInfo info;
  info.header.frame_id = "camera_color_optical_frame";
  info.header.stamp.sec = 5;
  info.width = 640;
  info.height = 480;
  info.distortion_model = sensor_msgs::msg::CameraInfo::PLUMB_BOB;
  info.d = {-0.1, 0.01, 0.001, -0.0005, 0.0};
  info.k = {525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0};
  info.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.p = {525.0, 0.0, 319.5, -26.25, 0.0, 525.0, 239.5, 0.0, 0.0, 0.0, 1.0, 0.0};
  info.binning_x = 2;
  info.binning_y = 3;
  info.roi.x_offset = 10;
  info.roi.y_offset = 20;
  info.roi.width = 300;
  info.roi.height = 200;
  info.roi.do_rectify = true;
  return info;
}

}  // namespace gpipm_interfaces::test
