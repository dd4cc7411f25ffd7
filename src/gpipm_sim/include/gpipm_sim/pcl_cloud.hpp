#pragma once
// The rendered organized cloud as PCL's PointXYZRGBA cloud (what gpipm_perception segments). Header-only, so that
// the gpipm_sim library itself needs no PCL: include this only where PCL is available.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "gpipm_sim/rgbd_camera.hpp"

namespace gpipm::sim {

// Width, height and NaN points are kept (the cloud stays organized); alpha is 255.
inline pcl::PointCloud<pcl::PointXYZRGBA> to_pcl_cloud(const OrganizedCloud& cloud) {
  pcl::PointCloud<pcl::PointXYZRGBA> out;
  out.points.resize(cloud.points.size());
  out.width = cloud.width;
  out.height = cloud.height;
  out.is_dense = cloud.is_dense;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const CloudPoint& p = cloud.points[i];
    pcl::PointXYZRGBA& q = out.points[i];
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.r = p.r;
    q.g = p.g;
    q.b = p.b;
    q.a = 255;
  }
  return out;
}

}  // namespace gpipm::sim
