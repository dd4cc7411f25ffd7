#include "gpipm_perception/oriented_box.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace gpipm::perception {

OrientedBox fit_oriented_box(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const pcl::Indices& indices,
                             const Eigen::Vector4f& plane) {
  OrientedBox box;
  if (indices.empty()) return box;
  const Eigen::Vector3f n = plane.head<3>().normalized();
  // Any in-plane basis works: the footprint rectangle picks its own angle.
  Eigen::Vector3f helper = Eigen::Vector3f::UnitX();
  if (std::abs(n.x()) > 0.9f) helper = Eigen::Vector3f::UnitY();
  const Eigen::Vector3f u = n.cross(helper).normalized();
  const Eigen::Vector3f v = n.cross(u);

  std::vector<cv::Point2f> footprint;
  footprint.reserve(indices.size());
  float lowest = std::numeric_limits<float>::infinity(), highest = -lowest;
  for (const auto i : indices) {
    const Eigen::Vector3f p = cloud[i].getVector3fMap();
    footprint.emplace_back(u.dot(p), v.dot(p));
    const float h = n.dot(p) + plane[3];
    lowest = std::min(lowest, h);
    highest = std::max(highest, h);
  }
  const cv::RotatedRect rect = cv::minAreaRect(footprint);
  const float angle = rect.angle * static_cast<float>(M_PI / 180.0);
  Eigen::Vector2f a(std::cos(angle), std::sin(angle));  // rect.size.width runs along a
  float length = rect.size.width, width = rect.size.height;
  if (length < width) {
    std::swap(length, width);
    a = Eigen::Vector2f(-a.y(), a.x());
  }
  const Eigen::Vector3f x_axis = (a.x() * u + a.y() * v).normalized();
  box.rotation.col(0) = x_axis;
  box.rotation.col(1) = n.cross(x_axis);
  box.rotation.col(2) = n;
  box.extents = Eigen::Vector3f(length, width, highest - lowest);
  box.centre = rect.center.x * u + rect.center.y * v + n * ((lowest + highest) / 2 - plane[3]);
  return box;
}

}  // namespace gpipm::perception
