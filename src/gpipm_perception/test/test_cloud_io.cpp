#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "test_paths.hpp"
#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/pcl_conversion.hpp"
#include "gpipm_perception/synthetic_tabletop.hpp"

using namespace gpipm::perception;
using namespace gpipm::perception::test;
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

// Files PCL's reader crashes on or reads as points: each is refused before it, naming the file and the reason.
TEST(CloudIo, MalformedFilesAreRefusedNamingTheFile) {
  const std::string header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "is empty"},
      {"hello, I am not a point cloud\n", "not a PCD header keyword"},
      {header + "POINTS 2\n", "no DATA line"},
      {header + "POINTS 2\nDATA ascii\n1 2 3\nfoo 5 6\n", "not a number"},
      {header + "POINTS 2\nDATA ascii\n1 2 3\n4 5\n", "has 2 values"},
      {header + "POINTS 2\nDATA ascii\n1 2 3\n", "the data has 1"},
      {"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 99999999999\nHEIGHT 1\nPOINTS 99999999999\nDATA binary\n",
       "need"},
      {"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4\nHEIGHT 1\nPOINTS 4\nDATA binary_compressed\n",
       "compressed data"},
      {header + "POINTS 3\nDATA ascii\n1 2 3\n4 5 6\n7 8 9\n", "WIDTH x HEIGHT"},
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    const auto p = temp_file("bad" + std::to_string(k) + ".pcd", cases[k].first);
    try {
      load_pcd(p.string());
      ADD_FAILURE() << "case " << k << ": no error";
    } catch (const CloudError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(p.string()), std::string::npos) << "case " << k << ": " << what;
      EXPECT_NE(what.find(cases[k].second), std::string::npos) << "case " << k << ": " << what;
    }
    fs::remove(p);
  }
  EXPECT_THROW(load_pcd(fs::temp_directory_path().string()), CloudError);
  // A well-formed ASCII file still reads.
  const auto good = temp_file("good.pcd", header + "POINTS 2\nDATA ascii\n1 2 3\nnan nan nan\n");
  EXPECT_EQ(load_pcd(good.string()).width, 2u);
  fs::remove(good);
}

TEST(CloudIo, AFileWithoutXyzIsNamedWhenConverted) {
  const auto p = temp_file("noxyz.pcd", "VERSION 0.7\nFIELDS a b\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nHEIGHT 1\n"
                                        "POINTS 1\nDATA ascii\n1 2\n");
  try {
    load_pcd_as_pcl(p.string());
    FAIL() << "no error";
  } catch (const CloudError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no field 'x'"), std::string::npos) << e.what();
  }
  fs::remove(p);
}
