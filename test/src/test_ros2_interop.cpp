// gpipm against a stand-in for a ROS 2 process on rmw_cyclonedds (test/ros2_peer: Cyclone's C API and idlc C types
// from IDL in rmw's DDS names, without type information; no gpipm code). Every standard message goes gpipm -> peer
// -> gpipm and must come back equal, so Cyclone's serializer and ours agree on every byte both ways; services are
// called in both directions with rmw's request framing; a ROS-style client loads a component into a gpipm
// container; and each side sees the other's nodes in the ROS 2 graph.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>

#include <builtin_interfaces/msg/duration.hpp>
#include <geometry_msgs/msg/pose.hpp>
#include <geometry_msgs/msg/transform_stamped.hpp>
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <gpipm_interfaces/msg/segmented_objects.hpp>
#include <rcl_interfaces/msg/log.hpp>
#include <rosgraph_msgs/msg/clock.hpp>
#include <sensor_msgs/msg/camera_info.hpp>
#include <sensor_msgs/msg/image.hpp>
#include <sensor_msgs/msg/joint_state.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <std_msgs/msg/string.hpp>
#include <tf2_msgs/msg/tf_message.hpp>

#include <gpipm_interfaces/cdr_reader.hpp>
#include <gpipm_interfaces/cdr_writer.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <thread>
#include <type_traits>
#include <vector>

#include "process_helpers.hpp"

using namespace gpipm;
using namespace gpipm::system_tests;
using namespace std::chrono_literals;

namespace {

namespace fs = std::filesystem;

// The peer as a ROS 2 process on this machine must be started: with gpipm's DDS configuration (CYCLONEDDS_URI),
// since the shipped profile is loopback-only unicast and Cyclone's default would look for us elsewhere.
std::vector<std::string> peer_command(std::vector<std::string> args) {
  args.insert(args.begin(), {"/usr/bin/env", "CYCLONEDDS_URI=file://" + workspace_file("config/cyclonedds.xml"),
                             launch::find_executable("gpipm_system_tests", "ros2_peer")});
  return args;
}

// Where the npm peers are installed (share/gpipm_bag/interop, `npm ci` by `./run test`); empty when they are not.
std::string npm_peers() {
  const fs::path dir = GPIPM_INTEROP_DIR;
  return fs::exists(dir / "node_modules/@foxglove/rosmsg2-serialization") ? dir.string() : std::string();
}

class TempDir {
 public:
  TempDir() {
    std::string t = (fs::temp_directory_path() / "gpipm_ros2_interop_XXXXXX").string();
    path_ = ::mkdtemp(t.data()) ? t : "";
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The sample as DDS carries it: XCDR1 little-endian header, then gpipm's CDR.
template <class T>
std::string cdr_of(const T& msg) {
  gpipm_interfaces::CdrSizer sizer;
  MessageTraits<T>::cdr_size(msg, sizer);
  std::string bytes(4 + sizer.size(), '\0');
  bytes[1] = 0x01;
  gpipm_interfaces::CdrWriter writer(reinterpret_cast<unsigned char*>(bytes.data()) + 4, sizer.size());
  MessageTraits<T>::to_cdr(msg, writer);
  return bytes;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

NodeOptions quiet() {
  NodeOptions o;
  o.publish_logs = false;
  return o;
}

std_msgs::msg::Header header(int sec, const std::string& frame) {
  std_msgs::msg::Header h;
  h.stamp.sec = sec;
  h.stamp.nanosec = 987654321u;
  h.frame_id = frame;
  return h;
}

// One message type's round trip: published on /ros2_in/<Name>, expected back on /ros2_out/<Name>.
struct RoundTrip {
  std::string name;
  std::function<bool()> matched;   // both directions discovered
  std::function<void()> publish;
  std::function<bool()> returned;  // came back, equal
  std::function<bool()> arrived;   // came back at all
  std::shared_ptr<void> keep;
};

template <class T>
RoundTrip round_trip(Node& node, const std::string& name, T msg) {
  struct State {
    T sent;
    std::shared_ptr<Publisher<T>> pub;
    std::shared_ptr<Subscription<T>> sub;
    std::optional<T> back;
  };
  auto s = std::make_shared<State>();
  s->sent = std::move(msg);
  s->pub = node.create_publisher<T>("/ros2_in/" + name, QoS::reliable(10));
  s->sub = node.create_subscription<T>("/ros2_out/" + name, QoS::reliable(10), [s](const T& m) { s->back = m; });
  RoundTrip r;
  r.name = name;
  r.matched = [s] { return s->pub->remote_subscription_count() > 0 && s->sub->remote_publisher_count() > 0; };
  r.publish = [s] { s->pub->publish(s->sent); };
  r.returned = [s] { return s->back && *s->back == s->sent; };
  r.arrived = [s] { return s->back.has_value(); };
  r.keep = s;
  return r;
}

// Calls f(name, message) for every standard message ROS 2 and gpipm share, each with distinctive values (the same
// ones bag/test/interop/golden_cdr.mjs builds in JavaScript).
template <class F>
void for_each_standard_message(F&& f) {
  builtin_interfaces::msg::Time time;
  time.sec = -5;
  time.nanosec = 999999999u;
  f("Time", time);
  builtin_interfaces::msg::Duration duration;
  duration.sec = 7;
  duration.nanosec = 1u;
  f("Duration", duration);
  f("Header", header(1700000000, "camera_depth_optical_frame"));
  std_msgs::msg::String text;
  text.data = "hello, ROS 2";  // ASCII: Foxglove's writer sizes a string by its UTF-16 length (UTF-8 is tested below)
  f("String", text);
  sensor_msgs::msg::PointField field;
  field.name = "rgb";
  field.offset = 16;
  field.datatype = sensor_msgs::msg::PointField::FLOAT32;
  field.count = 1;
  f("PointField", field);
  sensor_msgs::msg::PointCloud2 cloud;
  cloud.header = header(3, "map");
  cloud.height = 2;
  cloud.width = 3;
  for (const char* f : {"x", "y", "z"}) {
    sensor_msgs::msg::PointField pf;
    pf.name = f;
    pf.offset = static_cast<uint32_t>(4 * cloud.fields.size());
    pf.datatype = sensor_msgs::msg::PointField::FLOAT32;
    pf.count = 1;
    cloud.fields.push_back(pf);
  }
  cloud.point_step = 12;
  cloud.row_step = 36;
  for (int i = 0; i < 72; ++i) cloud.data.push_back(static_cast<uint8_t>(i * 7));
  cloud.is_dense = true;
  f("PointCloud2", cloud);
  sensor_msgs::msg::Image image;
  image.header = header(4, "camera_color_optical_frame");
  image.height = 2;
  image.width = 2;
  image.encoding = "rgb8";
  image.is_bigendian = 0;
  image.step = 6;
  image.data = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  f("Image", image);
  sensor_msgs::msg::RegionOfInterest roi;
  roi.x_offset = 10;
  roi.y_offset = 20;
  roi.height = 30;
  roi.width = 40;
  roi.do_rectify = true;
  f("RegionOfInterest", roi);
  sensor_msgs::msg::CameraInfo info;
  info.header = header(5, "camera");
  info.height = 480;
  info.width = 640;
  info.distortion_model = sensor_msgs::msg::CameraInfo::PLUMB_BOB;
  info.d = {0.1, -0.25, 0.001, 0.002, 0.0};
  info.k = {525.0, 0, 319.5, 0, 525.0, 239.5, 0, 0, 1};
  info.r = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.p = {525.0, 0, 319.5, 0, 0, 525.0, 239.5, 0, 0, 0, 1, 0};
  info.binning_x = 1;
  info.binning_y = 2;
  info.roi = roi;
  f("CameraInfo", info);
  sensor_msgs::msg::JointState joints;
  joints.header = header(6, "");
  joints.name = {"pan", "tilt", ""};
  joints.position = {0.5, -0.25, 0};
  joints.velocity = {0.01};
  f("JointState", joints);
  geometry_msgs::msg::Vector3 v;
  v.x = 1.5;
  v.y = -2.5;
  v.z = 1e-300;
  f("Vector3", v);
  geometry_msgs::msg::Point p;
  p.x = 0.1;
  p.y = 0.2;
  p.z = 0.3;
  f("Point", p);
  geometry_msgs::msg::Quaternion q;
  q.z = 0.7071067811865476;
  q.w = 0.7071067811865476;
  f("Quaternion", q);
  geometry_msgs::msg::Pose pose;
  pose.position = p;
  pose.orientation = q;
  f("Pose", pose);
  geometry_msgs::msg::Transform tf;
  tf.translation = v;
  tf.rotation = q;
  f("Transform", tf);
  geometry_msgs::msg::TransformStamped stamped;
  stamped.header = header(8, "world");
  stamped.child_frame_id = "camera_link";
  stamped.transform = tf;
  f("TransformStamped", stamped);
  tf2_msgs::msg::TFMessage tfs;
  tfs.transforms = {stamped, stamped};
  tfs.transforms[1].child_frame_id = "tool0";
  f("TFMessage", tfs);
  rosgraph_msgs::msg::Clock clock;
  clock.clock.sec = 42;
  clock.clock.nanosec = 17;
  f("Clock", clock);
  rcl_interfaces::msg::Log log;
  log.stamp.sec = 9;
  log.level = rcl_interfaces::msg::Log::WARN;
  log.name = "camera_driver";
  log.msg = "frame dropped";
  log.file = "driver.cpp";
  log.function = "on_frame";
  log.line = 123;
  f("Log", log);
}

}  // namespace

TEST(Ros2Interop, EveryStandardMessageCrossesBothWaysUnchanged) {
  Background peer(peer_command({"echo", "/ros2_in", "/ros2_out", "90"}), "ros2_peer");
  ASSERT_TRUE(peer.wait_for_text("ready", 20s)) << peer.output();
  Node node("interop", "/", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(node);
  std::vector<RoundTrip> trips;
  for_each_standard_message([&](const std::string& name, const auto& msg) { trips.push_back(round_trip(node, name, msg)); });
  ASSERT_EQ(trips.size(), 19u);
  const bool matched = ex.spin_until(
      [&] { return std::all_of(trips.begin(), trips.end(), [](const RoundTrip& t) { return t.matched(); }); }, 30s);
  for (const RoundTrip& t : trips) EXPECT_TRUE(t.matched()) << t.name << " did not match the peer's endpoints";
  ASSERT_TRUE(matched) << peer.output();
  for (RoundTrip& t : trips) t.publish();
  ex.spin_until([&] { return std::all_of(trips.begin(), trips.end(), [](const RoundTrip& t) { return t.arrived(); }); },
                30s);
  for (const RoundTrip& t : trips) {
    EXPECT_TRUE(t.arrived()) << t.name << ": nothing came back from the peer";
    EXPECT_TRUE(t.returned()) << t.name << ": came back different";
  }
  // Strings are UTF-8 bytes on the wire, counted in bytes, as rmw and Cyclone count them.
  std_msgs::msg::String utf8;
  utf8.data = "grüße, ROS 2 — ✓";
  RoundTrip text = round_trip(node, "String", utf8);
  ASSERT_TRUE(ex.spin_until([&] { return text.matched(); }, 20s));
  text.publish();
  ex.spin_until([&] { return text.returned(); }, 20s);
  EXPECT_TRUE(text.returned()) << "a UTF-8 string came back different";
  peer.stop(SIGTERM, 10s);
}

TEST(Ros2Interop, A2RosClientLoadsAndListsComponentsOfAGpipmContainer) {
  auto container = start_container("interop_container");
  ASSERT_TRUE(container);
  auto r = run_command(peer_command({"call-load", "/interop_container", "gpipm_system_tests", "gpipm_system_tests::Echo",
                             "echo_from_ros", "in:=/ros_echo/in", "out:=/ros_echo/out"}),
                       40s);
  EXPECT_EQ(r.exit_code, 0) << r.output << container->output();
  EXPECT_TRUE(contains(r.output, "loaded 1 /echo_from_ros")) << r.output;
  r = run_command(peer_command({"call-list", "/interop_container"}), 40s);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "node 1 /echo_from_ros")) << r.output;
  // A load the container refuses is a reply with the reason, not a silence.
  r = run_command(peer_command({"call-load", "/interop_container", "gpipm_system_tests", "gpipm_system_tests::Nope", "x"}), 40s);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "failed: ")) << r.output;
  // The graph: the peer reads the container and its component off ros_discovery_info, with their endpoints.
  r = run_command(peer_command({"nodes", "3"}), 40s);
  EXPECT_TRUE(contains(r.output, "node /interop_container (")) << r.output;
  EXPECT_TRUE(contains(r.output, "node /echo_from_ros (")) << r.output;
  EXPECT_EQ(container->stop(SIGINT, 10s), 0) << container->output();
}

TEST(Ros2Interop, GpipmCallsAServiceOfA2RosNodeAndSeesTheNode) {
  Background peer(peer_command({"serve-params", "60"}), "ros2_peer");
  ASSERT_TRUE(peer.wait_for_text("ready", 20s)) << peer.output();
  auto r = run_command({gpipm_exe(), "param", "get", "/ros2_peer", "rate"}, 30s);
  EXPECT_EQ(r.exit_code, 0) << r.output << peer.output();
  EXPECT_TRUE(contains(r.output, "rate: 0.25")) << r.output;
  // A name the node lacks comes back as "not set", which gpipm reports as an error.
  r = run_command({gpipm_exe(), "param", "get", "/ros2_peer", "nope"}, 30s);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "has no parameter 'nope'")) << r.output;
  r = run_command({gpipm_exe(), "node", "list"}, 30s);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "/ros2_peer\n")) << r.output;
  peer.stop(SIGTERM, 10s);
}

// Golden bytes from an independent serializer: Foxglove's ROS 2 CDR writer, with ROS 2 Jazzy's definitions,
// writes every standard message with the same values; gpipm's bytes must be the same, gpipm must read Foxglove's,
// and Foxglove's reader gpipm's.
TEST(Ros2Interop, CdrIsByteEqualToFoxglovesSerializerBothWays) {
  const std::string peers = npm_peers();
  if (peers.empty()) GTEST_SKIP() << "no npm peers in " << GPIPM_INTEROP_DIR << " (`./run test` runs npm ci there)";
  TempDir dir;
  ASSERT_FALSE(dir.path().empty());
  for_each_standard_message([&](const std::string& name, const auto& msg) {
    std::ofstream(dir.path() + "/" + name + ".gpipm.cdr", std::ios::binary) << cdr_of(msg);
  });
  const auto r = run_command({"node", peers + "/golden_cdr.mjs", dir.path()}, 60s);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::size_t same = 0;
  for (std::size_t at = r.output.find(": same "); at != std::string::npos; at = r.output.find(": same ", at + 1)) ++same;
  EXPECT_EQ(same, 19u) << r.output;
  for_each_standard_message([&](const std::string& name, const auto& msg) {
    using T = std::decay_t<decltype(msg)>;
    const std::string theirs = slurp(dir.path() + "/" + name + ".foxglove.cdr");
    T back;
    try {
      gpipm_interfaces::CdrReader in(theirs.data(), theirs.size(), MessageTraits<T>::type_name);
      MessageTraits<T>::from_cdr(in, back);
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << ": gpipm cannot read Foxglove's bytes: " << e.what();
      return;
    }
    EXPECT_TRUE(back == msg) << name << ": Foxglove's bytes read back as different values";
  });
}

// A gpipm recording as Foxglove reads it: @mcap/core opens it and every message of every channel decodes with the
// file's own ros2msg schema.
TEST(Ros2Interop, FoxgloveDecodesEveryMessageOfAGpipmRecording) {
  const std::string peers = npm_peers();
  if (peers.empty()) GTEST_SKIP() << "no npm peers in " << GPIPM_INTEROP_DIR << " (`./run test` runs npm ci there)";
  TempDir dir;
  const std::string bag = dir.path() + "/session.mcap";
  Background recorder({gpipm_exe(), "bag", "record", "-o", bag, "--regex", "^/interop_rec/"}, "recorder");
  Node node("interop_recorded", "/", quiet());
  std::vector<std::function<void()>> publish;
  std::vector<std::shared_ptr<void>> keep;
  std::size_t topics = 0;
  for_each_standard_message([&](const std::string& name, const auto& msg) {
    using T = std::decay_t<decltype(msg)>;
    // Latched: the recorder gets the sample whenever it finds the topic.
    auto pub = node.create_publisher<T>("/interop_rec/" + name, QoS::reliable(1).transient_local());
    pub->publish(msg);
    keep.push_back(pub);
    ++topics;
  });
  ASSERT_TRUE(recorder.wait_for_output(
      [&](const std::string& o) {
        std::size_t n = 0;
        for (std::size_t at = o.find("recording /interop_rec/"); at != std::string::npos;
             at = o.find("recording /interop_rec/", at + 1))
          ++n;
        return n >= topics;
      },
      30s))
      << recorder.output();
  ASSERT_TRUE(wait_until([&] { return recorded_messages(recorder.output()) >= topics; }, 20s,
                         "the recorder to take every topic's latched sample"))
      << recorder.output();
  EXPECT_EQ(recorder.stop(SIGINT, 20s), 0) << recorder.output();
  const auto r = run_command({"node", peers + "/read_mcap.mjs", bag}, 60s);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "profile ros2,")) << r.output;
  EXPECT_TRUE(contains(r.output, "/interop_rec/PointCloud2 [sensor_msgs/msg/PointCloud2]: 1 decoded")) << r.output;
  EXPECT_TRUE(contains(r.output, "/interop_rec/CameraInfo [sensor_msgs/msg/CameraInfo]: 1 decoded")) << r.output;
  EXPECT_TRUE(contains(r.output, "/interop_rec/TFMessage [tf2_msgs/msg/TFMessage]: 1 decoded")) << r.output;
  std::size_t decoded = 0;
  for (std::size_t at = r.output.find(": 1 decoded"); at != std::string::npos; at = r.output.find(": 1 decoded", at + 1))
    ++decoded;
  EXPECT_EQ(decoded, topics) << r.output;
}

namespace {

std::string shared_ros2_file(const std::string& name) {
  const char* d = std::getenv("GPIPM_DATA");
  const fs::path p = fs::path(d && *d ? d : "../shared/data") / "ros2" / name;
  return fs::exists(p) ? p.string() : std::string();
}

}  // namespace

// rosbag2's own recording of the talker demo, played by gpipm: a gpipm subscriber gets what the talker said.
TEST(Ros2Interop, ARosbag2RecordingPlaysIntoGpipm) {
  const std::string talker = shared_ros2_file("talker.mcap");
  if (talker.empty()) GTEST_SKIP() << "talker.mcap not found (set GPIPM_DATA to the shared data folder)";
  Node node("talker_listener", "/", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(node);
  std::vector<std::string> heard;
  auto sub = node.create_subscription<std_msgs::msg::String>("/topic", QoS::reliable(100),
                                                             [&](const std_msgs::msg::String& m) { heard.push_back(m.data); });
  Background play({gpipm_exe(), "bag", "play", talker, "--topic", "/topic", "--rate", "10", "--wait-for-subscribers",
                   "10"},
                  "play");
  ex.spin_until([&] { return heard.size() >= 10; }, 30s);
  ASSERT_EQ(heard.size(), 10u) << play.output();
  for (int i = 0; i < 10; ++i) EXPECT_EQ(heard[static_cast<std::size_t>(i)], "Hello, world! " + std::to_string(i));
  EXPECT_EQ(play.stop(SIGINT, 20s), 0) << play.output();
}

// A real RGB-D capture in rosbag2's layout (MoveIt's perception tutorial: a drink can standing on a floor), played
// into the table segmenter: the support plane is the floor, and the one object standing on it is the can, about
// 13.5 cm tall.
TEST(Ros2Interop, ARealCameraRecordingPlaysIntoThePerceptionComponents) {
  const std::string capture = shared_ros2_file("perception_tutorial.mcap");
  if (capture.empty()) GTEST_SKIP() << "perception_tutorial.mcap not found (set GPIPM_DATA to the shared data folder)";
  Background launch({gpipm_exe(), "launch", data_file("ros2_capture.launch.yaml"),
                     "params:=" + workspace_file("config/perception.params.yaml")},
                    "launch");
  Node node("capture_listener", "/", quiet());
  SingleThreadedExecutor ex;
  ex.add_node(node);
  std::vector<gpipm_interfaces::msg::SegmentedObjects> results;
  auto sub = node.create_subscription<gpipm_interfaces::msg::SegmentedObjects>(
      "/perception/objects", QoS::reliable(5),
      [&](const gpipm_interfaces::msg::SegmentedObjects& m) { results.push_back(m); });
  ASSERT_TRUE(ex.spin_until([&] { return sub->remote_publisher_count() > 0; }, 60s)) << launch.output();
  // The segmenter reads clouds best effort, as camera drivers offer them: a 9.8 MB sample can be lost on a busy
  // machine, so the one frame is played again until a result comes.
  Background play({gpipm_exe(), "bag", "play", capture, "--loop", "--rate", "2", "--wait-for-subscribers", "20"},
                  "play");
  ASSERT_TRUE(ex.spin_until([&] { return !results.empty(); }, 60s)) << launch.output() << play.output();
  play.stop(SIGINT, 20s);
  const auto& seg = results.front();
  EXPECT_EQ(seg.header.frame_id, "camera_rgb_optical_frame");
  // The floor: normal about (-0.06, -0.93, -0.37) in the camera's optical frame (shared/data/ros2/README.md).
  const double dot = std::abs(-0.06 * seg.table_plane.a - 0.93 * seg.table_plane.b - 0.37 * seg.table_plane.c);
  EXPECT_GT(dot, 0.98) << "plane " << seg.table_plane.a << " " << seg.table_plane.b << " " << seg.table_plane.c;
  // Besides the can, a patch of floor at the left edge and the door edge on the right stand out of the plane
  // (flat, or far wider than a can); exactly one object is can-shaped: 11.5-15.5 cm tall, 4-9 cm wide.
  std::string found;
  int cans = 0;
  for (const auto& o : seg.objects) {
    found += " [" + std::to_string(o.indices.size()) + " points, " + std::to_string(o.bbox.size.x) + " wide, " +
             std::to_string(o.height_above_table) + " high]";
    const bool can_shaped = o.height_above_table > 0.115 && o.height_above_table < 0.155 && o.bbox.size.x > 0.04 &&
                            o.bbox.size.x < 0.09 && o.bbox.size.y > 0.04 && o.bbox.size.y < 0.09;
    cans += can_shaped ? 1 : 0;
  }
  EXPECT_EQ(cans, 1) << "objects:" << found;
  EXPECT_EQ(launch.stop(SIGINT, 20s), 0) << launch.output();
}
