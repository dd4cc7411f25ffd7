// `gpipm bag export` end to end: an MCAP file written with McapWriter, exported through
// run_export_command to JSONL and CSV (read back with Python's json and csv modules), PointCloud2
// messages to PCD (read back with PCL) and Image messages to PNG (read back with Pillow).
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "cdr_samples.hpp"
#include "cli/export_command.hpp"
#include "export/json_text.hpp"
#include "gpipm_bag/mcap_writer.hpp"
#include "gpipm_bag/message_export.hpp"
#include "shell_command.hpp"

#if GPIPM_BAG_HAVE_INTERFACES
#include "sensor_msgs/msg/camera_info.hpp"
#include "sensor_msgs/msg/image.hpp"
#include "sensor_msgs/msg/joint_state.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"
#include "gpipm_interfaces/type_support.hpp"
#endif

#if GPIPM_BAG_HAVE_PCL
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>
#endif

namespace fs = std::filesystem;
using namespace gpipm::bag;
using gpipm::bag::test::CdrBuilder;
using gpipm::bag::test::run_shell;

namespace {

const char* const kPython = "/usr/bin/python3";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("gpipm_bag_export_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct CommandResult {
  int exit_code;
  std::string err;
};

CommandResult run_export(const std::vector<std::string>& args) {
  ::testing::internal::CaptureStderr();
  const int code = run_export_command(args);
  return CommandResult{code, ::testing::internal::GetCapturedStderr()};
}

// Runs a Python script with the given arguments; its stdout and stderr are returned.
gpipm::bag::test::ShellResult python(const fs::path& dir, const std::string& script, const std::string& args) {
  const fs::path file = dir / "check.py";
  std::ofstream(file) << script;
  return run_shell(std::string(kPython) + " " + file.string() + " " + args);
}

bool python_has(const std::string& module) {
  return run_shell(std::string(kPython) + " -c 'import " + module + "'").exit_code == 0;
}

const char* const kTinySchema =
    "module t { struct Row { string label; double value; sequence<int32> list; boolean ok; }; };";

}  // namespace

TEST(BagExport, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_export({}).exit_code, 2);
  EXPECT_EQ(run_export({"file.mcap", "--format", "jsonl"}).exit_code, 2);
  const CommandResult bad_format = run_export({"file.mcap", "--topic", "/a", "--format", "xml"});
  EXPECT_EQ(bad_format.exit_code, 2);
  EXPECT_NE(bad_format.err.find("'xml'"), std::string::npos) << bad_format.err;
  EXPECT_EQ(run_export({"file.mcap", "--topic", "/a", "--format", "csv", "--bogus"}).exit_code, 2);
  EXPECT_EQ(run_export({"file.mcap", "--topic", "/a", "--format", "csv", "--bytes-limit", "-1"}).exit_code, 2);
  EXPECT_EQ(run_export({"a.mcap", "b.mcap", "--topic", "/a", "--format", "csv"}).exit_code, 2);
}

TEST(BagExport, HandMadeTopicToCsvAndJsonl) {
  TempDir dir;
  const std::string bag = (dir.path() / "tiny.mcap").string();
  {
    McapWriter writer(bag);
    const std::uint16_t schema = writer.add_schema("t::Row", "omgidl", std::string(kTinySchema));
    const std::uint16_t channel = writer.add_channel(schema, "/rows", "cdr");
    const std::uint16_t other = writer.add_channel(schema, "/other", "cdr");
    CdrBuilder a(false, false);
    a.str("plain").f64(1.5).u32(2).i32(3).i32(-4).u8(1);
    CdrBuilder b(true, true);  // big-endian XCDR2 in the same topic
    b.str("with \"quotes\", commas\nand a newline").f64(std::numeric_limits<double>::quiet_NaN()).u32(0).u8(0);
    writer.write_message(channel, 0, 2000, 1999, b.bytes());
    writer.write_message(channel, 1, 1000, 999, a.bytes());
    writer.write_message(other, 0, 1500, 1500, a.bytes());
    writer.close();
  }
  const std::string csv = (dir.path() / "rows.csv").string();
  CommandResult r = run_export({bag, "--topic", "/rows", "--format", "csv", "-o", csv});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Log-time order; RFC 4180 quoting; NaN spelled so pandas reads it.
  EXPECT_EQ(read_file(csv),
            "log_time,publish_time,label,value,list,ok\r\n"
            "1000,999,plain,1.5,\"[3,-4]\",true\r\n"
            "2000,1999,\"with \"\"quotes\"\", commas\nand a newline\",nan,[],false\r\n");

  const std::string jsonl = (dir.path() / "rows.jsonl").string();
  r = run_export({bag, "--topic", "/rows", "--format", "jsonl", "-o", jsonl});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("exported 2 t::Row messages"), std::string::npos) << r.err;
  const auto check = python(dir.path(), R"py(
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
assert len(rows) == 2, rows
assert rows[0] == {"log_time": 1000, "publish_time": 999, "topic": "/rows",
                   "message": {"label": "plain", "value": 1.5, "list": [3, -4], "ok": True}}, rows[0]
assert rows[1]["message"]["value"] is None, rows[1]
assert rows[1]["message"]["label"] == 'with "quotes", commas\nand a newline', rows[1]
print("ok")
)py", jsonl);
  EXPECT_EQ(check.exit_code, 0) << check.output;

  r = run_export({bag, "--topic", "/missing", "--format", "jsonl", "-o", jsonl});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("topic '/missing' is not in"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/rows"), std::string::npos) << r.err;
  EXPECT_NE(read_file(jsonl).find("plain"), std::string::npos) << "a failed export spoilt the earlier complete file";
  const fs::path never = dir.path() / "missing.csv";
  r = run_export({bag, "--topic", "/missing", "--format", "csv", "-o", never.string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_FALSE(fs::exists(never)) << "a failed export left " << never << " behind";
  EXPECT_FALSE(fs::exists(never.string() + ".partial"));
}

TEST(BagExport, BadPayloadAndBadSchemaAreReportedWithTheMessage) {
  TempDir dir;
  const std::string bag = (dir.path() / "bad.mcap").string();
  {
    McapWriter writer(bag);
    const std::uint16_t good = writer.add_schema("t::Row", "omgidl", std::string(kTinySchema));
    const std::uint16_t broken = writer.add_schema("t::Broken", "omgidl", std::string("module t { struct Broken { long x } };"));
    const std::uint16_t rows = writer.add_channel(good, "/rows", "cdr");
    const std::uint16_t bad = writer.add_channel(broken, "/broken", "cdr");
    CdrBuilder ok(false, false);
    ok.str("a").f64(1).u32(0).u8(1);
    CdrBuilder cut(false, false);
    cut.str("a").f64(1).u32(1000);
    writer.write_message(rows, 0, 10, 10, ok.bytes());
    writer.write_message(rows, 1, 20, 20, cut.bytes());
    writer.write_message(bad, 0, 30, 30, ok.bytes());
    writer.close();
  }
  const std::string out = (dir.path() / "out.jsonl").string();
  CommandResult r = run_export({bag, "--topic", "/rows", "--format", "jsonl", "-o", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/rows message 1 (log_time 20)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("list: sequence length 1000"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << "the export failed at message 1 but left a cut-off file";
  r = run_export({bag, "--topic", "/broken", "--format", "csv", "-o", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("line 1:35"), std::string::npos) << r.err;
}

#if GPIPM_BAG_HAVE_INTERFACES

using gpipm::bag::test::cdr_of;

namespace {

// The values of point p (x, y, z, intensity).
void cloud_point(float seed, std::uint32_t p, float v[4]) {
  v[0] = seed + static_cast<float>(p);
  v[1] = -seed * static_cast<float>(p);
  v[2] = 0.5f * static_cast<float>(p);
  v[3] = static_cast<float>(p % 7);
}

// `big_endian`: the point data is stored big-endian (is_bigendian), as some sensors send it.
sensor_msgs::msg::PointCloud2 make_cloud(std::uint32_t width, std::uint32_t height, float seed, bool big_endian = false) {
  sensor_msgs::msg::PointCloud2 c;
  c.header.frame_id = "camera";
  c.height = height;
  c.width = width;
  c.fields = gpipm::bag::test::xyzi_float_fields();
  c.point_step = 20;  // 4 bytes of padding after the fields
  c.row_step = c.point_step * width;
  c.data.resize(static_cast<std::size_t>(c.row_step) * height);
  for (std::uint32_t p = 0; p < width * height; ++p) {
    float v[4];
    cloud_point(seed, p, v);
    std::uint8_t* out = &c.data[p * c.point_step];
    std::memcpy(out, v, sizeof v);
    if (big_endian)
      for (int k = 0; k < 4; ++k) std::swap(out[4 * k], out[4 * k + 3]), std::swap(out[4 * k + 1], out[4 * k + 2]);
  }
  c.is_bigendian = big_endian;
  c.is_dense = true;
  return c;
}

sensor_msgs::msg::Image make_image(const std::string& encoding, std::uint32_t width, std::uint32_t height, std::uint32_t bytes_per_pixel) {
  sensor_msgs::msg::Image m;
  m.header.frame_id = "cam";
  m.width = width;
  m.height = height;
  m.encoding = encoding;
  m.step = width * bytes_per_pixel + 2;  // row padding must be dropped
  m.data.resize(static_cast<std::size_t>(m.step) * height);
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = static_cast<std::uint8_t>(i * 31 + 5);
  return m;
}

class ExportOfRealMessages : public ::testing::Test {
 protected:
  void SetUp() override {
    bag_ = (dir_.path() / "session.mcap").string();
    McapWriter writer(bag_);
    const auto channel = [&](const char* type, const char* topic) {
      const std::uint16_t schema = writer.add_schema(type, "omgidl", gpipm_interfaces::find_type(type)->omgidl_schema);
      return writer.add_channel(schema, topic, "cdr");
    };
    const std::uint16_t points = channel("sensor_msgs::msg::dds_::PointCloud2_", "/camera/points");
    const std::uint16_t joints = channel("sensor_msgs::msg::dds_::JointState_", "/joint_states");
    const std::uint16_t info = channel("sensor_msgs::msg::dds_::CameraInfo_", "/camera/info");
    const std::uint16_t rgb = channel("sensor_msgs::msg::dds_::Image_", "/camera/rgb");
    const std::uint16_t bgr = channel("sensor_msgs::msg::dds_::Image_", "/camera/bgr");
    const std::uint16_t mono16 = channel("sensor_msgs::msg::dds_::Image_", "/camera/mono16");
    const std::uint16_t depth = channel("sensor_msgs::msg::dds_::Image_", "/camera/depth");
    const std::uint16_t yuv = channel("sensor_msgs::msg::dds_::Image_", "/camera/yuv");

    clouds_ = {make_cloud(40, 3, 1.0f), make_cloud(7, 1, 2.0f), make_cloud(5, 2, 3.0f, true)};
    seeds_ = {1.0f, 2.0f, 3.0f};
    writer.write_message(points, 0, 100, 100, cdr_of(clouds_[0]));
    writer.write_message(points, 1, 200, 200, cdr_of(clouds_[1]));
    writer.write_message(points, 2, 250, 250, cdr_of(clouds_[2]));

    sensor_msgs::msg::JointState js;
    js.header.stamp.sec = 12;
    js.header.frame_id = "base";
    js.name = {"a", "b"};
    js.position = {0.25, std::numeric_limits<double>::infinity()};
    js.velocity = {std::nan(""), 1.0};
    writer.write_message(joints, 0, 150, 140, cdr_of(js));

    sensor_msgs::msg::CameraInfo ci;
    ci.header.stamp.sec = 5;
    ci.header.stamp.nanosec = 6;
    ci.header.frame_id = "optical";
    ci.width = 640;
    ci.height = 480;
    ci.distortion_model = "plumb_bob";
    ci.d = {0.5, -0.25};
    ci.k = {1, 0, 320, 0, 1, 240, 0, 0, 1};
    writer.write_message(info, 0, 160, 160, cdr_of(ci));

    rgb_ = make_image("rgb8", 5, 4, 3);
    writer.write_message(rgb, 0, 300, 300, cdr_of(rgb_));
    bgr_ = make_image("bgr8", 3, 2, 3);
    writer.write_message(bgr, 0, 300, 300, cdr_of(bgr_));
    mono16_ = make_image("mono16", 4, 3, 2);
    mono16_.is_bigendian = 0;
    writer.write_message(mono16, 0, 300, 300, cdr_of(mono16_));
    depth_ = make_image("32FC1", 3, 2, 4);
    const float depths[6] = {1.5f, 0.0f, std::nanf(""), 2.25f, -1.0f, 0.001f};
    for (std::uint32_t y = 0; y < 2; ++y) std::memcpy(&depth_.data[y * depth_.step], &depths[y * 3], 12);
    writer.write_message(depth, 0, 300, 300, cdr_of(depth_));
    writer.write_message(yuv, 0, 300, 300, cdr_of(make_image("yuv422", 2, 2, 2)));
    writer.close();
  }

  TempDir dir_;
  std::string bag_;
  std::vector<sensor_msgs::msg::PointCloud2> clouds_;
  std::vector<float> seeds_;
  sensor_msgs::msg::Image rgb_, bgr_, mono16_, depth_;
};

}  // namespace

TEST_F(ExportOfRealMessages, JointStateJsonlHasNullForNonFiniteValues) {
  const std::string out = (dir_.path() / "joints.jsonl").string();
  const CommandResult r = run_export({bag_, "--topic", "/joint_states", "--format", "jsonl", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto check = python(dir_.path(), R"py(
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
assert len(rows) == 1, rows
r = rows[0]
assert r["log_time"] == 150 and r["publish_time"] == 140 and r["topic"] == "/joint_states", r
m = r["message"]
assert m["header"] == {"stamp": {"sec": 12, "nanosec": 0}, "frame_id": "base"}, m
assert m["name"] == ["a", "b"], m
assert m["position"] == [0.25, None], m
assert m["velocity"] == [None, 1.0], m
assert m["effort"] == [], m
print("ok")
)py", out);
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

TEST_F(ExportOfRealMessages, CameraInfoCsvFlattensStructsAndKeepsArraysInOneCell) {
  const std::string out = (dir_.path() / "info.csv").string();
  const CommandResult r = run_export({bag_, "--topic", "/camera/info", "--format", "csv", "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = read_file(out);
  EXPECT_EQ(text.substr(0, text.find("\r\n")),
            "log_time,publish_time,header.stamp.sec,header.stamp.nanosec,header.frame_id,height,width,"
            "distortion_model,d,k,r,p,binning_x,binning_y,roi.x_offset,roi.y_offset,roi.height,roi.width,"
            "roi.do_rectify");
  const auto check = python(dir_.path(), R"py(
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1], newline="")))
assert len(rows) == 1, rows
r = rows[0]
assert r["log_time"] == "160" and r["header.stamp.sec"] == "5" and r["header.stamp.nanosec"] == "6", r
assert r["header.frame_id"] == "optical" and r["width"] == "640" and r["distortion_model"] == "plumb_bob", r
assert json.loads(r["d"]) == [0.5, -0.25], r["d"]
assert json.loads(r["k"]) == [1, 0, 320, 0, 1, 240, 0, 0, 1], r["k"]
assert json.loads(r["p"]) == [0] * 12, r["p"]
assert r["roi.do_rectify"] == "false", r
print("ok")
)py", out);
  EXPECT_EQ(check.exit_code, 0) << check.output;
}

TEST_F(ExportOfRealMessages, PointCloudsGoToPcdFilesAndTheirBytesAreSummarised) {
  const std::string out = (dir_.path() / "points.jsonl").string();
  const fs::path pcd_dir = dir_.path() / "clouds";
  const CommandResult r =
      run_export({bag_, "--topic", "/camera/points", "--format", "jsonl", "-o", out, "--pcd-dir", pcd_dir.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("3 PCD files"), std::string::npos) << r.err;
  const std::string hash0 = [&] {
    char buf[20];
    std::snprintf(buf, sizeof buf, "%016llx",
                  static_cast<unsigned long long>(detail::fnv1a64(clouds_[0].data.data(), clouds_[0].data.size())));
    return std::string(buf);
  }();
  const auto check = python(dir_.path(), R"py(
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
assert [r["file"] for r in rows] == ["camera_points_00000%d.pcd" % i for i in range(3)], rows
m = rows[0]["message"]
assert m["data"] == {"bytes": 40 * 3 * 20, "fnv1a": sys.argv[2]}, m["data"]
assert m["width"] == 40 and m["height"] == 3 and m["point_step"] == 20, m
assert [f["name"] for f in m["fields"]] == ["x", "y", "z", "intensity"], m["fields"]
assert rows[1]["message"]["data"]["bytes"] == 7 * 20, rows[1]
print("ok")
)py", out + " " + hash0);
  EXPECT_EQ(check.exit_code, 0) << check.output;

  for (std::size_t i = 0; i < clouds_.size(); ++i) {
    const fs::path pcd = pcd_dir / ("camera_points_00000" + std::to_string(i) + ".pcd");
    ASSERT_TRUE(fs::exists(pcd)) << pcd;
    const std::string text = read_file(pcd);
    EXPECT_NE(text.find("FIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " +
                        std::to_string(clouds_[i].width) + "\nHEIGHT " + std::to_string(clouds_[i].height) +
                        "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(clouds_[i].width * clouds_[i].height) +
                        "\nDATA binary\n"),
              std::string::npos)
        << text.substr(0, 300);
#if GPIPM_BAG_HAVE_PCL
    pcl::PointCloud<pcl::PointXYZI> loaded;
    ASSERT_EQ(pcl::io::loadPCDFile(pcd.string(), loaded), 0) << pcd;
    ASSERT_EQ(loaded.size(), static_cast<std::size_t>(clouds_[i].width) * clouds_[i].height);
    EXPECT_EQ(loaded.width, clouds_[i].width);
    EXPECT_EQ(loaded.height, clouds_[i].height);
    for (std::size_t p = 0; p < loaded.size(); ++p) {
      float v[4];
      cloud_point(seeds_[i], static_cast<std::uint32_t>(p), v);
      EXPECT_EQ(loaded[p].x, v[0]) << p;
      EXPECT_EQ(loaded[p].y, v[1]) << p;
      EXPECT_EQ(loaded[p].z, v[2]) << p;
      EXPECT_EQ(loaded[p].intensity, v[3]) << p;
    }
#else
    std::printf("PCL not found at build time: PCD files checked by header only\n");
#endif
  }

  // --full-bytes writes the data itself.
  const CommandResult full = run_export(
      {bag_, "--topic", "/camera/points", "--format", "jsonl", "-o", out, "--no-media", "--full-bytes"});
  ASSERT_EQ(full.exit_code, 0) << full.err;
  const nlohmann::json first = nlohmann::json::parse(read_file(out).substr(0, read_file(out).find('\n')));
  const nlohmann::json& data = first.at("message").at("data");
  ASSERT_EQ(data.size(), clouds_[0].data.size());
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(data.at(k), clouds_[0].data[k]) << k;
  EXPECT_FALSE(first.contains("file"));
}

TEST_F(ExportOfRealMessages, ImagesGoToPngFilesNextToTheOutput) {
  if (!python_has("PIL")) GTEST_SKIP() << "Pillow is not installed for " << kPython << ": PNG files not read back";
  struct Expect {
    const char* topic;
    const sensor_msgs::msg::Image* image;
  };
  const Expect cases[] = {{"/camera/rgb", &rgb_}, {"/camera/bgr", &bgr_}, {"/camera/mono16", &mono16_}, {"/camera/depth", &depth_}};
  for (const Expect& c : cases) {
    SCOPED_TRACE(c.topic);
    const fs::path out_dir = dir_.path() / "images";
    fs::create_directories(out_dir);
    const std::string out = (out_dir / "image.jsonl").string();
    const CommandResult r = run_export({bag_, "--topic", c.topic, "--format", "jsonl", "-o", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const fs::path png = out_dir / (topic_slug(c.topic) + "_000000.png");
    ASSERT_TRUE(fs::exists(png)) << png;
    // The expected pixels, computed here from the message, row by row.
    const sensor_msgs::msg::Image& m = *c.image;
    std::string expected = "[";
    for (std::uint32_t y = 0; y < m.height; ++y)
      for (std::uint32_t x = 0; x < m.width; ++x) {
        const std::uint8_t* p = &m.data[y * m.step];
        std::string px;
        if (m.encoding == "rgb8") px = "(" + std::to_string(p[3 * x]) + "," + std::to_string(p[3 * x + 1]) + "," + std::to_string(p[3 * x + 2]) + ")";
        else if (m.encoding == "bgr8") px = "(" + std::to_string(p[3 * x + 2]) + "," + std::to_string(p[3 * x + 1]) + "," + std::to_string(p[3 * x]) + ")";
        else if (m.encoding == "mono16") px = std::to_string(p[2 * x] | p[2 * x + 1] << 8);
        else {
          float f;
          std::memcpy(&f, p + 4 * x, 4);
          px = std::to_string(std::isfinite(f) && f > 0 ? static_cast<int>(std::lround(f * 1000.0)) : 0);
        }
        expected += px + ",";
      }
    expected += "]";
    const auto check = python(dir_.path(), R"py(
import sys
from PIL import Image
im = Image.open(sys.argv[1])
im.load()
expected = eval(sys.argv[2])
size = (int(sys.argv[3]), int(sys.argv[4]))
assert im.size == size, (im.size, size)
mode = sys.argv[5]
assert im.mode.startswith(mode), (im.mode, mode)
got = list(im.getdata())
assert got == expected, (got, expected)
print("ok")
)py", png.string() + " '" + expected + "' " + std::to_string(m.width) + " " + std::to_string(m.height) + " " +
          (m.encoding == "rgb8" || m.encoding == "bgr8" ? "RGB" : "I"));
    EXPECT_EQ(check.exit_code, 0) << check.output;
  }
}

TEST_F(ExportOfRealMessages, UnsupportedImageEncodingIsAClearError) {
  const std::string out = (dir_.path() / "yuv.jsonl").string();
  CommandResult r = run_export({bag_, "--topic", "/camera/yuv", "--format", "jsonl", "-o", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("encoding 'yuv422'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/camera/yuv message 0"), std::string::npos) << r.err;
  r = run_export({bag_, "--topic", "/camera/yuv", "--format", "jsonl", "-o", out, "--no-media"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

#endif  // GPIPM_BAG_HAVE_INTERFACES
