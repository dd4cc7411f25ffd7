#include "gpipm_viz/semantic_image.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <pcl/common/point_tests.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "gpipm_viz/category_palette.hpp"
#include "index_check.hpp"

namespace gpipm::viz {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kLabelScale = 0.45, kTitleScale = 0.55;
constexpr int kTitleBand = 24;  // rows darkened under the title
const cv::Scalar kWhite(255, 255, 255), kBlack(0, 0, 0);

cv::Vec3b bgr(const pcl::PointXYZRGBA& p) { return cv::Vec3b(p.b, p.g, p.r); }
cv::Scalar scalar(const Rgb& c) { return cv::Scalar(c.b, c.g, c.r); }

bool finite(const Eigen::Vector3f& v) { return v.allFinite(); }

// The cloud drawn, and where each object's label goes (none when the object has no place in the picture).
struct Drawing {
  cv::Mat image;
  std::vector<std::optional<cv::Point>> anchors;
};

// The object's point nearest its centroid (its first finite point when the centroid is unknown); failing that,
// the cloud's point nearest the centroid.
std::optional<std::size_t> anchor_point(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const LabelledObject& o) {
  const bool centroid_known = finite(o.centroid);
  std::optional<std::size_t> best;
  float best_distance = std::numeric_limits<float>::infinity();
  const auto consider = [&](std::size_t i) {
    if (!pcl::isFinite(cloud[i])) return;
    const float d = centroid_known ? (cloud[i].getVector3fMap() - o.centroid).squaredNorm() : 0.0f;
    if (!best || d < best_distance) {
      best_distance = d;
      best = i;
    }
  };
  for (const int i : o.indices) {
    consider(static_cast<std::size_t>(i));
    if (best && !centroid_known) break;
  }
  if (!best && centroid_known)
    for (std::size_t i = 0; i < cloud.size(); ++i) consider(i);
  return best;
}

Drawing draw_organised(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const std::vector<LabelledObject>& objects) {
  Drawing d;
  d.image = cv::Mat(static_cast<int>(cloud.height), static_cast<int>(cloud.width), CV_8UC3, kBlack);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (pcl::isFinite(cloud[i]))
      d.image.at<cv::Vec3b>(static_cast<int>(i / cloud.width), static_cast<int>(i % cloud.width)) = bgr(cloud[i]);
  for (const auto& o : objects) {
    const auto i = anchor_point(cloud, o);
    d.anchors.push_back(i ? std::optional<cv::Point>(cv::Point(static_cast<int>(*i % cloud.width),
                                                               static_cast<int>(*i / cloud.width)))
                          : std::nullopt);
  }
  return d;
}

// Looking down z: x to the right, y up, the higher of two points on one pixel drawn last.
Drawing draw_top_down(const pcl::PointCloud<pcl::PointXYZRGBA>& cloud, const std::vector<LabelledObject>& objects) {
  constexpr int kWidth = 640, kMargin = 16, kMinHeight = 200, kMaxHeight = 2000, kDotRadius = 2;
  std::vector<std::size_t> order;
  float x0 = std::numeric_limits<float>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    if (!pcl::isFinite(p)) continue;
    order.push_back(i);
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  }
  Drawing d;
  if (order.empty()) {
    d.image = cv::Mat(480, kWidth, CV_8UC3, kBlack);
    d.anchors.assign(objects.size(), std::nullopt);
    return d;
  }
  const float span_x = std::max(x1 - x0, 1e-3f), span_y = std::max(y1 - y0, 1e-3f);
  const int top = kTitleBand + kMargin;
  const float scale = std::min((kWidth - 2 * kMargin) / span_x, (kMaxHeight - top - kMargin) / span_y);
  const int height = std::max(kMinHeight, top + kMargin + static_cast<int>(std::ceil(span_y * scale)));
  d.image = cv::Mat(height, kWidth, CV_8UC3, kBlack);
  const auto project = [&](float x, float y) {
    return cv::Point(kMargin + static_cast<int>(std::lround((x - x0) * scale)),
                     height - kMargin - static_cast<int>(std::lround((y - y0) * scale)));
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return cloud[a].z < cloud[b].z; });
  for (const std::size_t i : order) {
    const cv::Vec3b c = bgr(cloud[i]);
    cv::circle(d.image, project(cloud[i].x, cloud[i].y), kDotRadius, cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
  }
  const cv::Rect inside(0, 0, d.image.cols, d.image.rows);
  for (const auto& o : objects) {
    std::optional<cv::Point> at;
    if (finite(o.centroid)) {
      at = project(o.centroid.x(), o.centroid.y());
    } else if (const auto i = anchor_point(cloud, o)) {
      at = project(cloud[*i].x, cloud[*i].y);
    }
    if (at) *at = cv::Point(std::clamp(at->x, 0, inside.width - 1), std::clamp(at->y, 0, inside.height - 1));
    d.anchors.push_back(at);
  }
  return d;
}

void outlined_text(cv::Mat& image, const std::string& text, cv::Point at, double scale) {
  cv::putText(image, text, at, kFont, scale, kBlack, 3, cv::LINE_AA);
  cv::putText(image, text, at, kFont, scale, kWhite, 1, cv::LINE_AA);
}

void darken(cv::Mat& image, cv::Rect area, double keep) {
  area &= cv::Rect(0, 0, image.cols, image.rows);
  if (area.empty()) return;
  cv::Mat roi = image(area);
  roi.convertTo(roi, -1, keep, 0);
}

std::string label_text(const LabelledObject& o) {
  return fmt::format("{} {:.2f}", o.category, o.confidence);
}

// A ring on the anchor and the label to its right (left near the right edge), moved down past labels already
// drawn so that none hides another.
void draw_label(cv::Mat& image, std::vector<cv::Rect>& taken, cv::Point anchor, const std::string& text) {
  cv::circle(image, anchor, 4, kBlack, 3, cv::LINE_AA);
  cv::circle(image, anchor, 4, kWhite, 1, cv::LINE_AA);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, kLabelScale, 1, &baseline);
  const int line = size.height + baseline + 3;
  int x = anchor.x + 8;
  if (x + size.width >= image.cols) x = std::max(0, anchor.x - 8 - size.width);
  const int lowest = std::max(size.height + 1, image.rows - baseline - 2);
  int y = std::clamp(anchor.y + size.height / 2, size.height + 1, lowest);
  const auto box_at = [&](int row) { return cv::Rect(x - 1, row - size.height - 1, size.width + 2, line); };
  for (int attempt = 0; attempt < 30; ++attempt) {
    const cv::Rect box = box_at(y);
    const bool clear = std::none_of(taken.begin(), taken.end(), [&](const cv::Rect& r) { return (r & box).area() > 0; });
    if (clear || y + line > lowest) break;
    y += line;
  }
  taken.push_back(box_at(y));
  outlined_text(image, text, cv::Point(x, y), kLabelScale);
}

// The confident objects' categories in order of first appearance, then "uncertain" when some object is.
std::vector<std::pair<std::string, Rgb>> legend_entries(const std::vector<LabelledObject>& objects,
                                                        double uncertain_below) {
  std::vector<std::pair<std::string, Rgb>> entries;
  bool any_uncertain = false;
  for (const auto& o : objects) {
    if (is_uncertain(o, uncertain_below)) {
      any_uncertain = true;
      continue;
    }
    const bool listed = std::any_of(entries.begin(), entries.end(), [&](const auto& e) { return e.first == o.category; });
    if (!listed) entries.emplace_back(o.category, category_colour(o.category));
  }
  if (any_uncertain) {
    entries.emplace_back(fmt::format("uncertain (< {:.2f})", uncertain_below), uncertain_colour());
  }
  return entries;
}

void draw_legend(cv::Mat& image, const std::vector<std::pair<std::string, Rgb>>& entries) {
  if (entries.empty()) return;
  constexpr int kPad = 6, kSwatch = 12, kRow = 18;
  int baseline = 0, text_width = 0;
  for (const auto& e : entries)
    text_width = std::max(text_width, cv::getTextSize(e.first, kFont, kLabelScale, 1, &baseline).width);
  const int width = kPad + kSwatch + kPad + text_width + kPad, height = kPad + kRow * static_cast<int>(entries.size());
  const cv::Rect box(0, image.rows - height, width, height);
  darken(image, box, 0.35);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const int row_top = box.y + kPad / 2 + kRow * static_cast<int>(k);
    const cv::Rect swatch(kPad, row_top + (kRow - kSwatch) / 2, kSwatch, kSwatch);
    cv::rectangle(image, swatch, scalar(entries[k].second), cv::FILLED);
    cv::rectangle(image, swatch, kWhite, 1);
    outlined_text(image, entries[k].first, cv::Point(2 * kPad + kSwatch, row_top + kRow - 5), kLabelScale);
  }
}

void draw_title(cv::Mat& image, const std::string& title) {
  if (title.empty()) return;
  darken(image, cv::Rect(0, 0, image.cols, kTitleBand), 0.35);
  outlined_text(image, title, cv::Point(6, kTitleBand - 7), kTitleScale);
}

}  // namespace

cv::Mat render_semantic_image(const pcl::PointCloud<pcl::PointXYZRGBA>& coloured,
                              const std::vector<LabelledObject>& objects, const std::string& title,
                              double uncertain_below) {
  detail::check_indices(objects, coloured.size(), "render_semantic_image");
  Drawing d = coloured.isOrganized() && coloured.height > 1 ? draw_organised(coloured, objects)
                                                           : draw_top_down(coloured, objects);
  // Overlays last, labels after the legend and title so that an object's label is never covered.
  draw_title(d.image, title);
  draw_legend(d.image, legend_entries(objects, uncertain_below));
  std::vector<cv::Rect> taken;
  for (std::size_t k = 0; k < objects.size(); ++k)
    if (d.anchors[k]) draw_label(d.image, taken, *d.anchors[k], label_text(objects[k]));
  return d.image;
}

}  // namespace gpipm::viz
