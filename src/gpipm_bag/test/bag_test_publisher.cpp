// A publisher for the recorder's system tests: publishes COUNT messages at RATE Hz (String "<seq>" or a
// 640x480 PointCloud2 whose bytes encode the sequence number), prints "published N" on stdout when the
// last one is written, then stays alive (writers keep their history) for --linger seconds.
//   bag_test_publisher --topic T --kind string|cloud --rate HZ --count N [--best-effort] [--latched]
//                      [--wait-subscribers K] [--linger S]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>

#include "gpipm/dds_error.hpp"
#include "gpipm/node.hpp"
#include "gpipm/publisher.hpp"
#include "sensor_msgs/msg/point_cloud2.hpp"
#include "std_msgs/msg/string.hpp"


// A 640x480 xyz+rgb cloud with a depth camera's content (a noisy table plane with a bump), so that
// compression sees realistic bytes, not zeros.
sensor_msgs::msg::PointCloud2 camera_like_cloud() {
  sensor_msgs::msg::PointCloud2 m;
  m.header.frame_id = "camera";
  m.height = 480;
  m.width = 640;
  m.point_step = 16;
  m.row_step = 640 * 16;
  m.is_dense = true;
  for (const char* f : {"x", "y", "z", "rgb"}) {
    sensor_msgs::msg::PointField pf;
    pf.name = f;
    pf.offset = static_cast<uint32_t>(4 * m.fields.size());
    pf.datatype = 7;
    pf.count = 1;
    m.fields.push_back(pf);
  }
  m.data.resize(size_t{m.row_step} * m.height);
  uint32_t state = 12345;
  for (uint32_t v = 0; v < 480; ++v)
    for (uint32_t u = 0; u < 640; ++u) {
      state = state * 1664525u + 1013904223u;
      const float noise = (static_cast<float>(state >> 8) / 16777216.0f - 0.5f) * 0.004f;
      const float du = (u - 320.0f) / 525.0f, dv = (v - 240.0f) / 525.0f;
      const float bump = (du * du + dv * dv < 0.01f) ? -0.08f : 0.0f;
      const float z = 0.9f + 0.3f * dv + bump + noise;
      const float xyz[3] = {du * z, dv * z, z};
      const uint32_t rgb = (uint32_t(100 + u % 50) << 16) | (uint32_t(90 + v % 40) << 8) | 60u;
      unsigned char* p = &m.data[(size_t{v} * 640 + u) * 16];
      std::memcpy(p, xyz, 12);
      std::memcpy(p + 12, &rgb, 4);
    }
  return m;
}

int main(int argc, char** argv) {
  std::string topic = "/chatter", kind = "string";
  double rate = 100, linger = 5;
  long count = 100, wait_subscribers = 1;
  bool best_effort = false, latched = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--topic") topic = next();
    else if (a == "--kind") kind = next();
    else if (a == "--rate") rate = std::stod(next());
    else if (a == "--count") count = std::stol(next());
    else if (a == "--linger") linger = std::stod(next());
    else if (a == "--wait-subscribers") wait_subscribers = std::stol(next());
    else if (a == "--best-effort") best_effort = true;
    else if (a == "--latched") latched = true;
    else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  gpipm::QoS qos = latched ? gpipm::QoS::latched(static_cast<int32_t>(count)) : gpipm::QoS::keep_all();
  if (best_effort) qos = gpipm::QoS::sensor_data().keep_last(1000);
  gpipm::Node node("bag_test_publisher_" + std::to_string(::getpid()));
  auto strings = kind == "string" ? node.create_publisher<std_msgs::msg::String>(topic, qos) : nullptr;
  auto clouds = kind == "cloud" ? node.create_publisher<sensor_msgs::msg::PointCloud2>(topic, qos) : nullptr;
  if (!strings && !clouds) {
    std::fprintf(stderr, "--kind must be string or cloud\n");
    return 2;
  }
  if (wait_subscribers > 0) {
    const bool matched = strings ? strings->wait_for_subscriptions(wait_subscribers, std::chrono::seconds(20))
                                 : clouds->wait_for_subscriptions(wait_subscribers, std::chrono::seconds(20));
    if (!matched) {
      std::fprintf(stderr, "no subscriber matched %s within 20 s\n", topic.c_str());
      return 1;
    }
  }
  const sensor_msgs::msg::PointCloud2 cloud_template = clouds ? camera_like_cloud() : sensor_msgs::msg::PointCloud2{};
  std::printf("matched\n");
  std::fflush(stdout);
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate));
  long blocked = 0;
  const auto started = std::chrono::steady_clock::now();
  auto next = started;
  for (long seq = 0; seq < count; ++seq) {
    if (strings) {
      std_msgs::msg::String m;
      m.data = std::to_string(seq);
      strings->publish(std::move(m));
    } else {
      auto m = std::make_shared<sensor_msgs::msg::PointCloud2>(cloud_template);
      m->header.stamp.sec = static_cast<int32_t>(seq);
      for (size_t i = 0; i + 8 <= m->data.size(); i += 4096) std::memcpy(&m->data[i], &seq, sizeof seq);
      // A reliable writer whose readers fall behind blocks; past its blocking time the write fails.
      // Retrying keeps every cloud (the recorder's backpressure shows as a lower achieved rate).
      for (std::shared_ptr<const sensor_msgs::msg::PointCloud2> shared(std::move(m));;) {
        try {
          clouds->publish(shared);
          break;
        } catch (const gpipm::DdsError& e) {
          if (e.code() != DDS_RETCODE_TIMEOUT) throw;
          ++blocked;
        }
      }
    }
    next += period;
    std::this_thread::sleep_until(next);
  }
  std::printf("published %ld in %.3f s\n", count,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
  if (blocked) std::printf("writes blocked past the reliability timeout: %ld\n", blocked);
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::duration<double>(linger));
  return 0;
}
