#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <tuple>

#include "test_paths.hpp"
#include "gpipm_perception/bag_of_words.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/fpfh_features.hpp"
#include "gpipm_perception/grid_search.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/synthetic_tabletop.hpp"
#include "gpipm_perception/table_segmenter.hpp"

using namespace gpipm::perception;
using namespace gpipm::perception::test;
namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

namespace {


// The description tests want whole objects (a mug with its handle): the cluster path, which keeps them.
SegmentationParameters whole_objects() {
  SegmentationParameters p;
  p.surface_edges = false;
  return p;
}

SegmentationParameters milk_parameters() {
  SegmentationParameters p = whole_objects();
  p.workspace_max.z() = 1.2f;
  p.cluster_tolerance = 0.025f;
  return p;
}

struct Scene {
  Cloud::Ptr cloud;
  TableSegmentation segmentation;
  std::vector<Eigen::MatrixXf> features;
};

// The two PCL scenes segmented and described once for all tests of this file.
const std::map<std::string, Scene>& scenes() {
  static const std::map<std::string, Scene> loaded = [] {
    std::map<std::string, Scene> out;
    const FpfhFeatures fpfh(FpfhParameters{});
    const std::tuple<const char*, const char*, SegmentationParameters> files[] = {
        {"mug", "table_scene_mug_stereo_textured.pcd", whole_objects()},
        {"milk", "milk_cartoon_all_small_clorox.pcd", milk_parameters()}};
    for (const auto& [name, file, parameters] : files) {
      const fs::path p = fs::path(data_dir()) / "scenes/pcl" / file;
      if (!fs::exists(p)) continue;
      Scene s;
      s.cloud = to_pcl(load_pcd(p.string()));
      s.segmentation = TableSegmenter(parameters).segment(*s.cloud);
      s.features = fpfh.compute(s.segmentation);
      out.emplace(name, std::move(s));
    }
    return out;
  }();
  return loaded;
}

#define REQUIRE_SCENES()                                                                          \
  if (scenes().size() < 2) GTEST_SKIP() << "GPIPM_DATA not available (scenes/pcl missing under " \
                                        << data_dir() << ")"

Eigen::MatrixXf all_features() {
  std::vector<const Eigen::MatrixXf*> parts;
  Eigen::Index rows = 0;
  for (const auto& [name, s] : scenes())
    for (const auto& f : s.features) parts.push_back(&f), rows += f.rows();
  Eigen::MatrixXf out(rows, kFpfhBins);
  Eigen::Index r = 0;
  for (const auto* f : parts) out.middleRows(r, f->rows()) = *f, r += f->rows();
  return out;
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A small valid codebook file, 3 words of dimension 2, to corrupt in the tests.
const char* kSmallCodebook = "gpipm_codebook\nversion 1\nwords 3\ndimension 2\n1 2\n3 4\n5 6\n";

void expect_rejected(const std::string& text, const std::string& where, const std::string& what) {
  const fs::path p = temp_path("bad_codebook.txt");
  write_text(p, text);
  try {
    Codebook::load(p.string());
    FAIL() << "accepted: " << text;
  } catch (const CodebookError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p.string() + ":" + where + ":"), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
  fs::remove(p);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
}  // namespace

TEST(GridSearch, AgreesWithBruteForce) {
  // Clustered random points (some NaN), a grid over a subset of them, queries inside and outside the data.
  auto cloud = pcl::make_shared<Cloud>();
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-0.2f, 0.2f);
  for (int i = 0; i < 3000; ++i) {
    pcl::PointXYZRGBA q;
    q.x = u(rng), q.y = u(rng), q.z = 1 + 0.1f * u(rng);
    if (i % 97 == 0) q.z = std::nanf("");
    cloud->push_back(q);
  }
  auto subset = pcl::make_shared<pcl::Indices>();
  for (int i = 0; i < 3000; i += 3) subset->push_back(i);
  GridSearch grid(0.02f);
  grid.setInputCloud(cloud, subset);
  for (int query = 0; query < 200; ++query) {
    pcl::PointXYZRGBA q;
    q.x = 1.5f * u(rng), q.y = 1.5f * u(rng), q.z = 1 + 0.3f * u(rng);
    for (const double radius : {0.005, 0.02, 0.05}) {
      pcl::Indices found;
      std::vector<float> d2;
      grid.radiusSearch(q, radius, found, d2);
      std::set<int> expected;
      for (const auto i : *subset)
        if (std::isfinite((*cloud)[i].z) &&
            ((*cloud)[i].getVector3fMap() - q.getVector3fMap()).squaredNorm() <= radius * radius)
          expected.insert(i);
      ASSERT_EQ(std::set<int>(found.begin(), found.end()), expected) << "radius " << radius;
      for (size_t k = 0; k < found.size(); ++k)
        EXPECT_FLOAT_EQ(d2[k], ((*cloud)[found[k]].getVector3fMap() - q.getVector3fMap()).squaredNorm());
    }
    pcl::Indices nearest;
    std::vector<float> nd2;
    ASSERT_EQ(grid.nearestKSearch(q, 5, nearest, nd2), 5);
    std::vector<std::pair<float, int>> all;
    for (const auto i : *subset)
      if (std::isfinite((*cloud)[i].z))
        all.emplace_back(((*cloud)[i].getVector3fMap() - q.getVector3fMap()).squaredNorm(), i);
    std::sort(all.begin(), all.end());
    for (int k = 0; k < 5; ++k) EXPECT_FLOAT_EQ(nd2[k], all[k].first);
  }
  pcl::Indices found;
  std::vector<float> d2;
  EXPECT_EQ(grid.radiusSearch((*cloud)[3], 0.05, found, d2, 3), 3) << "max_nn honoured";
  EXPECT_EQ(grid.radiusSearch((*cloud)[0], 0.05, found, d2), 0) << "a NaN query finds nothing";
  EXPECT_THROW(GridSearch(0.0f), std::invalid_argument);
}

TEST(FpfhFeatures, RowsAre33WideFiniteAndCoverTheObject) {
  REQUIRE_SCENES();
  for (const auto& [name, s] : scenes()) {
    ASSERT_EQ(s.features.size(), s.segmentation.objects.size());
    for (size_t k = 0; k < s.features.size(); ++k) {
      const Eigen::MatrixXf& f = s.features[k];
      const size_t points = s.segmentation.objects[k].voxel_indices.size();
      std::printf("%s object %zu: %zu voxels -> %ld FPFH rows\n", name.c_str(), k, points, static_cast<long>(f.rows()));
      EXPECT_EQ(f.cols(), kFpfhBins);
      EXPECT_TRUE(f.allFinite());
      // One feature per 7.5 mm cell of a 5 mm voxel cloud: between a quarter and two thirds of the points.
      EXPECT_LE(static_cast<double>(f.rows()), 0.67 * static_cast<double>(points));
      EXPECT_GE(static_cast<double>(f.rows()), 0.25 * static_cast<double>(points));
      // Each FPFH is three 11-bin histograms of percentages: every sub-histogram sums to ~100.
      for (Eigen::Index r = 0; r < f.rows(); r += 97)
        for (int h = 0; h < 3; ++h) EXPECT_NEAR(f.row(r).segment(11 * h, 11).sum(), 100.0f, 0.5f);
    }
  }
}

TEST(FpfhFeatures, EmptyObjectAndBadParameters) {
  const FpfhFeatures fpfh(FpfhParameters{});
  Cloud scene;
  EXPECT_EQ(fpfh.compute(scene, {}).rows(), 0);
  EXPECT_EQ(fpfh.compute(scene, {}).cols(), kFpfhBins);
  Cloud two;
  two.resize(2);
  EXPECT_THROW(fpfh.compute(two, {5}), std::out_of_range);
  two[0].x = two[0].y = two[0].z = two[1].x = two[1].y = two[1].z = std::nanf("");
  EXPECT_EQ(fpfh.compute(two, {0, 1}).rows(), 0) << "NaN points have no feature";
  FpfhParameters p;
  p.feature_radius = 0.005f;  // below the normal radius
  EXPECT_THROW(FpfhFeatures{p}, std::invalid_argument);
  p = {};
  p.normal_radius = -1;
  EXPECT_THROW(FpfhFeatures{p}, std::invalid_argument);
  p = {};
  p.feature_spacing = -0.01f;
  EXPECT_THROW(FpfhFeatures{p}, std::invalid_argument);
}

TEST(FpfhFeatures, FlatAndCurvedSurfacesDiffer) {
  // A plane and a sphere sampled at 5 mm: the plane's pair angles are all ~0, the sphere's are not.
  Cloud cloud;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      pcl::PointXYZRGBA q;
      q.x = 0.005f * i, q.y = 0.005f * j, q.z = 1.0f;
      cloud.push_back(q);
    }
  const size_t plane_points = cloud.size();
  for (int i = 0; i < 2000; ++i) {
    const float t = std::acos(1 - 2 * (i + 0.5f) / 2000), phi = static_cast<float>(M_PI) * (1 + std::sqrt(5.0f)) * i;
    pcl::PointXYZRGBA q;
    q.x = 0.5f + 0.05f * std::sin(t) * std::cos(phi), q.y = 0.05f * std::sin(t) * std::sin(phi);
    q.z = 1.0f + 0.05f * std::cos(t);
    cloud.push_back(q);
  }
  pcl::Indices plane_centre, sphere;
  for (size_t i = 0; i < plane_points; ++i)
    if (std::abs(cloud[i].x) < 0.05f && std::abs(cloud[i].y) < 0.05f) plane_centre.push_back(static_cast<int>(i));
  for (size_t i = plane_points; i < cloud.size(); ++i) sphere.push_back(static_cast<int>(i));
  FpfhParameters every_point;
  every_point.feature_spacing = 0;
  const FpfhFeatures fpfh(every_point);
  const Eigen::MatrixXf a = fpfh.compute(cloud, plane_centre), b = fpfh.compute(cloud, sphere);
  EXPECT_EQ(b.rows(), static_cast<Eigen::Index>(sphere.size()));
  ASSERT_GT(a.rows(), 100);
  ASSERT_GT(b.rows(), 1000);
  const Eigen::RowVectorXf ma = a.colwise().mean(), mb = b.colwise().mean();
  // The plane's histograms are peaked (one bin per sub-histogram near 100), the sphere's are spread.
  EXPECT_GT(ma.segment(0, 11).maxCoeff(), 80.0f);
  EXPECT_LT(mb.segment(0, 11).maxCoeff(), 70.0f);
  EXPECT_GT((ma - mb).norm(), 30.0f);
}

TEST(Codebook, KMeansFindsWellSeparatedClusters) {
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0, 0.1f);
  const Eigen::Vector3f truth[] = {{0, 0, 0}, {5, 0, 0}, {0, 5, 5}};
  Eigen::MatrixXf x(300, 3);
  for (int i = 0; i < 300; ++i)
    for (int d = 0; d < 3; ++d) x(i, d) = truth[i % 3][d] + noise(rng);
  std::vector<double> inertia;
  const Codebook c = Codebook::learn(x, 3, 11, [&](int, double v) { inertia.push_back(v); });
  ASSERT_EQ(c.words(), 3);
  ASSERT_EQ(c.dimension(), 3);
  for (const auto& t : truth) {
    float best = 1e9f;
    for (int k = 0; k < 3; ++k) best = std::min(best, (c.centres().row(k).transpose() - t).norm());
    EXPECT_LT(best, 0.05f) << "no centre near " << t.transpose();
  }
  ASSERT_GE(inertia.size(), 2u);
  for (size_t i = 1; i < inertia.size(); ++i) EXPECT_LE(inertia[i], inertia[i - 1] * (1 + 1e-6));
  EXPECT_NEAR(inertia.back(), 300 * 3 * 0.01, 2.0);  // the noise variance is what remains
  // nearest() and assign() agree with brute force.
  const Eigen::VectorXi labels = c.assign(x);
  for (int i = 0; i < 300; ++i) {
    Eigen::Index brute;
    (c.centres().rowwise() - x.row(i)).rowwise().squaredNorm().minCoeff(&brute);
    EXPECT_EQ(c.nearest(x.row(i)), brute);
    EXPECT_EQ(labels[i], brute);
  }
}

TEST(Codebook, LearnRejectsTooFewOrBadRows) {
  EXPECT_THROW(Codebook::learn(Eigen::MatrixXf::Random(10, 33), 256), std::invalid_argument);
  EXPECT_THROW(Codebook::learn(Eigen::MatrixXf::Ones(300, 33), 4), std::invalid_argument);  // 1 distinct row
  Eigen::MatrixXf bad = Eigen::MatrixXf::Random(300, 33);
  bad(7, 3) = std::nanf("");
  EXPECT_THROW(Codebook::learn(bad, 4), std::invalid_argument);
  EXPECT_THROW(Codebook::learn(Eigen::MatrixXf::Random(300, 33), 0), std::invalid_argument);
}

TEST(Codebook, FpfhCodebookIsDeterministicAndRoundTrips) {
  REQUIRE_SCENES();
  const Eigen::MatrixXf features = all_features();
  std::printf("%ld FPFH rows from the mug and milk objects\n", static_cast<long>(features.rows()));
  ASSERT_GE(features.rows(), 256);
  const auto t0 = std::chrono::steady_clock::now();
  int iterations = 0;
  const Codebook a = Codebook::learn(features, 256, 42, [&](int i, double) { iterations = i; });
  const auto t1 = std::chrono::steady_clock::now();
  std::printf("256-word codebook in %d iterations, %.0f ms\n", iterations,
              std::chrono::duration<double, std::milli>(t1 - t0).count());
  const Codebook b = Codebook::learn(features, 256, 42);
  const Codebook other = Codebook::learn(features, 256, 43);
  EXPECT_EQ(a.centres(), b.centres());
  EXPECT_NE(a.centres(), other.centres());
  EXPECT_EQ(a.words(), 256);
  EXPECT_EQ(a.dimension(), kFpfhBins);

  const fs::path p = temp_path("codebook.txt");
  a.save(p.string());
  EXPECT_EQ(read_text(p).rfind("gpipm_codebook\nversion 1\nwords 256\ndimension 33\n", 0), 0u);
  const Codebook loaded = Codebook::load(p.string());
  EXPECT_EQ(loaded.centres(), a.centres()) << "save/load must be exact";
  fs::remove(p);
}

TEST(Codebook, CorruptFilesAreRejectedWithFileAndLine) {
  const fs::path good = temp_path("good_codebook.txt");
  write_text(good, kSmallCodebook);
  const Codebook c = Codebook::load(good.string());
  EXPECT_EQ(c.words(), 3);
  EXPECT_EQ(c.dimension(), 2);
  EXPECT_EQ(c.centres()(2, 1), 6.0f);
  fs::remove(good);

  expect_rejected(std::string("gpipm_codebok\n") + (kSmallCodebook + 15), "1", "not a codebook");
  expect_rejected("gpipm_codebook\nversion 2\nwords 3\ndimension 2\n1 2\n3 4\n5 6\n", "2", "version 2");
  expect_rejected("gpipm_codebook\nversion 1\nwords x\ndimension 2\n", "3", "words");
  expect_rejected("gpipm_codebook\nversion 1\nwords 3\ndimension 2\n1 2\n3 4\n", "7", "truncated");
  expect_rejected("gpipm_codebook\nversion 1\nwords 3\n", "4", "truncated");
  expect_rejected("gpipm_codebook\nversion 1\nwords 3\ndimension 2\n1 2\nnan 4\n5 6\n", "6", "finite");
  expect_rejected("gpipm_codebook\nversion 1\nwords 3\ndimension 2\n1 2\n3 4\n5 1e99\n", "7", "finite");
  expect_rejected("gpipm_codebook\nversion 1\nwords 3\ndimension 2\n1 2\n3\n5 6\n", "6", "1 values");
  expect_rejected("gpipm_codebook\nversion 1\nwords 3\ndimension 2\n1 2\n3 4 9\n5 6\n", "6", "more than 2");
  expect_rejected("gpipm_codebook\nversion 1\nwords 3\ndimension 2\n1 2\n3 four\n5 6\n", "6", "not a number");
  expect_rejected(std::string(kSmallCodebook) + "7 8\n", "8", "after the 3 rows");
  expect_rejected("", "1", "truncated");
  try {
    Codebook::load("/nonexistent/codebook.txt");
    FAIL();
  } catch (const CodebookError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/codebook.txt"), std::string::npos);
  }
  EXPECT_THROW(c.save("/nonexistent/dir/codebook.txt"), CodebookError);
}

TEST(BagOfWords, EncodingIsUnitNormDeterministicAndPoolsAsAsked) {
  const Eigen::MatrixXf centres = (Eigen::MatrixXf(4, 2) << 0, 0, 10, 0, 0, 10, 10, 10).finished();
  const Codebook c(centres);
  // Five points: three near word 0, one near word 1, one near word 3.
  const Eigen::MatrixXf f = (Eigen::MatrixXf(5, 2) << 0.1f, 0, 0, 0.2f, 0.3f, 0.1f, 9, 1, 9, 9).finished();
  const Eigen::VectorXf max_code = encode(c, f, Pooling::max);
  const Eigen::VectorXf sum_code = encode(c, f, Pooling::sum);
  const float s3 = 1 / std::sqrt(3.0f), s11 = 1 / std::sqrt(11.0f);
  EXPECT_TRUE(max_code.isApprox((Eigen::VectorXf(4) << s3, s3, 0, s3).finished()));
  EXPECT_TRUE(sum_code.isApprox((Eigen::VectorXf(4) << 3 * s11, s11, 0, s11).finished()));
  EXPECT_NEAR(max_code.norm(), 1.0f, 1e-6f);
  EXPECT_FALSE(is_empty_code(max_code));
  // No points: the zero vector, flagged, no NaN.
  const Eigen::VectorXf none = encode(c, Eigen::MatrixXf(0, 2));
  EXPECT_EQ(none.size(), 4);
  EXPECT_TRUE(none.allFinite());
  EXPECT_TRUE(is_empty_code(none));
  EXPECT_THROW(encode(c, Eigen::MatrixXf::Zero(3, 5)), std::invalid_argument);
  Eigen::MatrixXf nan_row = f;
  nan_row(2, 1) = std::nanf("");
  EXPECT_THROW(encode(c, nan_row), std::invalid_argument);
}

TEST(BagOfWords, MilkObjectsGetDifferentVectors) {
  REQUIRE_SCENES();
  const Codebook codebook = Codebook::learn(all_features(), 256, 7);
  const Scene& milk = scenes().at("milk");
  ASSERT_EQ(milk.features.size(), 3u);
  std::vector<Eigen::VectorXf> codes;
  for (const auto& f : milk.features) {
    codes.push_back(encode(codebook, f));
    EXPECT_NEAR(codes.back().norm(), 1.0f, 1e-5f);
    EXPECT_EQ(codes.back(), encode(codebook, f)) << "deterministic";
  }
  for (size_t i = 0; i < codes.size(); ++i)
    for (size_t j = i + 1; j < codes.size(); ++j) {
      const float cosine = codes[i].dot(codes[j]);
      std::printf("milk objects %zu and %zu: cosine %.3f (max pooling)\n", i, j, cosine);
      EXPECT_LT(cosine, 0.95f);
    }
  // Every other point of an object (a sparser view of the same surface) encodes nearly like all of them, and
  // more like its own object than like the others.
  for (size_t i = 0; i < milk.features.size(); ++i) {
    const Eigen::MatrixXf& f = milk.features[i];
    Eigen::MatrixXf sparse(f.rows() / 2, f.cols());
    for (Eigen::Index r = 0; r < sparse.rows(); ++r) sparse.row(r) = f.row(2 * r);
    const Eigen::VectorXf code = encode(codebook, sparse, Pooling::sum);
    const float own = code.dot(encode(codebook, f, Pooling::sum));
    EXPECT_GT(own, 0.9f);
    for (size_t j = 0; j < milk.features.size(); ++j)
      if (j != i) {
        EXPECT_GT(own, code.dot(encode(codebook, milk.features[j], Pooling::sum)) + 0.1f);
      }
  }
}

TEST(Timing, SegmentationAndDescriptionPerStage) {
  REQUIRE_SCENES();
  const Codebook codebook = Codebook::learn(all_features(), 256, 1);
  const FpfhFeatures fpfh(FpfhParameters{});
  const std::pair<const char*, SegmentationParameters> runs[] = {{"mug", SegmentationParameters{}},
                                                                 {"milk", milk_parameters()}};
  for (const auto& [name, parameters] : runs) {
    const Scene& scene = scenes().at(name);
    const TableSegmenter segmenter(parameters);
    std::map<std::string, std::vector<double>> stage_ms;
    std::vector<std::string> order;
    std::vector<double> totals;
    for (int run = 0; run < 5; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      const TableSegmentation r = segmenter.segment(*scene.cloud);
      const auto t1 = std::chrono::steady_clock::now();
      const std::vector<Eigen::MatrixXf> features = fpfh.compute(r);
      const auto t2 = std::chrono::steady_clock::now();
      for (const auto& f : features) encode(codebook, f);
      const auto t3 = std::chrono::steady_clock::now();
      for (const auto& s : r.stage_times) {
        if (run == 0) order.push_back(s.name);
        stage_ms[s.name].push_back(s.milliseconds);
      }
      const auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
      if (run == 0) order.insert(order.end(), {"segmentation total", "fpfh", "bag_of_words", "total"});
      stage_ms["segmentation total"].push_back(ms(t0, t1));
      stage_ms["fpfh"].push_back(ms(t1, t2));
      stage_ms["bag_of_words"].push_back(ms(t2, t3));
      stage_ms["total"].push_back(ms(t0, t3));
      totals.push_back(ms(t0, t3));
    }
    std::printf("\n%s scene, median of 5 runs (%zu objects):\n", name, scene.segmentation.objects.size());
    for (const auto& s : order) std::printf("  %-20s %8.2f ms\n", s.c_str(), median(stage_ms[s]));
    // Not a performance gate on a shared machine; only catches a pathological slowdown.
    EXPECT_LT(median(totals), 2000.0);
  }
}
