#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <set>

#include "test_paths.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/oriented_box.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/segmentation_score.hpp"
#include "gpipm_perception/synthetic_tabletop.hpp"
#include "gpipm_perception/table_segmenter.hpp"

using namespace gpipm::perception;
using namespace gpipm::perception::test;
namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZRGBA>;

namespace {


void print_objects(const std::string& scene, const TableSegmentation& r) {
  std::printf("%s: %s (%s)\n", scene.c_str(), to_string(r.status), r.message.c_str());
  for (size_t k = 0; k < r.objects.size(); ++k) {
    const auto& o = r.objects[k];
    std::printf("  object %zu: %zu points, centroid (%.3f %.3f %.3f) m, box %.1f x %.1f x %.1f cm, top %.1f cm above "
                "the table\n",
                k, o.indices.size(), o.centroid.x(), o.centroid.y(), o.centroid.z(), 100 * o.box.extents.x(),
                100 * o.box.extents.y(), 100 * o.box.extents.z(), 100 * o.height_above_table);
  }
}

// The Euclidean clusters with their convexity split (every cloud's path when surface_edges is off, and the
// unorganized clouds' always): these tests pin what it finds on the PCL scenes, whole objects with handles.
SegmentationParameters clusters() {
  SegmentationParameters p;
  p.surface_edges = false;
  return p;
}

// The milk scene's objects stand within about a metre; the chair and furniture behind are not on the work surface.
SegmentationParameters milk_parameters() {
  SegmentationParameters p = clusters();
  p.workspace_max.z() = 1.2f;
  p.cluster_tolerance = 0.025f;  // the bottle's handle is 2-2.5 cm from its body where the depth is missing
  return p;
}

// Every object's indices are valid, unique, disjoint from the other objects and from the table.
void expect_consistent(const Cloud& cloud, const TableSegmentation& r) {
  std::set<pcl::index_t> seen(r.table_indices.begin(), r.table_indices.end());
  EXPECT_EQ(seen.size(), r.table_indices.size());
  for (const auto& o : r.objects) {
    for (const auto i : o.indices) {
      ASSERT_GE(i, 0);
      ASSERT_LT(static_cast<size_t>(i), cloud.size());
      ASSERT_TRUE(std::isfinite(cloud[i].z));
      ASSERT_TRUE(seen.insert(i).second) << "point " << i << " is in two places";
    }
    for (const auto v : o.voxel_indices) ASSERT_LT(static_cast<size_t>(v), r.downsampled->size());
  }
  for (size_t k = 1; k < r.objects.size(); ++k)
    EXPECT_LE(r.objects[k - 1].centroid.norm(), r.objects[k].centroid.norm()) << "objects not nearest first";
}

}  // namespace

TEST(OrientedBox, RecoversARotatedBoxOnATiltedTable) {
  // A 20 x 8 x 12 cm box standing on a table tilted 30 degrees, turned 25 degrees about the table normal,
  // sampled on its five visible faces.
  const Eigen::Matrix3f tilt = Eigen::AngleAxisf(0.52f, Eigen::Vector3f::UnitX()).toRotationMatrix();
  const Eigen::Matrix3f turn = Eigen::AngleAxisf(0.44f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const Eigen::Vector3f origin(0.1f, -0.2f, 1.0f);
  const Eigen::Vector3f half(0.10f, 0.04f, 0.06f);
  Cloud cloud;
  pcl::Indices all;
  for (float a = -1; a <= 1.0001f; a += 0.05f)
    for (float b = -1; b <= 1.0001f; b += 0.05f)
      for (const Eigen::Vector3f& local : {Eigen::Vector3f(a, b, 1), Eigen::Vector3f(a, 1, b), Eigen::Vector3f(a, -1, b),
                                          Eigen::Vector3f(1, a, b), Eigen::Vector3f(-1, a, b)}) {
        const Eigen::Vector3f in_table = turn * local.cwiseProduct(half) + Eigen::Vector3f(0, 0, half.z());
        pcl::PointXYZRGBA q;
        q.getVector3fMap() = origin + tilt * in_table;
        all.push_back(static_cast<int>(cloud.size()));
        cloud.push_back(q);
      }
  const Eigen::Vector3f n = tilt * Eigen::Vector3f::UnitZ();
  const Eigen::Vector4f plane(n.x(), n.y(), n.z(), -n.dot(origin));
  const OrientedBox box = fit_oriented_box(cloud, all, plane);
  EXPECT_NEAR(box.extents.x(), 0.20f, 1e-3f);
  EXPECT_NEAR(box.extents.y(), 0.08f, 1e-3f);
  EXPECT_NEAR(box.extents.z(), 0.12f, 1e-3f);
  EXPECT_LT((box.centre - (origin + tilt * Eigen::Vector3f(0, 0, half.z()))).norm(), 1e-3f);
  EXPECT_NEAR(box.rotation.col(2).dot(n), 1.0f, 1e-5f);
  EXPECT_NEAR(std::abs(box.rotation.col(0).dot(tilt * turn * Eigen::Vector3f::UnitX())), 1.0f, 1e-4f);
  EXPECT_NEAR(box.rotation.determinant(), 1.0f, 1e-4f);
  EXPECT_EQ(fit_oriented_box(cloud, {}, plane).extents, Eigen::Vector3f::Zero());
}

TEST(TableSegmenter, MugSceneHasExactlyTheMug) {
  const fs::path p = data_file("scenes/pcl/table_scene_mug_stereo_textured.pcd");
  if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
  const auto cloud = to_pcl(load_pcd(p.string()));
  const TableSegmentation r = TableSegmenter(clusters()).segment(*cloud);
  print_objects("mug", r);
  ASSERT_EQ(r.status, SegmentationStatus::ok) << r.message;
  ASSERT_EQ(r.objects.size(), 1u);
  const SegmentedObject& mug = r.objects[0];
  // A mug with its handle: about 12 x 9 cm over the table, 10-11 cm tall (measured, printed above).
  EXPECT_NEAR(mug.box.extents.x(), 0.12, 0.02);
  EXPECT_NEAR(mug.box.extents.y(), 0.09, 0.02);
  EXPECT_NEAR(mug.height_above_table, 0.11, 0.015);
  EXPECT_GT(mug.indices.size(), 10000u);
  EXPECT_GT(r.table_indices.size(), 50000u);
  EXPECT_GE(r.hull.size(), 3u);
  EXPECT_GT(r.plane[3], 0) << "normal must point to the sensor";
  // The mug's centroid is above the table, on the sensor's side.
  EXPECT_GT(mug.centroid.dot(r.plane.head<3>()) + r.plane[3], 0.02);
  // The box axes are orthonormal with the third along the table normal.
  EXPECT_TRUE((mug.box.rotation.transpose() * mug.box.rotation).isIdentity(1e-4f));
  EXPECT_NEAR(mug.box.rotation.col(2).dot(r.plane.head<3>()), 1.0, 1e-4);
  expect_consistent(*cloud, r);
  const std::vector<std::string> stages = {"nan_removal", "workspace_crop", "voxel_grid", "plane_ransac",
                                           "table_points", "convex_hull", "polygonal_prism", "clustering",
                                           "full_resolution", "convexity_split", "object_boxes"};
  ASSERT_EQ(r.stage_times.size(), stages.size());
  for (size_t i = 0; i < stages.size(); ++i) {
    EXPECT_EQ(r.stage_times[i].name, stages[i]);
    EXPECT_GE(r.stage_times[i].milliseconds, 0);
  }
}

TEST(TableSegmenter, MugSceneWithoutVoxelGridFindsTheSameMug) {
  const fs::path p = data_file("scenes/pcl/table_scene_mug_stereo_textured.pcd");
  if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
  const auto cloud = to_pcl(load_pcd(p.string()));
  const TableSegmentation coarse = TableSegmenter(clusters()).segment(*cloud);
  SegmentationParameters fine = clusters();
  fine.voxel_size = 0;
  const TableSegmentation full = TableSegmenter(fine).segment(*cloud);
  ASSERT_EQ(full.objects.size(), 1u);
  ASSERT_EQ(coarse.objects.size(), 1u);
  // The voxel clusters mapped back cover nearly the same input points as clustering every point.
  std::set<pcl::index_t> a(coarse.objects[0].indices.begin(), coarse.objects[0].indices.end());
  size_t common = 0;
  for (const auto i : full.objects[0].indices) common += a.count(i);
  const double iou = static_cast<double>(common) / static_cast<double>(a.size() + full.objects[0].indices.size() - common);
  std::printf("mug with and without the voxel grid: %zu vs %zu points, IoU %.3f\n", a.size(),
              full.objects[0].indices.size(), iou);
  EXPECT_GT(iou, 0.95);
}

TEST(TableSegmenter, MilkSceneHasTheThreeObjectsWithDepth) {
  const fs::path p = data_file("scenes/pcl/milk_cartoon_all_small_clorox.pcd");
  if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
  const auto cloud = to_pcl(load_pcd(p.string()));
  const TableSegmentation r = TableSegmenter(milk_parameters()).segment(*cloud);
  print_objects("milk", r);
  ASSERT_EQ(r.status, SegmentationStatus::ok) << r.message;
  // The picture shows four objects: the detergent bottle, the milk carton, the bleach bottle, and a fourth bottle
  // cut by the bottom edge that is too near the sensor to have depth. The three with depth are found.
  ASSERT_EQ(r.objects.size(), 3u);
  expect_consistent(*cloud, r);
  // Sorted by distance: detergent (left, ~21 cm tall), bleach (right, ~26 cm), milk carton (middle, ~25 cm).
  std::vector<float> heights, xs;
  for (const auto& o : r.objects) {
    heights.push_back(o.height_above_table);
    xs.push_back(o.centroid.x());
    EXPECT_GT(o.indices.size(), 8000u);
    EXPECT_GT(o.box.extents.x(), 0.09f);
    EXPECT_LT(o.box.extents.x(), 0.16f);
    EXPECT_GT(o.height_above_table, 0.18f);
    EXPECT_LT(o.height_above_table, 0.30f);
  }
  EXPECT_LT(xs[0], -0.15f);  // detergent on the left
  EXPECT_GT(xs[1], 0.1f);    // bleach on the right
  EXPECT_NEAR(xs[2], -0.05f, 0.05f);  // milk in the middle, farthest
}

TEST(TableSegmenter, MilkSceneWithDefaultsAlsoSeesWhatIsBehind) {
  // Documents what the workspace box is for: with the default 2 m deep box the chair's wheels and the furniture at
  // the carpet's far end come out too, and at 2 cm tolerance the bleach bottle's handle is split off.
  const fs::path p = data_file("scenes/pcl/milk_cartoon_all_small_clorox.pcd");
  if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
  const auto cloud = to_pcl(load_pcd(p.string()));
  const TableSegmentation r = TableSegmenter(clusters()).segment(*cloud);
  print_objects("milk (default parameters)", r);
  size_t near = 0;
  for (const auto& o : r.objects) near += o.centroid.z() < 1.2f;
  EXPECT_GT(r.objects.size(), near);
  EXPECT_GE(near, 3u);
}

// The measure of segmentation_score.hpp over mOSD scenes (all of them unless `only` names some); prints a line per
// scene and the totals. With `box_floor`, every object of 500 points or more in the box scenes learn0, test0, test5,
// learn17 and test16 must be matched at IoU >= 0.7.
SegmentationScore score_mosd(const SegmentationParameters& parameters, const char* title,
                             const std::set<std::string>& only = {}, bool box_floor = false) {
  const fs::path dir = data_file("scenes/mosd");
  const TableSegmenter segmenter(parameters);
  SegmentationScore all;
  std::printf("\n%s\n%-8s %3s %5s %5s %7s %5s %5s\n", title, "scene", "GT", "segs", "found", "meanIoU", "under", "over");
  std::vector<fs::path> scenes;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".pcd" && (only.empty() || only.count(e.path().stem().string()))) scenes.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  for (const auto& p : scenes) {
    const std::string name = p.stem().string();
    const sensor_msgs::msg::PointCloud2 m = load_pcd(p.string());
    const auto cloud = to_pcl(m);
    const TableSegmentation r = segmenter.segment(*cloud);
    EXPECT_NE(r.status, SegmentationStatus::no_plane) << name << ": " << r.message;
    expect_consistent(*cloud, r);
    std::vector<pcl::Indices> segments;
    for (const auto& o : r.objects) segments.push_back(o.indices);
    const SegmentationScore s = score_segmentation(ground_truth_labels(m, name), segments);
    std::printf("%-8s %3zu %5zu %5zu %7.3f %5zu %5zu\n", name.c_str(), s.objects, s.segments, s.found, s.mean_iou(),
                s.under_segmented, s.over_segmented);
    static const std::set<std::string> box_scenes = {"learn0", "test0", "test5", "learn17", "test16"};
    const bool box_scene = box_scenes.count(name) > 0;
    if (box_floor && box_scene)
      for (const auto& match : s.matches)
        if (match.points >= 500) {
          EXPECT_GE(match.best_iou, 0.7) << name << ": object " << match.label;
        }
    all += s;
  }
  std::printf("overall: %zu objects, %zu segments, recall %.3f, precision %.3f, mean IoU %.3f, %zu under-, %zu "
              "over-segmented\n\n",
              all.objects, all.segments, all.recall(), all.precision(), all.mean_iou(), all.under_segmented,
              all.over_segmented);
  return all;
}

TEST(SegmentationScore, FollowsTheMeasure) {
  // 100 points: 0-9 no depth, 10-19 table, 20-49 object 20, 50-69 object 30, 70-74 label 40 (too few points to be
  // an object), 75-99 object 50.
  std::vector<uint32_t> labels(100, 0);
  for (int i = 10; i < 20; ++i) labels[i] = 1;
  for (int i = 20; i < 50; ++i) labels[i] = 20;
  for (int i = 50; i < 70; ++i) labels[i] = 30;
  for (int i = 70; i < 75; ++i) labels[i] = 40;
  for (int i = 75; i < 100; ++i) labels[i] = 50;
  ScoreRules rules;
  rules.min_object_points = 10;
  const auto range = [](int from, int to) {
    pcl::Indices out;
    for (int i = from; i < to; ++i) out.push_back(i);
    return out;
  };
  // Object 20 found exactly; one segment over 30 and most of 50 (under-segments both); a table-only segment.
  const SegmentationScore s = score_segmentation(labels, {range(20, 50), range(50, 95), range(10, 20)}, rules);
  EXPECT_EQ(s.objects, 3u);
  EXPECT_EQ(s.segments, 3u);
  EXPECT_EQ(s.found, 1u);  // only 20: the wide segment has IoU 20/45 with 30 and 20/50 with 50
  EXPECT_EQ(s.under_segmented, 1u);
  EXPECT_EQ(s.over_segmented, 0u);
  EXPECT_NEAR(s.matches[0].best_iou, 1.0, 1e-12);
  EXPECT_NEAR(s.matches[1].best_iou, 20.0 / 45.0, 1e-12);
  EXPECT_NEAR(s.matches[2].best_iou, 20.0 / 50.0, 1e-12);
  // Object 20 in two halves: each has IoU 15/30 = 0.5 (found, once), each covers more than 10 %: over-segmented.
  const SegmentationScore split = score_segmentation(labels, {range(20, 35), range(35, 50)}, rules);
  EXPECT_EQ(split.over_segmented, 1u);
  EXPECT_EQ(split.found, 1u);
  EXPECT_THROW(score_segmentation(labels, {range(20, 30), range(25, 40)}, rules), std::invalid_argument);
  EXPECT_THROW(score_segmentation(labels, {range(90, 101)}, rules), std::invalid_argument);
}

TEST(TableSegmenter, MosdScenesAgainstGroundTruth) {
  if (!fs::exists(data_file("scenes/mosd/test0.pcd")))
    GTEST_SKIP() << "GPIPM_DATA not available (" << data_file("scenes/mosd") << " missing)";
  // The default: image-space surface edges. Measured 0.933 / 0.944 / 0.899 on the 51 scenes; the floors are the
  // clutter issue's targets.
  const SegmentationScore edges = score_mosd(SegmentationParameters{}, "mOSD, image-space surface edges (default):");
  ASSERT_EQ(edges.objects, 164u) << "scene files missing";
  EXPECT_GE(edges.recall(), 0.9);
  EXPECT_GE(edges.precision(), 0.9);
  EXPECT_GE(edges.mean_iou(), 0.87);

  // The ten simple scenes of before: measured 30 of 31 found (0.97), one extra segment (a tin's lid).
  const std::set<std::string> simple = {"learn0", "test0",  "test5",  "learn17", "test16",
                                        "learn25", "test24", "learn33", "test31",  "test36"};
  const SegmentationScore few = score_mosd(SegmentationParameters{}, "mOSD, the ten simple scenes:", simple);
  EXPECT_GE(few.recall(), 0.94);
  EXPECT_GE(few.precision(), 0.94);

  // Clusters split by LCCP: measured 0.872 / 1.000 / 0.850; every box of the simple box scenes at IoU >= 0.7.
  const SegmentationScore split = score_mosd(clusters(), "mOSD, clusters split by LCCP:", {}, true);
  EXPECT_GE(split.recall(), 0.85);
  EXPECT_GE(split.precision(), 0.97);

  SegmentationParameters plain = clusters();
  plain.convexity_split = false;
  const SegmentationScore euclidean = score_mosd(plain, "mOSD, Euclidean clusters only:");
  // Touching and stacked objects merge in plain clusters: what the split and the edges are for.
  EXPECT_LT(euclidean.recall(), split.recall());
  EXPECT_GT(euclidean.under_segmented, split.under_segmented);
  EXPECT_GT(edges.recall(), split.recall());
  EXPECT_LT(edges.under_segmented, split.under_segmented);
}

TEST(TableSegmenter, SurfaceEdgesKeepTheMugSceneOnTheMug) {
  // The image-space path splits the mug into body, inside and handle (parts mOSD labels apart), but every part lies
  // on the mug the cluster path finds, and together they cover it.
  const fs::path p = data_file("scenes/pcl/table_scene_mug_stereo_textured.pcd");
  if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
  const auto cloud = to_pcl(load_pcd(p.string()));
  const TableSegmentation whole = TableSegmenter(clusters()).segment(*cloud);
  ASSERT_EQ(whole.objects.size(), 1u);
  const TableSegmentation parts = TableSegmenter(SegmentationParameters{}).segment(*cloud);
  ASSERT_EQ(parts.status, SegmentationStatus::ok) << parts.message;
  expect_consistent(*cloud, parts);
  ASSERT_GE(parts.objects.size(), 1u);
  std::set<pcl::index_t> mug(whole.objects[0].indices.begin(), whole.objects[0].indices.end());
  size_t total = 0, on_mug = 0;
  for (const auto& o : parts.objects) {
    EXPECT_FALSE(o.voxel_indices.empty());
    for (const auto i : o.indices) on_mug += mug.count(i), ++total;
  }
  EXPECT_GT(static_cast<double>(on_mug), 0.95 * static_cast<double>(total));
  EXPECT_GT(static_cast<double>(on_mug), 0.85 * static_cast<double>(mug.size()));
  EXPECT_EQ(parts.stage_times[6].name, "above_table");
  // Without the voxel grid the voxel indices are positions in the workspace copy: the same points.
  SegmentationParameters full;
  full.voxel_size = 0;
  const TableSegmentation fine = TableSegmenter(full).segment(*cloud);
  expect_consistent(*cloud, fine);
  for (const auto& o : fine.objects) {
    ASSERT_EQ(o.voxel_indices.size(), o.indices.size());
    for (size_t k = 0; k < o.indices.size(); k += 97)
      EXPECT_EQ((*fine.downsampled)[o.voxel_indices[k]].getVector3fMap(), (*cloud)[o.indices[k]].getVector3fMap());
  }
}

TEST(TableSegmenter, SyntheticTabletopGivesItsObjects) {
  const auto cloud = to_pcl(make_synthetic_tabletop());
  const TableSegmentation r = TableSegmenter(SegmentationParameters{}).segment(*cloud);
  ASSERT_EQ(r.status, SegmentationStatus::ok) << r.message;
  EXPECT_EQ(r.objects.size(), 4u);
  expect_consistent(*cloud, r);
}

TEST(TableSegmenter, WorkspaceFrameAndExpectedNormalAreHonoured) {
  // The synthetic camera sits at (0, -0.8, 0.9) in the table frame looking at (0, 0.1, 0); z up from the table.
  const Eigen::Vector3f eye(0, -0.8f, 0.9f), target(0, 0.1f, 0);
  const Eigen::Vector3f forward = (target - eye).normalized();
  const Eigen::Vector3f right = forward.cross(Eigen::Vector3f::UnitZ()).normalized();
  const Eigen::Vector3f down = forward.cross(right);
  Eigen::Isometry3f camera_to_table = Eigen::Isometry3f::Identity();
  camera_to_table.linear() << right, down, forward;
  camera_to_table.translation() = eye;
  SegmentationParameters p;
  p.camera_to_workspace = camera_to_table;
  p.workspace_min = Eigen::Vector3f(-0.7f, -0.5f, -0.05f);
  p.workspace_max = Eigen::Vector3f(0.7f, 0.6f, 0.5f);
  p.expected_plane_normal = Eigen::Vector3f::UnitZ();
  const auto cloud = to_pcl(make_synthetic_tabletop());
  const TableSegmentation r = TableSegmenter(p).segment(*cloud);
  ASSERT_EQ(r.status, SegmentationStatus::ok) << r.message;
  EXPECT_EQ(r.objects.size(), 4u);
  // The plane found is the table: its normal is the table frame's z axis seen from the camera.
  const Eigen::Vector3f up_in_camera = camera_to_table.linear().transpose() * Eigen::Vector3f::UnitZ();
  EXPECT_GT(r.plane.head<3>().dot(up_in_camera), 0.999f);
  // A box that holds only the half x < 0 of the table keeps only the objects there.
  p.workspace_max.x() = 0;
  const TableSegmentation left = TableSegmenter(p).segment(*cloud);
  for (const auto& o : left.objects) EXPECT_LT((camera_to_table * o.centroid).x(), 0.02f);
  EXPECT_LT(left.objects.size(), r.objects.size());
  // Demanding a vertical plane: there is none big enough.
  p.workspace_max.x() = 0.7f;
  p.expected_plane_normal = Eigen::Vector3f::UnitX();
  EXPECT_EQ(TableSegmenter(p).segment(*cloud).status, SegmentationStatus::no_plane);
}

TEST(TableSegmenter, EmptyAndAllNanCloudsAreEmptyInput) {
  const TableSegmenter segmenter(SegmentationParameters{});
  Cloud empty;
  const TableSegmentation a = segmenter.segment(empty);
  EXPECT_EQ(a.status, SegmentationStatus::empty_input);
  EXPECT_TRUE(a.objects.empty());
  EXPECT_FALSE(a.message.empty());

  Cloud nan(640, 480);
  for (auto& q : nan.points) q.x = q.y = q.z = std::numeric_limits<float>::quiet_NaN();
  const TableSegmentation b = segmenter.segment(nan);
  EXPECT_EQ(b.status, SegmentationStatus::empty_input);
  EXPECT_NE(b.message.find("NaN"), std::string::npos) << b.message;
  EXPECT_FALSE(b.stage_times.empty());
}

TEST(TableSegmenter, PlaneWithoutObjectsIsNoObjects) {
  SyntheticTabletopOptions o;
  o.objects = 0;
  const auto cloud = to_pcl(make_synthetic_tabletop(o));
  const TableSegmentation r = TableSegmenter(SegmentationParameters{}).segment(*cloud);
  EXPECT_EQ(r.status, SegmentationStatus::no_objects) << r.message;
  EXPECT_TRUE(r.has_plane());
  EXPECT_GT(r.table_indices.size(), 50000u);
  EXPECT_TRUE(r.objects.empty());
}

TEST(TableSegmenter, RandomBlobHasNoPlane) {
  Cloud blob;
  std::mt19937 rng(3);
  std::normal_distribution<float> g(0, 0.1f);
  for (int i = 0; i < 20000; ++i) {
    pcl::PointXYZRGBA q;
    q.x = g(rng), q.y = g(rng), q.z = 1.0f + g(rng);
    blob.push_back(q);
  }
  const TableSegmentation r = TableSegmenter(SegmentationParameters{}).segment(blob);
  EXPECT_EQ(r.status, SegmentationStatus::no_plane) << r.message;
  EXPECT_FALSE(r.has_plane());
}

TEST(TableSegmenter, NothingInTheWorkspace) {
  SegmentationParameters p;
  p.workspace_min.z() = 5;
  p.workspace_max.z() = 6;
  const auto cloud = to_pcl(make_synthetic_tabletop());
  const TableSegmentation r = TableSegmenter(p).segment(*cloud);
  EXPECT_EQ(r.status, SegmentationStatus::no_points_in_workspace);
  EXPECT_NE(r.message.find("workspace"), std::string::npos);
}

TEST(TableSegmenter, TinyCloudsDoNotCrash) {
  const TableSegmenter segmenter(SegmentationParameters{});
  for (int n = 1; n <= 5; ++n) {
    Cloud c;
    for (int i = 0; i < n; ++i) {
      pcl::PointXYZRGBA q;
      q.x = 0.01f * i, q.y = 0, q.z = 1;
      c.push_back(q);
    }
    const TableSegmentation r = segmenter.segment(c);
    EXPECT_NE(r.status, SegmentationStatus::ok) << n << " points";
  }
}

TEST(TableSegmenter, InconsistentCloudIsACloudError) {
  Cloud c(10, 10);
  c.width = 11;  // 100 points claimed as 11 x 10
  EXPECT_THROW(TableSegmenter(SegmentationParameters{}).segment(c), CloudError);
}

TEST(TableSegmenter, ParametersOutOfRangeAreNamed) {
  const auto expect_named = [](SegmentationParameters p, const std::string& name, const std::string& value) {
    try {
      TableSegmenter s(p);
      FAIL() << "no error for " << name;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(value), std::string::npos) << e.what();
    }
  };
  SegmentationParameters p;
  p.voxel_size = -1;
  expect_named(p, "voxel_size", "-1");
  p = {};
  p.plane_distance = 0;
  expect_named(p, "plane_distance", "0");
  p = {};
  p.workspace_min.x() = 2;
  expect_named(p, "workspace_min", "2");
  p = {};
  p.plane_max_iterations = 0;
  expect_named(p, "plane_max_iterations", "0");
  p = {};
  p.max_object_height = 0.001f;
  expect_named(p, "max_object_height", "0.001");
  p = {};
  p.cluster_tolerance = std::nanf("");
  expect_named(p, "cluster_tolerance", "nan");
  p = {};
  p.min_cluster_points = 10;
  p.max_cluster_points = 5;
  expect_named(p, "max_cluster_points", "5");
  p = {};
  p.expected_plane_normal = Eigen::Vector3f::Zero();
  expect_named(p, "expected_plane_normal", "0");
  p = {};
  p.max_plane_angle = 2;
  expect_named(p, "max_plane_angle", "2");
  p = {};
  p.min_plane_fraction = 1.5f;
  expect_named(p, "min_plane_fraction", "1.5");
  p = {};
  p.supervoxel_seed_resolution = 0.001f;
  expect_named(p, "supervoxel_seed_resolution", "0.001");
  p = {};
  p.min_segment_fraction = -0.5f;
  expect_named(p, "min_segment_fraction", "-0.5");
  p.convexity_split = false;  // the split's parameters do not matter then
  EXPECT_NO_THROW(TableSegmenter{p});
}
