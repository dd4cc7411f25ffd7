#include "gpipm_perception/segmentation_message.hpp"

#include <Eigen/Geometry>

#include "gpipm_perception/pcl_conversion.hpp"

namespace gpipm::perception {

namespace msg = gpipm_interfaces::msg;

namespace {

geometry_msgs::msg::Point point(const Eigen::Vector3f& p) {
  geometry_msgs::msg::Point out;
  out.x = p.x();
  out.y = p.y();
  out.z = p.z();
  return out;
}

msg::BoundingBox3D box(const OrientedBox& b) {
  msg::BoundingBox3D out;
  out.center.position = point(b.centre);
  const Eigen::Quaternionf q(b.rotation);
  out.center.orientation.x = q.x();
  out.center.orientation.y = q.y();
  out.center.orientation.z = q.z();
  out.center.orientation.w = q.w();
  out.size.x = b.extents.x();
  out.size.y = b.extents.y();
  out.size.z = b.extents.z();
  return out;
}

}  // namespace

msg::SegmentedObjects to_message(const TableSegmentation& s, const pcl::PointCloud<pcl::PointXYZRGBA>& cloud,
                                 const std_msgs::msg::Header& header) {
  msg::SegmentedObjects out;
  out.header = header;
  out.table_plane.a = s.plane[0];
  out.table_plane.b = s.plane[1];
  out.table_plane.c = s.plane[2];
  out.table_plane.d = s.plane[3];
  for (const auto& p : s.hull.points) out.table_hull.push_back(point(p.getVector3fMap()));
  uint32_t id = 1;
  for (const SegmentedObject& o : s.objects) {
    msg::SegmentedObject m;
    m.id = id++;
    m.indices.assign(o.indices.begin(), o.indices.end());
    pcl::PointCloud<pcl::PointXYZRGBA> points(cloud, o.indices);
    m.points = to_message(points, header.frame_id);
    m.points.header = header;
    m.centroid = point(o.centroid);
    m.bbox = box(o.box);
    m.height_above_table = o.height_above_table;
    out.objects.push_back(std::move(m));
  }
  for (const StageTime& t : s.stage_times) {
    msg::StageTiming timing;
    timing.stage = t.name;
    timing.milliseconds = t.milliseconds;
    out.timings.push_back(timing);
  }
  return out;
}

}  // namespace gpipm::perception
