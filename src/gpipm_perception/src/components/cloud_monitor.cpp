// gpipm_perception::CloudMonitor: reports the rate, size and age of the clouds it receives on `cloud`, every
// `report_period` seconds, as a log line and on ~/report.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <std_msgs/msg/string.hpp>

#include <cstdio>
#include <mutex>

#include "gpipm_perception/cloud_io.hpp"

namespace gpipm::perception {


class CloudMonitor : public gpipm::Node {
 public:
  explicit CloudMonitor(const gpipm::NodeOptions& options) : Node("cloud_monitor", options) {
    const double period = declare_parameter<double>("report_period", 1.0, "seconds between reports");
    validate_ = declare_parameter<bool>("validate", true, "check every cloud's sizes and count finite points");
    if (!(period > 0)) throw std::invalid_argument("parameter report_period must be positive");
    report_pub_ = create_publisher<std_msgs::msg::String>("~/report", gpipm::QoS::reliable(10));
    sub_ = create_subscription<sensor_msgs::msg::PointCloud2>("cloud", gpipm::QoS::reliable(2),
                                                 [this](const std::shared_ptr<const sensor_msgs::msg::PointCloud2>& c) { on(*c); });
    timer_ = create_wall_timer(std::chrono::nanoseconds(static_cast<int64_t>(period * 1e9)), [this] { report(); });
    window_start_ = gpipm::steady_now();
  }

 private:
  void on(const sensor_msgs::msg::PointCloud2& c) {
    size_t finite = c.width * c.height;
    if (validate_) {
      try {
        validate_cloud(c, "cloud on " + sub_->topic_name());
        finite = count_finite_points(c);
      } catch (const CloudError& e) {
        ++rejected_;
        get_logger().warn("rejected: %s", e.what());
        return;
      }
    }
    const double age = (gpipm::system_now() - gpipm::Time::from_sec_nanosec(c.header.stamp.sec, c.header.stamp.nanosec)).seconds();
    std::lock_guard<std::mutex> lock(mutex_);
    ++count_;
    ++total_;
    bytes_ += c.data.size();
    age_sum_ += age;
    last_points_ = finite;
    last_size_ = c.width * c.height;
  }

  void report() {
    std::lock_guard<std::mutex> lock(mutex_);
    const double dt = (gpipm::steady_now() - window_start_).seconds();
    char line[256];
    std::snprintf(line, sizeof line,
                  "%.1f clouds/s, %.1f MB/s, %zu of %zu points finite, mean age %.2f ms, %llu received, %llu rejected",
                  count_ / dt, bytes_ / dt / 1e6, last_points_, last_size_,
                  count_ ? 1e3 * age_sum_ / count_ : 0.0, static_cast<unsigned long long>(total_),
                  static_cast<unsigned long long>(rejected_));
    get_logger().info("%s", line);
    std_msgs::msg::String s;
    s.data = line;
    report_pub_->publish(std::move(s));
    count_ = 0;
    bytes_ = 0;
    age_sum_ = 0;
    window_start_ = gpipm::steady_now();
  }

  bool validate_ = true;
  std::mutex mutex_;
  uint64_t count_ = 0, total_ = 0, rejected_ = 0;
  double bytes_ = 0, age_sum_ = 0;
  size_t last_points_ = 0, last_size_ = 0;
  gpipm::Time window_start_;
  std::shared_ptr<gpipm::Publisher<std_msgs::msg::String>> report_pub_;
  std::shared_ptr<gpipm::Subscription<sensor_msgs::msg::PointCloud2>> sub_;
  std::shared_ptr<gpipm::Timer> timer_;
};

}  // namespace gpipm::perception

GPIPM_REGISTER_COMPONENT_AS(gpipm_perception, CloudMonitor, gpipm::perception::CloudMonitor)
