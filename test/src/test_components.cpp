// Components for the system tests: one whose constructor throws, one that kills its process, one that echoes.
#include <gpipm/component.hpp>
#include <gpipm/node.hpp>
#include <std_msgs/msg/string.hpp>

#include <cstdlib>

namespace gpipm_system_tests {


class Thrower : public gpipm::Node {
 public:
  explicit Thrower(const gpipm::NodeOptions& o) : Node("thrower", o) {
    throw std::runtime_error("Thrower refuses to start (on purpose)");
  }
};

class Crasher : public gpipm::Node {
 public:
  explicit Crasher(const gpipm::NodeOptions& o) : Node("crasher", o) {
    const double after = declare_parameter<double>("crash_after", 0.5, "seconds until the process aborts");
    get_logger().info("will abort in %.2f s", after);
    timer_ = create_wall_timer(std::chrono::nanoseconds(static_cast<int64_t>(after * 1e9)), [this] {
      get_logger().error("crashing now (on purpose)");
      std::abort();
    });
  }

 private:
  std::shared_ptr<gpipm::Timer> timer_;
};

// Republishes what arrives on `in` to `out`, prefixed with its parameter `prefix`.
class Echo : public gpipm::Node {
 public:
  explicit Echo(const gpipm::NodeOptions& o) : Node("echo", o) {
    prefix_ = declare_parameter<std::string>("prefix", "echo:", "text put before each message");
    pub_ = create_publisher<std_msgs::msg::String>("out", gpipm::QoS::reliable(100));
    sub_ = create_subscription<std_msgs::msg::String>("in", gpipm::QoS::reliable(100), [this](const std_msgs::msg::String& m) {
      std_msgs::msg::String r;
      r.data = prefix_ + m.data;
      pub_->publish(std::move(r));
    });
  }

 private:
  std::string prefix_;
  std::shared_ptr<gpipm::Publisher<std_msgs::msg::String>> pub_;
  std::shared_ptr<gpipm::Subscription<std_msgs::msg::String>> sub_;
};

}  // namespace gpipm_system_tests

GPIPM_REGISTER_COMPONENT(gpipm_system_tests, Thrower)
GPIPM_REGISTER_COMPONENT(gpipm_system_tests, Crasher)
GPIPM_REGISTER_COMPONENT(gpipm_system_tests, Echo)
