// discovery_peer N ID: announces ID on /peers (latched) and listens; exits 0 once it has heard N-1 other peers,
// 1 after the timeout (default 60 s), printing whom it heard.
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <std_msgs/msg/string.hpp>

#include <iostream>
#include <set>

namespace {
int run(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: discovery_peer N ID [TIMEOUT_S]\n";
    return 2;
  }
  const size_t n = std::stoul(argv[1]);
  const std::string id = argv[2];
  const double timeout = argc > 3 ? std::stod(argv[3]) : 60.0;
  gpipm::NodeOptions o;
  o.publish_logs = false;
  gpipm::Node node("peer_" + id, "/discovery", o);
  std::set<std::string> heard;
  auto sub = node.create_subscription<std_msgs::msg::String>(
      // Keep-last history is per instance, and this keyless topic has one: the depth must cover every writer.
      "/peers", gpipm::QoS::latched(100), [&](const std_msgs::msg::String& m) {
        if (m.data != id) heard.insert(m.data);
      });
  auto pub = node.create_publisher<std_msgs::msg::String>("/peers", gpipm::QoS::latched(1));
  std_msgs::msg::String me;
  me.data = id;
  pub->publish(me);
  gpipm::SingleThreadedExecutor ex;
  ex.add_node(node);
  const bool ok = ex.spin_until([&] { return heard.size() + 1 >= n; },
                                std::chrono::milliseconds(static_cast<int64_t>(timeout * 1000)));
  std::cout << "peer " << id << " heard " << heard.size() << " of " << n - 1 << std::endl;
  // Stay a little so that later peers still find this one's latched sample.
  ex.spin_until([] { return false; }, std::chrono::seconds(3));
  return ok ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "discovery_peer: " << e.what() << std::endl;
    return 1;
  }
}
