// gpipm_sim::RgbdSensor: the simulated RGB-D camera as a driver node. It renders the world it last received on
// `world` (the YAML the SimOperator publishes, latched) and publishes `points` (organized xyz+rgba cloud, camera
// frame), `image` (rgb8), `depth` (32FC1), `camera_info`, `ground_truth` (32SC1 object ids, for evaluation) and
// the camera's pose on /tf_static. It renders on each message on `trigger` (what the sorting coordinator sends
// when it wants an observation) and, when `rate` > 0, periodically. The camera is on the arm: a pose on
// `camera_pose` (world_T_camera, from the SimOperator's LOOK_AGAIN) is where the next frame is taken from; that
// frame is in `look_frame_id`, whose pose goes out on /tf at the frame's stamp; the frame after it is from home.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <gpipm/transforms.hpp>
#include <std_msgs/msg/string.hpp>

#include <mutex>
#include <optional>

#include "frame_messages.hpp"
#include "gpipm_sim/camera.hpp"
#include "gpipm_sim/world_yaml.hpp"

namespace gpipm::sim {

namespace sim = gpipm::sim;

class RgbdSensor : public gpipm::Node {
 public:
  explicit RgbdSensor(const gpipm::NodeOptions& options) : Node("rgbd_sensor", options) {
    const double rate = declare_parameter<double>("rate", 0.0, "frames per second; 0: only when triggered");
    distance_ = declare_parameter<double>("distance", 0.9, "camera distance from the table centre, metres");
    elevation_ = declare_parameter<double>("elevation", 50.0, "camera elevation above the table plane, degrees");
    azimuth_ = declare_parameter<double>("azimuth", 0.0, "camera azimuth around the table, degrees");
    const bool noise = declare_parameter<bool>("noise", true, "Kinect-like depth noise on (false: exact depth)");
    const int64_t seed = declare_parameter<int64_t>("seed", 1, "seed of the noise");
    frame_id_ = declare_parameter<std::string>("frame_id", "camera", "frame of the cloud and images");
    world_frame_ = declare_parameter<std::string>("world_frame", "world", "frame of the world (table) coordinates");
    look_frame_id_ = declare_parameter<std::string>("look_frame_id", "camera_look",
                                                    "frame of the cloud and images taken from a pose on camera_pose (on /tf at their stamp)");
    if (look_frame_id_.empty() || look_frame_id_ == frame_id_)
      throw std::invalid_argument("parameter look_frame_id must be a frame other than frame_id ('" + frame_id_ + "')");
    if (rate < 0 || rate > 60) throw std::invalid_argument("parameter rate must be in [0, 60] Hz");
    sim::DepthNoiseOptions noise_options;
    noise_options.enabled = noise;
    camera_.emplace(sim::CameraIntrinsics{}, Eigen::Isometry3d::Identity(), noise_options, static_cast<uint64_t>(seed));
    // Frames are megabytes, every cycle: serialized into pooled blocks, not a fresh block per frame.
    const gpipm::PublisherOptions frames{true};
    points_ = create_publisher<sensor_msgs::msg::PointCloud2>("points", gpipm::QoS::reliable(2), frames);
    image_ = create_publisher<sensor_msgs::msg::Image>("image", gpipm::QoS::reliable(2), frames);
    depth_ = create_publisher<sensor_msgs::msg::Image>("depth", gpipm::QoS::reliable(2), frames);
    ids_ = create_publisher<sensor_msgs::msg::Image>("ground_truth", gpipm::QoS::reliable(2), frames);
    info_ = create_publisher<sensor_msgs::msg::CameraInfo>("camera_info", gpipm::QoS::latched());
    tf_ = std::make_unique<gpipm::StaticTransformBroadcaster>(*this);
    moving_tf_ = std::make_unique<gpipm::TransformBroadcaster>(*this);
    pose_sub_ = create_subscription<geometry_msgs::msg::TransformStamped>(
        "camera_pose", gpipm::QoS::reliable(10), [this](const geometry_msgs::msg::TransformStamped& m) { on_pose(m); });
    world_sub_ = create_subscription<std_msgs::msg::String>("world", gpipm::QoS::latched(), [this](const std_msgs::msg::String& m) {
      on_world(m.data);
    });
    trigger_sub_ = create_subscription<std_msgs::msg::String>("trigger", gpipm::QoS::reliable(10),
                                                    [this](const std_msgs::msg::String&) { publish_frame(); });
    if (rate > 0)
      timer_ = create_wall_timer(std::chrono::nanoseconds(static_cast<int64_t>(1e9 / rate)), [this] { publish_frame(); });
  }

 private:
  void on_world(const std::string& yaml) {
    try {
      sim::World world = sim::parse_world(yaml, "topic " + world_sub_->topic_name());
      for (auto& object : world.objects) sim::prepare(object);
      const bool first = !world_;
      if (first || world.table.height != world_->table.height || world.table.size != world_->table.size) {
        home_ = sim::default_camera_pose(world.table, distance_, elevation_, azimuth_);
        camera_->set_pose(home_);
        announce_camera();
      }
      world_ = std::move(world);
    } catch (const std::exception& e) {
      get_logger().error("ignoring a world I cannot use: %s", e.what());
    }
  }

  void on_pose(const geometry_msgs::msg::TransformStamped& m) {
    try {
      next_pose_ = gpipm::from_msg(m).transform;
    } catch (const std::exception& e) {
      get_logger().error("ignoring a camera pose on %s: %s", pose_sub_->topic_name().c_str(), e.what());
    }
  }

  // The frame from a pose the arm moved the camera to: its pose on /tf at the frame's stamp, for the scene model.
  void announce_look(const std_msgs::msg::Header& h) {
    gpipm::StampedTransform t;
    t.parent = world_frame_;
    t.child = look_frame_id_;
    t.stamp = gpipm::Time::from_sec_nanosec(h.stamp.sec, h.stamp.nanosec);
    t.transform = *next_pose_;
    moving_tf_->send(t);
    get_logger().info("frame from the arm's look-again pose (%.2f, %.2f, %.2f) m in %s", t.transform.translation().x(),
                      t.transform.translation().y(), t.transform.translation().z(), look_frame_id_.c_str());
  }

  void announce_camera() {
    gpipm::StampedTransform t;
    t.parent = world_frame_;
    t.child = frame_id_;
    t.stamp = now();
    t.transform = camera_->pose();
    tf_->send(t);
    std_msgs::msg::Header h;
    h.frame_id = frame_id_;
    info_->publish(sim::messages::to_camera_info(camera_->intrinsics(), h));
  }

  void publish_frame() {
    if (!world_) {
      get_logger().warn("no world received on %s yet: nothing to render", world_sub_->topic_name().c_str());
      return;
    }
    std_msgs::msg::Header h;
    h.frame_id = next_pose_ ? look_frame_id_ : frame_id_;
    const auto [sec, nsec] = now().to_sec_nanosec();
    h.stamp.sec = sec;
    h.stamp.nanosec = nsec;
    if (next_pose_) announce_look(h);  // before the frame, so that its transform is there when the frame is fused
    camera_->set_pose(next_pose_ ? *next_pose_ : home_);
    next_pose_.reset();
    camera_->render(*world_, frame_);
    camera_->set_pose(home_);
    // The frame and its messages are the same buffers every time (loan()): megabytes not allocated again.
    publish_filled(*image_, [&](sensor_msgs::msg::Image& m) { sim::messages::to_colour_image(frame_, h, m); });
    publish_filled(*depth_, [&](sensor_msgs::msg::Image& m) { sim::messages::to_depth_image(frame_, h, m); });
    publish_filled(*ids_, [&](sensor_msgs::msg::Image& m) { sim::messages::to_id_image(frame_, h, m); });
    publish_filled(*points_, [&](sensor_msgs::msg::PointCloud2& m) { sim::messages::to_cloud(frame_, h, m); });
  }

  template <class T, class Fill>
  static void publish_filled(gpipm::Publisher<T>& publisher, Fill fill) {
    std::shared_ptr<T> m = publisher.loan();
    fill(*m);
    publisher.publish(std::shared_ptr<const T>(std::move(m)));
  }

  double distance_ = 0.9, elevation_ = 50, azimuth_ = 0;
  std::string frame_id_, world_frame_, look_frame_id_;
  Eigen::Isometry3d home_ = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> next_pose_;  // where the arm put the camera for the next frame
  std::optional<sim::RgbdCamera> camera_;
  std::optional<sim::World> world_;
  sim::RgbdFrame frame_;
  std::shared_ptr<gpipm::Publisher<sensor_msgs::msg::PointCloud2>> points_;
  std::shared_ptr<gpipm::Publisher<sensor_msgs::msg::Image>> image_, depth_, ids_;
  std::shared_ptr<gpipm::Publisher<sensor_msgs::msg::CameraInfo>> info_;
  std::unique_ptr<gpipm::StaticTransformBroadcaster> tf_;
  std::unique_ptr<gpipm::TransformBroadcaster> moving_tf_;
  std::shared_ptr<gpipm::Subscription<geometry_msgs::msg::TransformStamped>> pose_sub_;
  std::shared_ptr<gpipm::Subscription<std_msgs::msg::String>> world_sub_, trigger_sub_;
  std::shared_ptr<gpipm::Timer> timer_;
};

}  // namespace gpipm::sim

GPIPM_REGISTER_COMPONENT_AS(gpipm_sim, RgbdSensor, gpipm::sim::RgbdSensor)
