// The perception chain across processes: a container with PcdPublisher (a real scene), TableSegmenter and
// ObjectDescriber started by `gpipm launch`, this process receiving the objects and descriptors over DDS.
// The codebook is learned first with `gpipm segment --learn-codebook`, as a user would.
#include <gtest/gtest.h>

#include <algorithm>
#include <signal.h>
#include <unistd.h>

#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/object_descriptors.hpp>
#include <gpipm_interfaces/msg/segmented_objects.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "process_helpers.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;
namespace msg = gpipm_interfaces::msg;
namespace fs = std::filesystem;

namespace {

fs::path scene(const std::string& name) {
  const char* d = std::getenv("GPIPM_DATA");
  return fs::path(d && *d ? d : "../shared/data") / "scenes/pcl" / name;
}

class PerceptionSystem : public ::testing::Test {
 protected:
  void SetUp() override {
    mug_ = scene("table_scene_mug_stereo_textured.pcd");
    if (!fs::exists(mug_)) GTEST_SKIP() << "GPIPM_DATA not available (" << mug_ << " missing)";
    dir_ = fs::temp_directory_path() / ("gpipm_perception_system_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  CommandResult gpipm_cmd(std::vector<std::string> args, std::chrono::milliseconds timeout = 120s) {
    args.insert(args.begin(), gpipm_exe());
    return run_command(args, timeout);
  }
  fs::path mug_, dir_;
};

TEST_F(PerceptionSystem, SegmentCommandWritesPictureAndLabels) {
  const auto r = gpipm_cmd({"segment", mug_.string(), "--params", workspace_file("config/perception.params.yaml"), "-o",
                            dir_.string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The mug, in the parts the image-space segmentation gives it (body, inside, handle), and nothing else.
  EXPECT_TRUE(contains(r.output, "object 1 (label 2)")) << r.output;
  EXPECT_FALSE(contains(r.output, "object 6 (label 7)")) << r.output;
  EXPECT_TRUE(contains(r.output, "stages (ms)")) << r.output;
  EXPECT_GT(fs::file_size(dir_ / "table_scene_mug_stereo_textured_segmentation.png"), 1000u);
  EXPECT_GT(fs::file_size(dir_ / "table_scene_mug_stereo_textured_labels.pcd"), 1000u);

  const auto bad = gpipm_cmd({"segment", (dir_ / "missing.pcd").string()});
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_TRUE(contains(bad.output, "missing.pcd")) << bad.output;
  std::ofstream(dir_ / "typo.params.yaml") << "/table_segmenter:\n  ros__parameters:\n    voxel_sise: 0.01\n";
  const auto typo = gpipm_cmd({"segment", mug_.string(), "--params", (dir_ / "typo.params.yaml").string()});
  EXPECT_EQ(typo.exit_code, 1);
  EXPECT_TRUE(contains(typo.output, "voxel_sise")) << typo.output;
  EXPECT_TRUE(contains(typo.output, "voxel_size")) << typo.output;  // did you mean
}

TEST_F(PerceptionSystem, ComponentsSegmentAndDescribeAPublishedScene) {
  const fs::path codebook = dir_ / "codebook.txt";
  auto r = gpipm_cmd({"segment", "--learn-codebook", codebook.string(), "--words", "64", "--params",
                      workspace_file("config/perception.params.yaml"), mug_.string(),
                      scene("milk_cartoon_all_small_clorox.pcd").string()});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(codebook));

  Background launch({gpipm_exe(), "launch", data_file("perception.launch.yaml"), "scene:=" + mug_.string(),
                     "codebook:=" + codebook.string(), "params:=" + workspace_file("config/perception.params.yaml")},
                    "launch");
  NodeOptions o;
  o.publish_logs = false;
  Node n("perception_test_peer", "/", o);
  SingleThreadedExecutor ex;
  ex.add_node(n);
  std::vector<msg::SegmentedObjects> objects;
  std::vector<msg::ObjectDescriptors> descriptors;
  auto s1 = n.create_subscription<msg::SegmentedObjects>("/perception/objects", QoS::reliable(5),
                                                         [&](const msg::SegmentedObjects& m) { objects.push_back(m); });
  auto s2 = n.create_subscription<msg::ObjectDescriptors>(
      "/perception/descriptors", QoS::reliable(5), [&](const msg::ObjectDescriptors& m) { descriptors.push_back(m); });
  ASSERT_TRUE(ex.spin_until([&] { return !descriptors.empty() && !objects.empty(); }, 60s)) << launch.output();

  const msg::SegmentedObjects& seg = objects.front();
  // The one mug, in at most a body, its inside (two pieces) and its handle: the parts mOSD's ground truth labels apart.
  ASSERT_GE(seg.objects.size(), 1u);
  ASSERT_LE(seg.objects.size(), 4u) << "the mug scene has one object, in parts";
  const auto largest = std::max_element(seg.objects.begin(), seg.objects.end(), [](const auto& a, const auto& b) {
    return a.indices.size() < b.indices.size();
  });
  const msg::SegmentedObject& mug = *largest;
  EXPECT_GT(mug.indices.size(), 1000u);
  EXPECT_EQ(mug.points.width * mug.points.height, mug.indices.size());
  // A mug's body: 8-15 cm tall, less than 20 cm across; every part within a mug's reach of it.
  EXPECT_GT(mug.bbox.size.z, 0.06);
  EXPECT_LT(mug.bbox.size.z, 0.15);
  EXPECT_LT(mug.bbox.size.x, 0.2);
  for (const auto& part : seg.objects)
    EXPECT_LT(std::hypot(part.centroid.x - mug.centroid.x, part.centroid.y - mug.centroid.y,
                         part.centroid.z - mug.centroid.z),
              0.12);
  EXPECT_NEAR(std::hypot(seg.table_plane.a, seg.table_plane.b, seg.table_plane.c), 1.0, 1e-6);
  EXPECT_GE(seg.table_hull.size(), 3u);

  const msg::ObjectDescriptors& d = descriptors.front();
  ASSERT_EQ(d.descriptors.size(), seg.objects.size());
  EXPECT_EQ(d.descriptors[0].object_id, seg.objects[0].id);
  ASSERT_EQ(d.descriptors[0].values.size(), 64u);
  double norm = 0;
  for (float v : d.descriptors[0].values) norm += double(v) * v;
  EXPECT_NEAR(norm, 1.0, 1e-5);
  // Every stage reports its time, the segmenter's passed on by the describer.
  std::vector<std::string> stages;
  for (const auto& t : d.timings) {
    stages.push_back(t.stage);
    EXPECT_GE(t.milliseconds, 0.0) << t.stage;
  }
  for (const char* s : {"convert_input", "plane_ransac", "surface_edges", "segmenter_total", "fpfh", "encode", "describer_total"})
    EXPECT_NE(std::find(stages.begin(), stages.end(), s), stages.end()) << s << " missing";

  EXPECT_EQ(launch.stop(SIGINT, 15s), 0) << launch.output();
}

}  // namespace
