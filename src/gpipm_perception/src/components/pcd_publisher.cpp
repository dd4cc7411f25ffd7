// gpipm_perception::PcdPublisher: publishes a point cloud at a fixed rate on `cloud`, read from a PCD file
// (parameter `file`) or, when none is given, the built-in synthetic tabletop, so the demo needs no download.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>

#include "gpipm_perception/cloud_io.hpp"
#include "gpipm_perception/synthetic_tabletop.hpp"

namespace gpipm::perception {


class PcdPublisher : public gpipm::Node {
 public:
  explicit PcdPublisher(const gpipm::NodeOptions& options) : Node("pcd_publisher", options) {
    const auto file = declare_parameter<std::string>("file", "", "PCD file to publish; empty: synthetic tabletop");
    const double rate = declare_parameter<double>("rate", 10.0, "publishing rate in Hz");
    const auto frame = declare_parameter<std::string>("frame_id", "", "frame of the cloud; empty: keep the file's");
    const bool reliable = declare_parameter<bool>("reliable", true, "reliable (true) or sensor_data QoS (false)");
    const int64_t seed = declare_parameter<int64_t>("seed", 1, "seed of the synthetic tabletop");
    if (!(rate > 0 && rate <= 1000)) throw std::invalid_argument("parameter rate must be in (0, 1000] Hz");
    SyntheticTabletopOptions synthetic;
    synthetic.seed = static_cast<uint32_t>(seed);
    cloud_ = file.empty() ? make_synthetic_tabletop(synthetic) : load_pcd(file);
    if (!frame.empty()) cloud_.header.frame_id = frame;
    if (cloud_.header.frame_id.empty()) cloud_.header.frame_id = "camera_optical";
    pub_ = create_publisher<sensor_msgs::msg::PointCloud2>("cloud", reliable ? gpipm::QoS::reliable(2) : gpipm::QoS::sensor_data());
    timer_ = create_wall_timer(std::chrono::nanoseconds(static_cast<int64_t>(1e9 / rate)), [this] { tick(); });
    get_logger().info("publishing %s (%ux%u, %zu bytes) on %s at %.1f Hz",
                      file.empty() ? "the synthetic tabletop" : file.c_str(), cloud_.width, cloud_.height,
                      cloud_.data.size(), pub_->topic_name().c_str(), rate);
  }

 private:
  void tick() {
    auto m = std::make_shared<sensor_msgs::msg::PointCloud2>(cloud_);
    const auto [sec, nsec] = now().to_sec_nanosec();
    m->header.stamp.sec = sec;
    m->header.stamp.nanosec = nsec;
    pub_->publish(std::shared_ptr<const sensor_msgs::msg::PointCloud2>(std::move(m)));
  }

  sensor_msgs::msg::PointCloud2 cloud_;
  std::shared_ptr<gpipm::Publisher<sensor_msgs::msg::PointCloud2>> pub_;
  std::shared_ptr<gpipm::Timer> timer_;
};

}  // namespace gpipm::perception

GPIPM_REGISTER_COMPONENT_AS(gpipm_perception, PcdPublisher, gpipm::perception::PcdPublisher)
