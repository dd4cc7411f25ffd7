#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include "test_paths.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/segmentation_image.hpp"
#include "gpipm_viz/png_file.hpp"
#include "gpipm_perception/synthetic_tabletop.hpp"
#include "gpipm_perception/table_segmenter.hpp"

using namespace gpipm::perception;
using namespace gpipm::perception::test;
namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

namespace {


cv::Vec3b at(const cv::Mat& image, const Cloud& cloud, pcl::index_t i) {
  return image.at<cv::Vec3b>(static_cast<int>(i / cloud.width), static_cast<int>(i % cloud.width));
}

// Render, check the pixel classes, and write the PNG where a person can look at it (kept, path printed).
void check_organized(const std::string& name, const Cloud& cloud, const TableSegmentation& r) {
  const cv::Mat image = render_segmentation(cloud, r);
  ASSERT_EQ(image.rows, static_cast<int>(cloud.height));
  ASSERT_EQ(image.cols, static_cast<int>(cloud.width));
  ASSERT_EQ(image.type(), CV_8UC3);
  // NaN pixels are black (sampled away from the labels, which may be drawn over anything).
  std::set<std::tuple<int, int, int>> object_colours;
  for (size_t k = 0; k < r.objects.size(); ++k) {
    // Most of the object's pixels carry one colour, its own (labels of neighbours may cover part of a small one).
    std::map<std::tuple<int, int, int>, size_t> counts;
    for (const auto i : r.objects[k].indices) {
      const cv::Vec3b c = at(image, cloud, i);
      ++counts[{c[0], c[1], c[2]}];
    }
    const auto mode = std::max_element(counts.begin(), counts.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
    object_colours.insert(mode->first);
    const size_t needed = r.objects[k].indices.size() * (r.objects[k].indices.size() >= 2000 ? 3 : 2) / 4;
    EXPECT_GT(mode->second, needed) << name << " object " << k;
  }
  EXPECT_EQ(object_colours.size(), r.objects.size()) << name << ": objects share a colour";
  size_t nan_black = 0, nan = 0;
  for (size_t i = 0; i < cloud.size(); ++i) {
    if (std::isfinite(cloud[i].z)) continue;
    ++nan;
    nan_black += at(image, cloud, static_cast<pcl::index_t>(i)) == cv::Vec3b(0, 0, 0);
  }
  EXPECT_GE(nan_black, nan * 98 / 100) << name;
  // Table pixels are shaded: bluer than the plain dimmed colour of the same point.
  size_t bluer = 0;
  for (const auto i : r.table_indices) bluer += at(image, cloud, i)[0] > static_cast<int>(cloud[i].b * 0.35f) + 20;
  EXPECT_GT(bluer, r.table_indices.size() * 9 / 10) << name;
  const fs::path png = fs::temp_directory_path() / ("gpipm_segmentation_" + name + ".png");
  gpipm::viz::write_png(image, png.string());
  const cv::Mat back = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0) << "PNG is lossless";
  std::printf("%s: %zu objects, picture %s\n", name.c_str(), r.objects.size(), png.c_str());
}
}  // namespace

TEST(SegmentationImage, SyntheticOrganized) {
  const auto cloud = to_pcl(make_synthetic_tabletop());
  const TableSegmentation r = TableSegmenter(SegmentationParameters{}).segment(*cloud);
  ASSERT_EQ(r.objects.size(), 4u);
  check_organized("synthetic", *cloud, r);
}

TEST(SegmentationImage, RealOrganizedScenes) {
  SegmentationParameters milk;
  milk.workspace_max.z() = 1.2f;
  milk.cluster_tolerance = 0.025f;
  const std::pair<const char*, SegmentationParameters> scenes[] = {
      {"scenes/pcl/table_scene_mug_stereo_textured.pcd", SegmentationParameters{}},
      {"scenes/pcl/milk_cartoon_all_small_clorox.pcd", milk},
      {"scenes/mosd/test16.pcd", SegmentationParameters{}},
      {"scenes/mosd/learn33.pcd", SegmentationParameters{}}};
  for (const auto& [file, parameters] : scenes) {
    const fs::path p = fs::path(data_dir()) / file;
    if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
    const auto cloud = to_pcl(load_pcd(p.string()));
    const TableSegmentation r = TableSegmenter(parameters).segment(*cloud);
    ASSERT_EQ(r.status, SegmentationStatus::ok) << file << ": " << r.message;
    check_organized(p.stem().string(), *cloud, r);
  }
}

TEST(SegmentationImage, UnorganizedCloudIsSeenFromAbove) {
  const fs::path p = fs::path(data_dir()) / "scenes/pcl/table_scene_lms400_downsampled.pcd";
  if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
  const auto cloud = to_pcl(load_pcd(p.string()));
  ASSERT_EQ(cloud->height, 1u);
  SegmentationParameters params;
  params.workspace_min = Eigen::Vector3f(-10, -10, -10);  // a laser scan, not a camera at the origin
  params.workspace_max = Eigen::Vector3f(10, 10, 10);
  params.voxel_size = 0;  // already on a 1 cm grid
  params.min_cluster_points = 50;
  const TableSegmentation r = TableSegmenter(params).segment(*cloud);
  std::printf("lms400: %s (%s)\n", to_string(r.status), r.message.c_str());
  ASSERT_EQ(r.status, SegmentationStatus::ok) << r.message;
  const cv::Mat image = render_segmentation(*cloud, r);
  EXPECT_EQ(image.cols, 640);
  EXPECT_GE(image.rows, 100);
  // The objects' saturated colours are in the picture (the dimmed scene and the shaded table are not saturated).
  ASSERT_FALSE(r.objects.empty());
  cv::Mat hsv;
  cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV);
  size_t saturated = 0;
  for (int y = 0; y < hsv.rows; ++y)
    for (int x = 0; x < hsv.cols; ++x) saturated += hsv.at<cv::Vec3b>(y, x)[1] > 200 && hsv.at<cv::Vec3b>(y, x)[2] > 200;
  EXPECT_GT(saturated, 100u * r.objects.size());
  const fs::path png = fs::temp_directory_path() / "gpipm_segmentation_lms400.png";
  gpipm::viz::write_png(image, png.string());
  std::printf("lms400: %zu objects, picture %s\n", r.objects.size(), png.c_str());
}

TEST(SegmentationImage, EmptyResultAndBadInput) {
  Cloud nan(64, 48);
  for (auto& q : nan.points) q.x = q.y = q.z = std::nanf("");
  const TableSegmentation r = TableSegmenter(SegmentationParameters{}).segment(nan);
  const cv::Mat image = render_segmentation(nan, r);
  EXPECT_EQ(image.rows, 48);
  EXPECT_EQ(cv::countNonZero(image.reshape(1)), 0) << "all black";
  // A segmentation of another cloud does not index past this one.
  const auto big = to_pcl(make_synthetic_tabletop());
  const TableSegmentation other = TableSegmenter(SegmentationParameters{}).segment(*big);
  EXPECT_THROW(render_segmentation(nan, other), std::out_of_range);
}
