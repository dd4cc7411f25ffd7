#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "test_paths.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/synthetic_tabletop.hpp"

using namespace gpipm_perception;
using namespace gpipm_perception::test;
namespace fs = std::filesystem;

namespace {
fs::path temp_file(const std::string& name, const std::string& content) {
  const fs::path p = fs::temp_directory_path() / ("gpipm_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << content;
  return p;
}
}  // namespace

TEST(SyntheticTabletop, IsConsistentOrganizedAndMostlyFinite) {
  const auto c = make_synthetic_tabletop();
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_NO_THROW(validate_cloud(c));
  const size_t finite = count_finite_points(c);
  EXPECT_GT(finite, 640u * 480u / 3);  // the table fills a good part of the view
  EXPECT_LT(finite, 640u * 480u);      // and some rays miss it
}

TEST(SyntheticTabletop, SameSeedSameCloudOtherSeedOtherCloud) {
  SyntheticTabletopOptions a, b;
  b.seed = 7;
  EXPECT_EQ(make_synthetic_tabletop(a).data, make_synthetic_tabletop(a).data);
  EXPECT_NE(make_synthetic_tabletop(a).data, make_synthetic_tabletop(b).data);
}

TEST(CloudIo, ReadsRealOrganizedScene) {
  const fs::path p = fs::path(data_dir()) / "scenes/pcl/table_scene_mug_stereo_textured.pcd";
  if (!fs::exists(p)) GTEST_SKIP() << "GPIPM_DATA not available (" << p << " missing)";
  const auto c = load_pcd(p.string());
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_GT(count_finite_points(c), 100000u);
}

TEST(CloudIo, MissingFileNamesThePath) {
  try {
    load_pcd("/nonexistent/cloud.pcd");
    FAIL() << "no error";
  } catch (const CloudError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/cloud.pcd"), std::string::npos) << e.what();
  }
}

TEST(CloudIo, CorruptFileIsAnErrorNotACrash) {
  const auto p = temp_file("corrupt.pcd", "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F\nWIDTH -3\n");
  try {
    load_pcd(p.string());
    FAIL() << "no error";
  } catch (const CloudError& e) {
    EXPECT_NE(std::string(e.what()).find(p.filename().string()), std::string::npos) << e.what();
  }
  fs::remove(p);
}

TEST(CloudIo, InconsistentSizesAreRejected) {
  auto c = make_synthetic_tabletop();
  c.data.resize(c.data.size() - 16);
  try {
    validate_cloud(c, "test cloud");
    FAIL() << "no error";
  } catch (const CloudError& e) {
    EXPECT_NE(std::string(e.what()).find("data has"), std::string::npos) << e.what();
  }
  c = make_synthetic_tabletop();
  c.fields[3].offset = 14;  // a 4-byte field starting at 14 overruns the 16-byte point
  EXPECT_THROW(validate_cloud(c), CloudError);
  c = make_synthetic_tabletop();
  c.row_step = 10;
  EXPECT_THROW(validate_cloud(c), CloudError);
}
