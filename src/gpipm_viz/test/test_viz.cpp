// The palette, the semantic colouring of clouds and their PCD and PNG pictures, on small synthetic scenes.
// GPIPM_VIZ_KEEP=<existing dir> keeps the rendered pictures there for a look.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <pcl/common/point_tests.h>
#include <pcl/io/pcd_io.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "gpipm_viz/category_palette.hpp"
#include "gpipm_viz/png_file.hpp"
#include "gpipm_viz/semantic_cloud.hpp"
#include "gpipm_viz/semantic_image.hpp"

namespace fs = std::filesystem;
using gpipm::viz::LabelledObject;
using gpipm::viz::Rgb;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

namespace {

// A fresh directory per test, removed afterwards (tests may run in parallel).
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("gpipm_viz_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

int distance(const Rgb& a, const Rgb& b) {
  const int dr = a.r - b.r, dg = a.g - b.g, db = a.b - b.b;
  return static_cast<int>(std::lround(std::sqrt(dr * dr + dg * dg + db * db)));
}

Rgb rgb_of(const pcl::PointXYZRGBA& p) { return {p.r, p.g, p.b}; }
cv::Vec3b bgr_of(const Rgb& c) { return cv::Vec3b(c.b, c.g, c.r); }

// An organised table seen from above at 1 m, 1 cm per pixel, with varied colours, a row of NaN pixels, a mug
// (60x60 pixels) and a banana (60x30 pixels).
struct Scene {
  Cloud cloud;
  std::vector<LabelledObject> objects;
};

constexpr int kWidth = 320, kHeight = 240;
constexpr int kNanRow = 100, kNanFrom = 150, kNanTo = 160;

LabelledObject block(const Cloud& cloud, const std::string& category, double confidence, int u0, int u1, int v0,
                     int v1) {
  LabelledObject o;
  o.category = category;
  o.confidence = confidence;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) {
      o.indices.push_back(v * kWidth + u);
      sum += cloud[static_cast<std::size_t>(v * kWidth + u)].getVector3fMap();
    }
  o.centroid = sum / static_cast<float>(o.indices.size());
  return o;
}

Scene organised_scene() {
  Scene s;
  s.cloud = Cloud(kWidth, kHeight);
  s.cloud.is_dense = false;
  for (int v = 0; v < kHeight; ++v)
    for (int u = 0; u < kWidth; ++u) {
      auto& p = s.cloud.at(u, v);
      p.x = 0.01f * (u - kWidth / 2), p.y = 0.01f * (v - kHeight / 2), p.z = 1.0f;
      p.r = static_cast<std::uint8_t>((u * 7) % 256), p.g = static_cast<std::uint8_t>((v * 5) % 256), p.b = 120;
      p.a = 200;
      if (v == kNanRow && u >= kNanFrom && u < kNanTo) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
    }
  s.objects.push_back(block(s.cloud, "mug", 0.93, 40, 100, 120, 180));
  s.objects.push_back(block(s.cloud, "banana", 0.71, 170, 230, 140, 170));
  return s;
}

bool in_object(const LabelledObject& o, int index) {
  return std::find(o.indices.begin(), o.indices.end(), index) != o.indices.end();
}

// Pixels in the rectangle whose every channel passes `test`.
template <typename Test>
int count_pixels(const cv::Mat& image, cv::Rect area, Test test) {
  area &= cv::Rect(0, 0, image.cols, image.rows);
  int n = 0;
  for (int y = area.y; y < area.y + area.height; ++y)
    for (int x = area.x; x < area.x + area.width; ++x) n += test(image.at<cv::Vec3b>(y, x)) ? 1 : 0;
  return n;
}

bool whiteish(const cv::Vec3b& c) { return c[0] > 220 && c[1] > 220 && c[2] > 220; }
bool blackish(const cv::Vec3b& c) { return c[0] < 25 && c[1] < 25 && c[2] < 25; }

}  // namespace

TEST(CategoryPalette, BuiltInCategoriesHaveTheDocumentedColours) {
  // The simulator's categories in its order, with the colours of README.md's table.
  const std::vector<std::pair<std::string, std::string>> documented = {
      {"can", "#d62839"},   {"bottle", "#2e6fd8"}, {"mug", "#f08a24"},    {"cup", "#35a852"},
      {"bowl", "#8e4fcb"},  {"plate", "#19b8c9"},  {"box", "#8f5a32"},    {"ball", "#ec6ab0"},
      {"banana", "#f2d21b"}, {"carton", "#10706a"}, {"fruit", "#a4cf2e"}};
  const auto& palette = gpipm::viz::documented_palette();
  ASSERT_EQ(palette.size(), documented.size());
  for (std::size_t k = 0; k < documented.size(); ++k) {
    EXPECT_EQ(palette[k].first, documented[k].first);
    EXPECT_EQ(gpipm::viz::to_hex(palette[k].second), documented[k].second) << documented[k].first;
    EXPECT_EQ(gpipm::viz::category_colour(documented[k].first), palette[k].second) << documented[k].first;
    EXPECT_EQ(gpipm::viz::category_colour(documented[k].first), gpipm::viz::category_colour(documented[k].first));
  }
}

TEST(CategoryPalette, BuiltInColoursArePairwiseDistinctAndNotGrey) {
  const auto& palette = gpipm::viz::documented_palette();
  for (std::size_t a = 0; a < palette.size(); ++a) {
    const Rgb c = palette[a].second;
    EXPECT_GE(std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}), 80) << palette[a].first << " is too grey";
    EXPECT_GE(distance(c, gpipm::viz::uncertain_colour()), 80) << palette[a].first;
    for (std::size_t b = a + 1; b < palette.size(); ++b)
      EXPECT_GE(distance(c, palette[b].second), 60) << palette[a].first << " vs " << palette[b].first;
  }
  const Rgb grey = gpipm::viz::uncertain_colour();
  EXPECT_TRUE(grey.r == grey.g && grey.g == grey.b);
  EXPECT_GT(grey.r, 0.4 * 255) << "uncertain grey must be brighter than every dimmed background point";
}

TEST(CategoryPalette, UnknownNamesGetADeterministicFallbackColour) {
  const auto& fallback = gpipm::viz::fallback_palette();
  std::set<std::string> colours;
  for (const std::string name : {"spatula", "fork", "knife", "teapot", "sponge", "glass", "tray", "lid", "jar",
                                 "pan", "spoon", "vase", ""}) {
    const Rgb c = gpipm::viz::category_colour(name);
    EXPECT_EQ(c, gpipm::viz::category_colour(std::string(name))) << name;
    EXPECT_NE(std::find(fallback.begin(), fallback.end(), c), fallback.end()) << name;
    colours.insert(gpipm::viz::to_hex(c));
  }
  EXPECT_GE(colours.size(), 4u) << "the hash should spread names over the fallback list";
  // 32-bit FNV-1a of the name modulo 8 (checked by hand): the same on every machine and build.
  EXPECT_EQ(gpipm::viz::to_hex(gpipm::viz::category_colour("spatula")), "#5c7a1f");
  EXPECT_EQ(gpipm::viz::to_hex(gpipm::viz::category_colour("teapot")), "#b22d6e");
}

TEST(SemanticCloud, ColoursExactlyTheObjectsAndDimsTheRest) {
  const Scene s = organised_scene();
  const Cloud coloured = gpipm::viz::colour_by_category(s.cloud, s.objects);
  ASSERT_EQ(coloured.size(), s.cloud.size());
  const Rgb mug = gpipm::viz::category_colour("mug"), banana = gpipm::viz::category_colour("banana");
  int object_points = 0;
  for (int i = 0; i < static_cast<int>(coloured.size()); ++i) {
    const auto& in = s.cloud[static_cast<std::size_t>(i)];
    const auto& out = coloured[static_cast<std::size_t>(i)];
    EXPECT_EQ(out.a, in.a);
    if (in_object(s.objects[0], i)) {
      ASSERT_EQ(rgb_of(out), mug) << "point " << i;
      ++object_points;
    } else if (in_object(s.objects[1], i)) {
      ASSERT_EQ(rgb_of(out), banana) << "point " << i;
      ++object_points;
    } else {
      const long grey = std::lround(0.4 * (0.299 * in.r + 0.587 * in.g + 0.114 * in.b));
      ASSERT_TRUE(out.r == out.g && out.g == out.b) << "point " << i << " is not grey";
      ASSERT_NEAR(out.r, grey, 1) << "point " << i;
    }
    if (pcl::isFinite(in)) {
      ASSERT_EQ(out.getVector3fMap(), in.getVector3fMap()) << "point " << i;
    }
  }
  EXPECT_EQ(object_points, 60 * 60 + 60 * 30);
}

TEST(SemanticCloud, ObjectsBelowTheThresholdAreUncertainGrey) {
  Scene s = organised_scene();
  s.objects[1].confidence = 0.3;
  const Cloud coloured = gpipm::viz::colour_by_category(s.cloud, s.objects, 0.5);
  EXPECT_EQ(rgb_of(coloured[static_cast<std::size_t>(s.objects[0].indices[0])]), gpipm::viz::category_colour("mug"));
  for (const int i : s.objects[1].indices)
    ASSERT_EQ(rgb_of(coloured[static_cast<std::size_t>(i)]), gpipm::viz::uncertain_colour());
  s.objects[0].confidence = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(gpipm::viz::is_uncertain(s.objects[0], 0.0)) << "an unknown confidence is not a confident one";
  EXPECT_THROW(gpipm::viz::colour_by_category(s.cloud, s.objects, std::nan("")), std::invalid_argument);
}

TEST(SemanticCloud, KeepsOrganisationAndNanPoints) {
  const Scene s = organised_scene();
  const Cloud coloured = gpipm::viz::colour_by_category(s.cloud, s.objects);
  EXPECT_EQ(coloured.width, static_cast<std::uint32_t>(kWidth));
  EXPECT_EQ(coloured.height, static_cast<std::uint32_t>(kHeight));
  EXPECT_TRUE(coloured.isOrganized());
  EXPECT_FALSE(coloured.is_dense);
  for (int u = kNanFrom; u < kNanTo; ++u) EXPECT_TRUE(std::isnan(coloured.at(u, kNanRow).z)) << u;

  Cloud flat;
  for (int i = 0; i < 50; ++i) flat.push_back(s.cloud[static_cast<std::size_t>(i)]);
  const Cloud flat_coloured = gpipm::viz::colour_by_category(flat, {});
  EXPECT_EQ(flat_coloured.width, 50u);
  EXPECT_EQ(flat_coloured.height, 1u);
}

TEST(SemanticCloud, IndexOutsideTheCloudThrowsNamingObjectAndIndex) {
  Scene s = organised_scene();
  s.objects[1].indices.push_back(kWidth * kHeight);
  try {
    gpipm::viz::colour_by_category(s.cloud, s.objects);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'banana'"), std::string::npos) << what;
    EXPECT_NE(what.find(std::to_string(kWidth * kHeight)), std::string::npos) << what;
  }
  s.objects[1].indices.back() = -3;
  EXPECT_THROW(gpipm::viz::colour_by_category(s.cloud, s.objects), std::out_of_range);
  try {
    gpipm::viz::render_semantic_image(s.cloud, s.objects, "cycle 1");
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("-3"), std::string::npos) << e.what();
  }
}

TEST(SemanticImage, PngShowsObjectColoursLabelsLegendAndTitle) {
  const TempDir dir;
  const Scene s = organised_scene();
  const Cloud coloured = gpipm::viz::colour_by_category(s.cloud, s.objects);
  const std::string path = dir.file("cycle_3.png");
  gpipm::viz::write_png(gpipm::viz::render_semantic_image(coloured, s.objects, "cycle 3: 2 objects"), path);
  if (std::getenv("GPIPM_VIZ_KEEP")) fs::copy_file(path, std::string(std::getenv("GPIPM_VIZ_KEEP")) + "/organised.png",
                                                   fs::copy_options::overwrite_existing);
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  ASSERT_EQ(image.cols, kWidth);
  ASSERT_EQ(image.rows, kHeight);

  const cv::Vec3b mug = bgr_of(gpipm::viz::category_colour("mug"));
  const cv::Vec3b banana = bgr_of(gpipm::viz::category_colour("banana"));
  // Object pixels away from their labels (which sit right of the centroids (70, 150) and (200, 155)).
  EXPECT_EQ(image.at<cv::Vec3b>(122, 42), mug);
  EXPECT_EQ(image.at<cv::Vec3b>(178, 98), mug);
  EXPECT_EQ(image.at<cv::Vec3b>(141, 171), banana);
  // The background is a dimmed grey, NaN pixels black.
  const cv::Vec3b background = image.at<cv::Vec3b>(60, 300);
  EXPECT_TRUE(background[0] == background[1] && background[1] == background[2]) << background;
  for (int u = kNanFrom; u < kNanTo; ++u) EXPECT_EQ(image.at<cv::Vec3b>(kNanRow, u), cv::Vec3b(0, 0, 0)) << u;

  // "mug 0.93" in white with a black outline beside the mug's centroid pixel; no white there before.
  const cv::Rect beside_mug(70, 138, 90, 24);
  EXPECT_GT(count_pixels(image, beside_mug, whiteish), 30);
  EXPECT_GT(count_pixels(image, beside_mug, blackish), 30);
  const cv::Rect beside_banana(200, 143, 90, 24);
  EXPECT_GT(count_pixels(image, beside_banana, whiteish), 30);
  const cv::Rect far_from_labels(150, 40, 40, 40);
  EXPECT_EQ(count_pixels(image, far_from_labels, whiteish), 0);

  // Legend swatches bottom left, over a grey background where no object is; the title in the top band.
  const cv::Rect legend(0, kHeight - 50, 24, 50);
  EXPECT_GT(count_pixels(image, legend, [&](const cv::Vec3b& c) { return c == mug; }), 50);
  EXPECT_GT(count_pixels(image, legend, [&](const cv::Vec3b& c) { return c == banana; }), 50);
  EXPECT_GT(count_pixels(image, cv::Rect(0, 0, 160, 24), whiteish), 40);
}

TEST(SemanticImage, UncertainObjectsHaveAnUncertainLegendEntry) {
  Scene s = organised_scene();
  s.objects[1].confidence = 0.2;
  const Cloud coloured = gpipm::viz::colour_by_category(s.cloud, s.objects, 0.5);
  const cv::Mat image = gpipm::viz::render_semantic_image(coloured, s.objects, "cycle 4", 0.5);
  const cv::Vec3b grey = bgr_of(gpipm::viz::uncertain_colour());
  const cv::Vec3b banana = bgr_of(gpipm::viz::category_colour("banana"));
  const cv::Rect legend(0, kHeight - 50, 24, 50);
  EXPECT_GT(count_pixels(image, legend, [&](const cv::Vec3b& c) { return c == grey; }), 50);
  EXPECT_EQ(count_pixels(image, cv::Rect(0, 0, kWidth, kHeight), [&](const cv::Vec3b& c) { return c == banana; }), 0)
      << "an uncertain banana is neither drawn nor listed in the banana colour";
}

TEST(SemanticImage, UnorganisedCloudIsSeenFromAbove) {
  // A 1 m x 0.6 m table at z = 0 and a mug-coloured cylinder standing at (0.2, 0.1).
  const Rgb mug = gpipm::viz::category_colour("mug");
  Cloud cloud;
  for (int i = 0; i <= 100; ++i)
    for (int j = 0; j <= 60; ++j) {
      pcl::PointXYZRGBA p;
      p.x = -0.5f + 0.01f * i, p.y = -0.3f + 0.01f * j, p.z = 0.0f;
      p.r = p.g = p.b = 60, p.a = 255;
      cloud.push_back(p);
    }
  LabelledObject object{{}, "mug", 0.88, Eigen::Vector3f(0.2f, 0.1f, 0.05f)};
  for (int k = 0; k < 36; ++k)
    for (int h = 0; h <= 10; ++h) {
      pcl::PointXYZRGBA p;
      const float angle = static_cast<float>(k) * 3.14159265f / 18.0f;
      p.x = 0.2f + 0.04f * std::cos(angle), p.y = 0.1f + 0.04f * std::sin(angle), p.z = 0.01f * h;
      p.r = mug.r, p.g = mug.g, p.b = mug.b, p.a = 255;
      object.indices.push_back(static_cast<int>(cloud.size()));
      cloud.push_back(p);
    }
  ASSERT_FALSE(cloud.isOrganized() && cloud.height > 1);
  const cv::Mat image = gpipm::viz::render_semantic_image(cloud, {object}, "top down");
  if (std::getenv("GPIPM_VIZ_KEEP")) cv::imwrite(std::string(std::getenv("GPIPM_VIZ_KEEP")) + "/top_down.png", image);
  ASSERT_EQ(image.cols, 640);
  ASSERT_EQ(image.type(), CV_8UC3);
  const cv::Vec3b colour = bgr_of(mug);
  double sum_x = 0, sum_y = 0;
  int n = 0;
  for (int y = 0; y < image.rows - 30; ++y)  // above the legend's swatch
    for (int x = 0; x < image.cols; ++x)
      if (image.at<cv::Vec3b>(y, x) == colour) sum_x += x, sum_y += y, ++n;
  ASSERT_GT(n, 100);
  // x = 0.2 of [-0.5, 0.5] is at 70% of the width; y = 0.1 is above the table's middle (image y grows down).
  const double mean_x = sum_x / n, mean_y = sum_y / n;
  EXPECT_NEAR(mean_x, 16 + 0.7 * (640 - 32), 10);
  EXPECT_LT(mean_y, image.rows / 2.0 + 12 - 30);
  EXPECT_GT(count_pixels(image, cv::Rect(static_cast<int>(mean_x), static_cast<int>(mean_y) - 12, 100, 24), whiteish),
            30);
}

TEST(SemanticPcd, RoundTripKeepsColoursAndOrganisation) {
  const TempDir dir;
  const Scene s = organised_scene();
  const Cloud coloured = gpipm::viz::colour_by_category(s.cloud, s.objects);
  const std::string path = dir.file("cycle_3.pcd");
  gpipm::viz::write_semantic_pcd(path, coloured);

  std::ifstream file(path, std::ios::binary);
  std::string line;
  bool binary = false;
  while (std::getline(file, line))
    if (line.rfind("DATA", 0) == 0) {
      binary = line == "DATA binary_compressed";
      break;
    }
  EXPECT_TRUE(binary) << "last header line: " << line;

  Cloud loaded;
  ASSERT_EQ(pcl::io::loadPCDFile(path, loaded), 0);
  ASSERT_EQ(loaded.width, coloured.width);
  ASSERT_EQ(loaded.height, coloured.height);
  for (std::size_t i = 0; i < coloured.size(); ++i) {
    ASSERT_EQ(rgb_of(loaded[i]), rgb_of(coloured[i])) << "point " << i;
    ASSERT_EQ(loaded[i].a, coloured[i].a) << "point " << i;
    if (pcl::isFinite(coloured[i])) {
      ASSERT_EQ(loaded[i].getVector3fMap(), coloured[i].getVector3fMap()) << "point " << i;
    } else {
      ASSERT_TRUE(std::isnan(loaded[i].z)) << "point " << i;
    }
  }
}

TEST(Writers, MissingDirectoryThrowsNamingThePath) {
  const TempDir dir;
  const Scene s = organised_scene();
  const std::string pcd = dir.file("no/such/dir/cycle.pcd"), png = dir.file("no/such/dir/cycle.png");
  try {
    gpipm::viz::write_semantic_pcd(pcd, s.cloud);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(pcd), std::string::npos) << e.what();
  }
  try {
    gpipm::viz::write_png(gpipm::viz::render_semantic_image(s.cloud, s.objects, "x"), png);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(png), std::string::npos) << e.what();
  }
  EXPECT_THROW(gpipm::viz::write_png(cv::Mat(), dir.file("empty.png")), std::runtime_error);
  EXPECT_FALSE(fs::exists(pcd));
  EXPECT_FALSE(fs::exists(png));
}
