#include "gpipm_perception/segmentation_image.hpp"

#include <opencv2/imgproc.hpp>

#include <pcl/common/point_tests.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace gpipm::perception {

namespace {

constexpr float kBackgroundGain = 0.35f;
const cv::Vec3b kTableTint(170, 120, 40);  // BGR, a blue wash over the dimmed table

// Well separated hues: steps of the golden ratio around the colour wheel.
cv::Vec3b object_colour(size_t k) {
  const double hue = std::fmod(0.11 + 0.618033988749895 * static_cast<double>(k), 1.0) * 180.0;
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 230, 255)), bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr.at<cv::Vec3b>(0, 0);
}

cv::Vec3b dimmed(const pcl::PointXYZRGBA& p) {
  return cv::Vec3b(static_cast<uint8_t>(p.b * kBackgroundGain), static_cast<uint8_t>(p.g * kBackgroundGain),
                   static_cast<uint8_t>(p.r * kBackgroundGain));
}

cv::Vec3b shaded_table(const cv::Vec3b& background) {
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) out[c] = static_cast<uint8_t>((background[c] + kTableTint[c]) / 2);
  return out;
}

// Numbered from 1, as the SegmentedObjects message ids and `gpipm segment` number them.
std::string object_label(size_t k, const SegmentedObject& o) {
  return fmt::format("{}: {:.0f}x{:.0f}x{:.0f} cm", k + 1, 100 * o.box.extents.x(), 100 * o.box.extents.y(),
                     100 * o.box.extents.z());
}

// The label beside the object's pixels, kept inside the image and clear of the labels already drawn, with a
// dark outline for contrast.
void draw_label(cv::Mat& image, std::vector<cv::Rect>& taken, const cv::Rect& around, const std::string& text,
                const cv::Vec3b& colour) {
  int baseline = 0;
  const double scale = 0.45;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  int x = around.x + around.width + 4;
  if (x + size.width >= image.cols) x = std::max(0, around.x - size.width - 4);
  int y = std::clamp(around.y + size.height, size.height + 1, image.rows - baseline - 1);
  for (int attempt = 0; attempt < 20; ++attempt) {
    const cv::Rect box(x, y - size.height - 1, size.width, size.height + baseline + 2);
    const bool clear = std::none_of(taken.begin(), taken.end(), [&](const cv::Rect& r) { return (r & box).area() > 0; });
    if (clear || y + size.height + baseline + 2 >= image.rows) break;
    y += size.height + baseline + 2;
  }
  taken.emplace_back(x, y - size.height - 1, size.width, size.height + baseline + 2);
  const cv::Point at(x, y);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(colour[0], colour[1], colour[2]), 1,
              cv::LINE_AA);
}

}  // namespace

cv::Mat render_segmentation(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const TableSegmentation& seg) {
  const auto check = [&](pcl::index_t i) {
    if (i < 0 || static_cast<size_t>(i) >= cloud.size())
      throw std::out_of_range("segmentation index " + std::to_string(i) + " outside the cloud of " +
                              std::to_string(cloud.size()) + " points: the segmentation is of another cloud");
  };
  for (const auto i : seg.table_indices) check(i);
  for (const auto& o : seg.objects)
    for (const auto i : o.indices) check(i);

  if (cloud.isOrganized() && cloud.height > 1) {
    cv::Mat image(static_cast<int>(cloud.height), static_cast<int>(cloud.width), CV_8UC3, cv::Scalar(0, 0, 0));
    const auto pixel = [&](pcl::index_t i) -> cv::Vec3b& {
      return image.at<cv::Vec3b>(static_cast<int>(i / cloud.width), static_cast<int>(i % cloud.width));
    };
    for (size_t i = 0; i < cloud.size(); ++i)
      if (pcl::isFinite(cloud[i])) pixel(static_cast<pcl::index_t>(i)) = dimmed(cloud[i]);
    for (const auto i : seg.table_indices) pixel(i) = shaded_table(pixel(i));
    std::vector<cv::Rect> extents(seg.objects.size());
    for (size_t k = 0; k < seg.objects.size(); ++k) {
      const cv::Vec3b colour = object_colour(k);
      int x0 = image.cols, y0 = image.rows, x1 = -1, y1 = -1;
      for (const auto i : seg.objects[k].indices) {
        pixel(i) = colour;
        const int x = static_cast<int>(i % cloud.width), y = static_cast<int>(i / cloud.width);
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
      if (x1 >= 0) extents[k] = cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
    }
    // Labels last, so that no object is painted over one.
    std::vector<cv::Rect> labels;
    for (size_t k = 0; k < seg.objects.size(); ++k)
      if (!extents[k].empty()) draw_label(image, labels, extents[k], object_label(k, seg.objects[k]), object_colour(k));
    return image;
  }

  // Top-down: look along the table normal (or the camera's y axis), the camera's x axis to the right.
  Eigen::Vector3f view_right = Eigen::Vector3f::UnitX(), view_up = Eigen::Vector3f::UnitZ();
  if (seg.has_plane()) {
    const Eigen::Vector3f n = seg.plane.head<3>().normalized();
    view_right = Eigen::Vector3f::UnitX() - n * n.x();
    if (view_right.norm() < 1e-3f) view_right = Eigen::Vector3f::UnitY() - n * n.y();
    view_right.normalize();
    view_up = n.cross(view_right);
  }
  float u0 = std::numeric_limits<float>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
  for (const auto& p : cloud.points) {
    if (!pcl::isFinite(p)) continue;
    const float u = view_right.dot(p.getVector3fMap()), v = view_up.dot(p.getVector3fMap());
    u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
  }
  const int width = 640, margin = 10;
  if (!(u1 > u0)) return cv::Mat(480, width, CV_8UC3, cv::Scalar(0, 0, 0));
  const float scale = (width - 2 * margin) / std::max(u1 - u0, 1e-3f);
  const int height = std::clamp(static_cast<int>((v1 - v0) * scale) + 2 * margin, 100, 2000);
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  const auto project = [&](const pcl::PointXYZRGBA& p) {
    return cv::Point(margin + static_cast<int>((view_right.dot(p.getVector3fMap()) - u0) * scale),
                     height - margin - static_cast<int>((view_up.dot(p.getVector3fMap()) - v0) * scale));
  };
  const auto dot = [&](const cv::Point& at, const cv::Vec3b& c) {
    cv::circle(image, at, 2, cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
  };
  for (const auto& p : cloud.points)
    if (pcl::isFinite(p)) dot(project(p), dimmed(p));
  for (const auto i : seg.table_indices) dot(project(cloud[i]), shaded_table(dimmed(cloud[i])));
  std::vector<cv::Rect> extents(seg.objects.size());
  for (size_t k = 0; k < seg.objects.size(); ++k) {
    std::vector<cv::Point> points;
    for (const auto i : seg.objects[k].indices) points.push_back(project(cloud[i]));
    for (const auto& at : points) dot(at, object_colour(k));
    if (!points.empty()) extents[k] = cv::boundingRect(points);
  }
  std::vector<cv::Rect> labels;
  for (size_t k = 0; k < seg.objects.size(); ++k)
    if (!extents[k].empty()) draw_label(image, labels, extents[k], object_label(k, seg.objects[k]), object_colour(k));
  return image;
}

cv::Mat render_segmentation_against_truth(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const TableSegmentation& seg,
                                          const std::vector<uint32_t>& labels, const SegmentationScore& score,
                                          const std::string& title) {
  if (!cloud.isOrganized() || cloud.height < 2 || labels.size() != cloud.size())
    throw std::invalid_argument("a picture against ground truth needs an organized cloud with one label per point (" +
                                std::to_string(labels.size()) + " labels, " + std::to_string(cloud.size()) + " points)");
  if (score.segment_matched.size() != seg.objects.size())
    throw std::invalid_argument("the score is of " + std::to_string(score.segment_matched.size()) +
                                " segments, the segmentation has " + std::to_string(seg.objects.size()));
  const int rows = static_cast<int>(cloud.height), cols = static_cast<int>(cloud.width);
  cv::Mat image(rows, cols, CV_8UC3, cv::Scalar(0, 0, 0));
  for (size_t i = 0; i < cloud.size(); ++i)
    if (pcl::isFinite(cloud[i])) image.at<cv::Vec3b>(static_cast<int>(i) / cols, static_cast<int>(i) % cols) = dimmed(cloud[i]);
  const cv::Vec3b red(40, 40, 230), white(255, 255, 255), yellow(0, 220, 255);
  for (size_t k = 0; k < seg.objects.size(); ++k) {
    const cv::Vec3b fill = score.segment_matched[k] ? object_colour(k) : red;
    for (const auto i : seg.objects[k].indices) {
      const int r = static_cast<int>(i) / cols, c = static_cast<int>(i) % cols;
      // Under-segmenting segments get dark diagonal stripes.
      const bool stripe = score.segment_under[k] && ((r + c) / 4) % 2 == 0;
      image.at<cv::Vec3b>(r, c) = stripe ? cv::Vec3b(fill[0] / 3, fill[1] / 3, fill[2] / 3) : fill;
    }
  }
  // Outline of every ground-truth object: its mask's contour.
  for (const ObjectMatch& m : score.matches) {
    cv::Mat mask(rows, cols, CV_8UC1, cv::Scalar(0));
    for (size_t i = 0; i < labels.size(); ++i)
      if (labels[i] == m.label) mask.at<uint8_t>(static_cast<int>(i) / cols, static_cast<int>(i) % cols) = 255;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    const cv::Vec3b c = m.best_iou >= 0.5 ? white : red;
    cv::drawContours(image, contours, -1, cv::Scalar(0, 0, 0), 3);
    cv::drawContours(image, contours, -1, cv::Scalar(c[0], c[1], c[2]), 1);
    if (!contours.empty()) {
      std::vector<cv::Rect> none;
      draw_label(image, none, cv::boundingRect(contours.front()), fmt::format("{:.2f}", m.best_iou),
                 m.best_iou >= 0.5 ? white : yellow);
    }
  }
  cv::rectangle(image, cv::Rect(0, 0, cols, 22), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(image, title, cv::Point(4, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return image;
}

}  // namespace gpipm::perception
