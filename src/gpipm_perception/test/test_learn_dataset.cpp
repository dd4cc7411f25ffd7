// `gpipm learn dataset` as a user runs it, a real process on real mOSD scenes (GPIPM_DATA, default ../shared/data
// beside the workspace): rows per segmented object with the codebook's width and the capture groups, labels from a
// YAML by number and by position, a recording that gives the same rows as its PCD, a person labelling on stdin,
// and bad inputs that are errors naming the file (or, with --skip-bad, reported and passed over).
#include <gpipm/testing/command_run.hpp>
#include <gtest/gtest.h>

#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_writer.hpp"
#include "gpipm_bag/recorded_message.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/perception_parameters.hpp"
#include "gpipm_perception/table_segmenter.hpp"

namespace fs = std::filesystem;
using gpipm::testing::CommandRun;
using gpipm::testing::contains;

namespace {

std::string data_dir() {
  const char* d = std::getenv("GPIPM_DATA");
  return d && *d ? d : GPIPM_PERCEPTION_DEFAULT_DATA;
}
std::string scene(const std::string& name) { return data_dir() + "/scenes/mosd/" + name + ".pcd"; }

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> column(std::size_t from_end) const {
    std::vector<std::string> out;
    for (const auto& r : rows) out.push_back(r[r.size() - 1 - from_end]);
    return out;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

Csv read_csv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (std::getline(in, line)) csv.header = split(line);
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

// The objects the TableSegmenter finds with the built-in parameters (what the command uses without --params).
gpipm::perception::TableSegmentation segment(const std::string& pcd) {
  using namespace gpipm::perception;
  const TableSegmenter segmenter(parameters_from_file("", "/table_segmenter", declare_table_segmenter_parameters));
  return segmenter.segment(*load_pcd_as_pcl(pcd));
}

class LearnDataset : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(scene("learn0")) || !fs::exists(scene("learn1")))
      GTEST_SKIP() << "the mOSD scenes are not in " << data_dir() << "/scenes/mosd (set GPIPM_DATA)";
    // A small codebook of random FPFH-like words: the rows' width is what is checked, not what they mean.
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 100.0f);
    Eigen::MatrixXf features(200, gpipm::perception::kFpfhBins);
    for (Eigen::Index i = 0; i < features.size(); ++i) features.data()[i] = u(rng);
    gpipm::perception::Codebook::learn(features, kWords, 1).save(path("codebook.txt"));
  }
  std::string path(const std::string& name) const { return dir_.path(name); }
  CommandRun dataset(const std::string& args, const std::string& stdin_text = "") {
    const std::string feed = stdin_text.empty() ? "" : "printf '" + stdin_text + "' | ";
    return gpipm::testing::run_command_line(feed + GPIPM_LEARN_DATASET_EXE + std::string(" ") + args +
                                            " --codebook " + path("codebook.txt"));
  }
  // A recording of `pcd`'s cloud, `messages` times on /camera/points, as gpipm's recorder lays it out.
  void write_recording(const std::string& pcd, const std::string& out, int messages) {
    gpipm::bag::McapWriter writer(out, {gpipm::bag::Compression::zstd, 1, 4 << 20, "ros2", "test"});
    const auto schema = writer.add_schema("sensor_msgs/msg/PointCloud2", "ros2msg", std::string());
    const auto channel = writer.add_channel(schema, "/camera/points", "cdr");
    const auto bytes = gpipm::bag::encode_recorded(gpipm::perception::load_pcd(pcd));
    for (int k = 0; k < messages; ++k) writer.write_message(channel, k, 1000 + k, 1000 + k, bytes);
    writer.close();
  }

  static constexpr int kWords = 16;
  gpipm::testing::TempFolder dir_{"gpipm_learn_dataset"};
};

TEST_F(LearnDataset, OneRowPerSegmentedObjectWithTheCodebooksWidthAndCaptureGroups) {
  const std::size_t n0 = segment(scene("learn0")).objects.size(), n1 = segment(scene("learn1")).objects.size();
  ASSERT_GT(n0, 0u);
  ASSERT_GT(n1, 0u);
  const CommandRun r = dataset(scene("learn0") + " " + scene("learn1") + " --label box -o " + path("out/boxes.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  const Csv csv = read_csv(path("out/boxes.csv"));
  ASSERT_EQ(csv.header.size(), static_cast<std::size_t>(kWords + 2));
  EXPECT_EQ(csv.header[kWords], "label");
  EXPECT_EQ(csv.header[kWords + 1], "group");
  ASSERT_EQ(csv.rows.size(), n0 + n1) << r.output;
  for (const auto& row : csv.rows) ASSERT_EQ(row.size(), csv.header.size());
  std::vector<std::string> groups(n0, "learn0");
  groups.insert(groups.end(), n1, "learn1");
  EXPECT_EQ(csv.column(0), groups);
  EXPECT_EQ(csv.column(1), std::vector<std::string>(n0 + n1, "box"));
  EXPECT_TRUE(contains(r.output, "learn1")) << "progress names each capture:\n" << r.output;

  // --largest: one object per capture; --group NAME: one group for every row.
  const CommandRun largest = dataset(scene("learn0") + " " + scene("learn1") + " --label box --largest --group s1 -o " +
                                     path("largest.csv"));
  ASSERT_EQ(largest.code, 0) << largest.output;
  EXPECT_EQ(read_csv(path("largest.csv")).column(0), std::vector<std::string>(2, "s1"));
}

TEST_F(LearnDataset, LabelsFromYamlByNumberAndByPosition) {
  const auto s1 = segment(scene("learn1"));
  ASSERT_GE(s1.objects.size(), 2u);
  const Eigen::Vector3f c = s1.objects[1].centroid;
  std::ofstream(path("labels.yaml")) << "learn0.pcd: {objects: {1: cup}}\n"
                                     << "learn1:\n  positions:\n    - {at: [" << c.x() << ", " << c.y() << ", " << c.z()
                                     << "], label: bowl}\n";
  const CommandRun r = dataset(scene("learn0") + " " + scene("learn1") + " --labels " + path("labels.yaml") + " -o " +
                               path("yaml.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  const Csv csv = read_csv(path("yaml.csv"));
  EXPECT_EQ(csv.column(1), (std::vector<std::string>{"cup", "bowl"}));
  EXPECT_EQ(csv.column(0), (std::vector<std::string>{"learn0", "learn1"}));
  // Every other object is skipped, and counted.
  const std::size_t others = segment(scene("learn0")).objects.size() + s1.objects.size() - 2;
  EXPECT_TRUE(contains(r.output, std::to_string(others) + " objects without a label")) << r.output;
}

TEST_F(LearnDataset, YamlErrorsNameTheFileAndTheKey) {
  std::ofstream(path("typo.yaml")) << "learn0.pcd: box\nlearn9.pcd: cup\n";
  std::ofstream(path("field.yaml")) << "learn0.pcd: {objets: {1: cup}}\n";
  std::ofstream(path("comma.yaml")) << "learn0.pcd: {objects: [\"a,b\"]}\n";
  for (const std::string file : {"typo.yaml", "field.yaml", "comma.yaml", "missing.yaml"}) {
    const CommandRun r = dataset(scene("learn0") + " --labels " + path(file) + " -o " + path("never.csv"));
    EXPECT_EQ(r.code, 1) << file << ": " << r.output;
    EXPECT_TRUE(contains(r.output, path(file))) << r.output;
    EXPECT_FALSE(fs::exists(path("never.csv"))) << file;
  }
  EXPECT_TRUE(contains(dataset(scene("learn0") + " --labels " + path("typo.yaml") + " -o " + path("n.csv")).output,
                       "learn9.pcd"));
  EXPECT_TRUE(contains(dataset(scene("learn0") + " --labels " + path("field.yaml") + " -o " + path("n.csv")).output,
                       "objets"));
}

TEST_F(LearnDataset, RecordingGivesTheRowsOfItsPcd) {
  write_recording(scene("learn0"), path("turntable.mcap"), 3);
  const CommandRun pcd = dataset(scene("learn0") + " --label box -o " + path("pcd.csv"));
  const CommandRun bag = dataset(path("turntable.mcap") + " --every 2 --label box -o " + path("bag.csv"));
  ASSERT_EQ(pcd.code, 0) << pcd.output;
  ASSERT_EQ(bag.code, 0) << bag.output;
  const Csv a = read_csv(path("pcd.csv")), b = read_csv(path("bag.csv"));
  ASSERT_EQ(b.rows.size(), 2 * a.rows.size()) << "messages 0 and 2 of 3:\n" << bag.output;
  for (std::size_t i = 0; i < b.rows.size(); ++i) {
    const auto& want = a.rows[i % a.rows.size()];
    EXPECT_TRUE(std::equal(want.begin(), want.end() - 1, b.rows[i].begin())) << "row " << i;
    EXPECT_EQ(b.rows[i].back(), i < a.rows.size() ? "turntable_0" : "turntable_2");
  }
  // A topic that is not there is an error naming the recording and the topic.
  const CommandRun wrong = dataset(path("turntable.mcap") + " --topic /nope --label box -o " + path("n.csv"));
  EXPECT_EQ(wrong.code, 1) << wrong.output;
  EXPECT_TRUE(contains(wrong.output, path("turntable.mcap")) && contains(wrong.output, "/nope")) << wrong.output;
}

TEST_F(LearnDataset, RealRosbag2RecordingOnItsOnlyCloudTopic) {
  const std::string bag = data_dir() + "/ros2/perception_tutorial.mcap";
  if (!fs::exists(bag)) GTEST_SKIP() << "no " << bag;
  // rosbag2 (Humble) layout, ros2msg schema. The can stands about 0.93 m from the camera, slightly left of centre
  // (ros2/README.md); its message is keyed as STEM_K.
  std::ofstream(path("can.yaml")) << "perception_tutorial_0:\n  positions: [{at: [-0.06, 0.15, 0.935], label: can}]\n";
  const CommandRun r = dataset(bag + " --labels " + path("can.yaml") + " -o " + path("can.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  const Csv csv = read_csv(path("can.csv"));
  ASSERT_EQ(csv.rows.size(), 1u) << r.output;
  EXPECT_EQ(csv.rows[0][kWords], "can");
  EXPECT_EQ(csv.rows[0].back(), "perception_tutorial_0");
}

TEST_F(LearnDataset, InteractiveLabelsFromStdinAndStopsOnQ) {
  const std::size_t n0 = segment(scene("learn0")).objects.size();
  ASSERT_GE(n0, 2u);
  const CommandRun r = dataset(scene("learn0") + " " + scene("learn1") + " --interactive --png-dir " + path("pics") +
                                   " -o " + path("asked.csv"),
                               "mug\\nq\\n");
  ASSERT_EQ(r.code, 0) << r.output;
  const Csv csv = read_csv(path("asked.csv"));
  EXPECT_EQ(csv.column(1), std::vector<std::string>{"mug"});
  EXPECT_TRUE(fs::exists(path("pics/learn0_segmentation.png"))) << r.output;
  EXPECT_TRUE(contains(r.output, "centroid")) << r.output;
  EXPECT_FALSE(fs::exists(path("pics/learn1_segmentation.png"))) << "q on learn0's second object stops the run";
  // An empty answer or s skips; a category that cannot be a CSV field is asked again.
  const CommandRun skips = dataset(scene("learn0") + " --interactive --png-dir " + path("pics") + " -o " +
                                       path("skips.csv"),
                                   "\\na,b\\nbox\\n");
  ASSERT_EQ(skips.code, 0) << skips.output;
  EXPECT_EQ(read_csv(path("skips.csv")).column(1), std::vector<std::string>{"box"});
}

TEST_F(LearnDataset, BadCapturesAreErrorsNamingTheFileUnlessSkipBad) {
  std::ofstream(path("notes.txt")) << "not a cloud\n";
  pcl::PointCloud<pcl::PointXYZRGBA> empty(4, 4);
  for (auto& p : empty) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  pcl::io::savePCDFileBinary(path("empty.pcd"), empty);
  pcl::PointCloud<pcl::PointXYZRGBA> fog;  // points in a volume: no plane holds a fifth of them
  std::mt19937 rng(2);
  std::uniform_real_distribution<float> u(-0.3f, 0.3f);
  for (int i = 0; i < 5000; ++i) {
    pcl::PointXYZRGBA p;
    p.x = u(rng), p.y = u(rng), p.z = 0.8f + u(rng);
    fog.push_back(p);
  }
  pcl::io::savePCDFileBinary(path("fog.pcd"), fog);
  for (const std::string bad : {"notes.txt", "empty.pcd", "fog.pcd", "absent.pcd"}) {
    const CommandRun r = dataset(scene("learn0") + " " + path(bad) + " --label box -o " + path("n.csv"));
    EXPECT_EQ(r.code, 1) << bad << ": " << r.output;
    EXPECT_TRUE(contains(r.output, path(bad))) << r.output;
    EXPECT_FALSE(fs::exists(path("n.csv"))) << bad;
  }
  const CommandRun skipped = dataset(path("notes.txt") + " " + scene("learn0") + " " + path("fog.pcd") +
                                     " --skip-bad --label box -o " + path("kept.csv"));
  ASSERT_EQ(skipped.code, 0) << skipped.output;
  EXPECT_TRUE(contains(skipped.output, path("notes.txt")) && contains(skipped.output, path("fog.pcd")))
      << skipped.output;
  EXPECT_EQ(read_csv(path("kept.csv")).rows.size(), segment(scene("learn0")).objects.size());
}

}  // namespace
