#pragma once
// A box around an object's points with one axis along the table normal: the footprint on the table is the
// minimum-area rectangle of the points projected onto the plane, the height spans their distances to the plane.
#include <Eigen/Geometry>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>

namespace gpipm::perception {

struct OrientedBox {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  // Columns are the box axes in the cloud frame; column 2 is the table normal.
  Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
  // Full edge lengths along the three axes (x >= y on the table, z along the normal), metres.
  Eigen::Vector3f extents = Eigen::Vector3f::Zero();
};

// `plane` is (n, d) with unit n: n.p + d is the signed distance above the table. Empty indices -> zero box.
OrientedBox fit_oriented_box(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const pcl::Indices& indices,
                             const Eigen::Vector4f& plane);

}  // namespace gpipm::perception
