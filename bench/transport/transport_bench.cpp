// transport_bench ROLE [--option value ...]: gpipm's transport cost for 640x480 x/y/z/rgb clouds (4.9 MB).
//   intra  [--count N]                         intra-process handover latency, and a plain copy for reference
//   sub    [--seconds S] [--depth D|--keep-all] inter-process throughput, receiving side (start it first)
//   pub    [--seconds S] [--depth D|--keep-all] [--buffer-pool]
//                                              inter-process throughput, sends as fast as it can
//   pong   [--type cloud|string] [--seconds S]  echoes /bench/ping_<type> onto /bench/pong_<type>
//   ping   [--type cloud|string] [--count N]    round-trip latency against a pong process
// Human-readable lines go to stdout, and every figure also as "RESULT key=value" for run.sh to collect.
#include <gpipm/executor.hpp>
#include <gpipm/node.hpp>
#include <sensor_msgs/msg/point_cloud2.hpp>
#include <std_msgs/msg/string.hpp>

#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using sensor_msgs::msg::PointCloud2;
using sensor_msgs::msg::PointField;
using StringMsg = std_msgs::msg::String;

constexpr uint32_t kWidth = 640;
constexpr uint32_t kHeight = 480;
constexpr uint32_t kPointStep = 16;  // x y z rgb, float32 each

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// ---- command line -------------------------------------------------------------------------------------------

class Options {
 public:
  Options(int argc, char** argv, int first, const std::vector<std::string>& known) {
    for (int i = first; i < argc; ++i) {
      const std::string key = argv[i];
      if (std::find(known.begin(), known.end(), key) == known.end())
        throw std::invalid_argument("unknown option '" + key + "' (argument " + std::to_string(i) + ")");
      if (key == "--keep-all" || key == "--buffer-pool") {
        values_[key] = "1";
        continue;
      }
      if (i + 1 >= argc) throw std::invalid_argument("option '" + key + "' needs a value");
      values_[key] = argv[++i];
    }
  }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  std::string text(const std::string& key, const std::string& fallback) const {
    auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
  }
  double number(const std::string& key, double fallback) const {
    auto it = values_.find(key);
    if (it == values_.end()) return fallback;
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(it->second, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != it->second.size() || !(v >= 0))
      throw std::invalid_argument("option '" + key + "': '" + it->second + "' is not a non-negative number");
    return v;
  }

 private:
  std::map<std::string, std::string> values_;
};

gpipm::QoS throughput_qos(const Options& o) {
  if (o.has("--keep-all")) return gpipm::QoS::keep_all();
  const double depth = o.number("--depth", 8);
  if (depth < 1 || depth > 10000 || depth != std::floor(depth))
    throw std::invalid_argument("--depth must be an integer in 1..10000, got " + o.text("--depth", ""));
  return gpipm::QoS::reliable(static_cast<int32_t>(depth));
}

// ---- statistics ---------------------------------------------------------------------------------------------

struct Summary {
  size_t n = 0;
  double min = 0, median = 0, p90 = 0, p99 = 0, max = 0, mean = 0;
};

// Nearest-rank percentiles.
Summary summarize(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) { return v[std::min(v.size() - 1, static_cast<size_t>(std::ceil(p * v.size())) - 1)]; };
  s.n = v.size();
  s.min = v.front();
  s.max = v.back();
  s.median = rank(0.5);
  s.p90 = rank(0.9);
  s.p99 = rank(0.99);
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  return s;
}

void result(const std::string& key, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", value);
  std::cout << "RESULT " << key << "=" << buf << "\n";
}

void report(const std::string& label, const std::string& key, const Summary& s) {
  std::printf("%-44s n=%-6zu median %10.2f us  p90 %10.2f us  p99 %10.2f us  min %9.2f  max %10.2f\n",
              label.c_str(), s.n, s.median, s.p90, s.p99, s.min, s.max);
  std::fflush(stdout);
  result(key + "_median_us", s.median);
  result(key + "_p90_us", s.p90);
  result(key + "_p99_us", s.p99);
  result(key + "_n", static_cast<double>(s.n));
}

// ---- messages -----------------------------------------------------------------------------------------------

PointCloud2 make_cloud() {
  PointCloud2 c;
  c.header.frame_id = "camera_depth_optical_frame";
  c.height = kHeight;
  c.width = kWidth;
  const char* names[] = {"x", "y", "z", "rgb"};
  for (uint32_t i = 0; i < 4; ++i) {
    PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = PointField::FLOAT32;
    f.count = 1;
    c.fields.push_back(f);
  }
  c.point_step = kPointStep;
  c.row_step = kPointStep * kWidth;
  c.is_dense = true;
  c.data.resize(static_cast<size_t>(c.row_step) * kHeight);
  // Non-trivial content so that every page is really written (no zero pages shared by the kernel).
  for (size_t i = 0; i < c.data.size(); ++i) c.data[i] = static_cast<uint8_t>(i * 131u + 7u);
  return c;
}

StringMsg make_string() {
  StringMsg s;
  s.data.assign(100, 'x');
  return s;
}

// The sequence number travels in the message itself, so the receiver can count what went missing.
void set_seq(PointCloud2& m, uint32_t seq) { m.header.stamp.sec = static_cast<int32_t>(seq); }
uint32_t get_seq(const PointCloud2& m) { return static_cast<uint32_t>(m.header.stamp.sec); }
void set_seq(StringMsg& m, uint32_t seq) {
  char digits[11];
  std::snprintf(digits, sizeof digits, "%010u", seq);
  std::memcpy(&m.data[0], digits, 10);
}
uint32_t get_seq(const StringMsg& m) { return m.data.size() >= 10 ? std::stoul(m.data.substr(0, 10)) : 0; }
size_t payload_size(const PointCloud2& m) { return m.data.size(); }
size_t payload_size(const StringMsg& m) { return m.data.size(); }

gpipm::NodeOptions quiet_node() {
  gpipm::NodeOptions o;
  o.publish_logs = false;              // no /rosout traffic competing with the measurement
  o.start_parameter_services = false;  // no extra waitables in the executor
  return o;
}

void print_context() {
  auto ctx = gpipm::Context::default_context();
  std::printf("# domain %d, DDS configuration: %s\n", ctx->domain_id(), ctx->config_source().c_str());
}

// ---- intra-process ------------------------------------------------------------------------------------------

enum class IntraMode { SingleSameThread, SingleSpinThread, MultiSpinThread };

// Latencies in microseconds from just before publish() to the first line of the callback, one message in flight.
std::vector<double> measure_intra(IntraMode mode, size_t count, size_t warmup,
                                  const std::shared_ptr<const PointCloud2>& cloud, size_t& foreign_objects) {
  static int instance = 0;
  gpipm::Node node("intra_" + std::to_string(++instance), "/bench", quiet_node());
  std::atomic<int64_t> t_publish{0};
  std::mutex mutex;
  std::condition_variable delivered_cv;
  size_t delivered = 0;
  std::vector<double> latencies;
  latencies.reserve(count + warmup);
  foreign_objects = 0;

  auto sub = node.create_subscription<PointCloud2>(
      "intra_" + std::to_string(instance), gpipm::QoS::reliable(10),
      [&](const std::shared_ptr<const PointCloud2>& m) {
        const int64_t t = now_ns();
        std::lock_guard<std::mutex> lock(mutex);
        latencies.push_back((t - t_publish.load()) / 1e3);
        if (m.get() != cloud.get()) ++foreign_objects;  // a copy would show up here
        ++delivered;
        delivered_cv.notify_one();
      });
  auto pub = node.create_publisher<PointCloud2>("intra_" + std::to_string(instance), gpipm::QoS::reliable(10));

  auto wait_delivered = [&](size_t n) {
    std::unique_lock<std::mutex> lock(mutex);
    if (!delivered_cv.wait_for(lock, std::chrono::seconds(2), [&] { return delivered >= n; }))
      throw std::runtime_error("intra-process message " + std::to_string(n) + " was not delivered within 2 s");
  };

  if (mode == IntraMode::SingleSameThread) {
    gpipm::SingleThreadedExecutor exec;
    exec.add_node(node);
    exec.spin_once(std::chrono::milliseconds(10));  // let the executor attach the subscription
    for (size_t i = 0; i < count + warmup; ++i) {
      t_publish = now_ns();
      pub->publish(cloud);
      exec.spin_until([&] { return delivered > i; }, std::chrono::seconds(2));
      wait_delivered(i + 1);
    }
  } else {
    std::unique_ptr<gpipm::Executor> exec;
    if (mode == IntraMode::SingleSpinThread)
      exec = std::make_unique<gpipm::SingleThreadedExecutor>();
    else
      exec = std::make_unique<gpipm::MultiThreadedExecutor>(gpipm::Context::default_context(), 2);
    exec->add_node(node);
    std::thread spinner([&] { exec->spin(); });
    sleep_ms(50);  // the spinner attaches the subscription and parks in its wait
    try {
      for (size_t i = 0; i < count + warmup; ++i) {
        t_publish = now_ns();
        pub->publish(cloud);
        wait_delivered(i + 1);
      }
    } catch (...) {
      exec->cancel();
      spinner.join();
      throw;
    }
    exec->cancel();
    spinner.join();
  }
  std::lock_guard<std::mutex> lock(mutex);
  return std::vector<double>(latencies.begin() + static_cast<std::ptrdiff_t>(warmup), latencies.end());
}

int run_intra(const Options& o) {
  const size_t count = static_cast<size_t>(o.number("--count", 2000));
  const size_t warmup = 50;
  print_context();
  auto cloud = std::make_shared<const PointCloud2>(make_cloud());
  std::printf("# intra-process handover, one %zu-byte cloud in flight, %zu messages (+%zu warm-up) per case\n",
              cloud->data.size(), count, warmup);
  struct Case {
    IntraMode mode;
    const char* label;
    const char* key;
  };
  const Case cases[] = {
      {IntraMode::SingleSpinThread, "SingleThreadedExecutor (spin() in a thread)", "intra_single"},
      {IntraMode::MultiSpinThread, "MultiThreadedExecutor (2 threads)", "intra_multi"},
      {IntraMode::SingleSameThread, "SingleThreadedExecutor (publish+spin_once)", "intra_single_same_thread"},
  };
  for (const Case& c : cases) {
    size_t foreign = 0;
    const Summary s = summarize(measure_intra(c.mode, count, warmup, cloud, foreign));
    report(c.label, c.key, s);
    if (foreign != 0) {
      std::printf("ERROR: %zu callbacks received a different object than the published one (a copy)\n", foreign);
      return 1;
    }
  }

  // What a handover would cost if it copied. A full message copy (what publish(const T&) does: allocation + copy;
  // the fresh 4.9 MB block must be faulted in page by page unless malloc recycles one), and the bare memcpy into a
  // buffer that is already mapped, with the source hot in the cache (the same cloud again) and cold (16 different
  // clouds, 79 MB, more than the last-level cache, like a cloud that was just received or produced).
  std::vector<std::shared_ptr<const PointCloud2>> sources{cloud};
  for (int i = 1; i < 16; ++i) sources.push_back(std::make_shared<const PointCloud2>(make_cloud()));
  std::vector<double> message_copy, memcpy_hot, memcpy_cold;
  std::vector<uint8_t> target(cloud->data.size());
  uint64_t sink = 0;
  for (size_t i = 0; i < 200 + 10; ++i) {
    const int64_t t0 = now_ns();
    auto copy = std::make_shared<const PointCloud2>(*cloud);
    const int64_t t1 = now_ns();
    sink += copy->data[i * 4099 % copy->data.size()];
    copy.reset();
    const int64_t t2 = now_ns();
    std::memcpy(target.data(), cloud->data.data(), cloud->data.size());
    const int64_t t3 = now_ns();
    sink += target[i * 17];
    const int64_t t4 = now_ns();
    std::memcpy(target.data(), sources[i % sources.size()]->data.data(), target.size());
    const int64_t t5 = now_ns();
    sink += target[i * 31];
    if (i < 10) continue;
    message_copy.push_back((t1 - t0) / 1e3);
    memcpy_hot.push_back((t3 - t2) / 1e3);
    memcpy_cold.push_back((t5 - t4) / 1e3);
  }
  // The same copy into memory the kernel has to map first (a fresh anonymous mapping): what any copy costs when
  // malloc hands out a block it has just obtained from the kernel, as it does for large blocks it gave back.
  std::vector<double> fresh_copy;
  for (int i = 0; i < 40 + 2; ++i) {
    const int64_t t0 = now_ns();
    void* p = ::mmap(nullptr, cloud->data.size(), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::runtime_error("mmap of " + std::to_string(cloud->data.size()) + " bytes failed");
    std::memcpy(p, cloud->data.data(), cloud->data.size());
    const int64_t t1 = now_ns();
    sink += static_cast<const uint8_t*>(p)[i * 7];
    ::munmap(p, cloud->data.size());
    if (i >= 2) fresh_copy.push_back((t1 - t0) / 1e3);
  }
  report("reference: message copy (make_shared)", "copy_message", summarize(message_copy));
  report("reference: copy into freshly mapped memory", "copy_fresh", summarize(fresh_copy));
  report("reference: memcpy of the data, cache-hot", "copy_memcpy_hot", summarize(memcpy_hot));
  report("reference: memcpy of the data, cache-cold", "copy_memcpy_cold", summarize(memcpy_cold));
  if (sink == 42) std::printf("#\n");  // keeps the copies observable
  return 0;
}

// ---- inter-process throughput -------------------------------------------------------------------------------

int run_pub(const Options& o) {
  const double seconds = o.number("--seconds", 10);
  const gpipm::QoS qos = throughput_qos(o);
  print_context();
  gpipm::Node node("throughput_pub", "/bench", quiet_node());
  const bool pooled = o.has("--buffer-pool");
  auto pub = node.create_publisher<PointCloud2>("throughput", qos, gpipm::PublisherOptions{pooled});
  std::printf("# pub: QoS %s%s, waiting for the subscriber\n", qos.to_string().c_str(),
              pooled ? ", serializing into a buffer pool" : "");
  std::fflush(stdout);
  const int64_t wait_end = now_ns() + 30'000'000'000;
  while (pub->remote_subscription_count() < 1) {
    if (now_ns() > wait_end) throw std::runtime_error("pub: no subscriber matched /bench/throughput within 30 s");
    sleep_ms(5);
  }
  auto cloud = std::make_shared<PointCloud2>(make_cloud());
  uint64_t sent = 0, write_errors = 0;
  const int64_t t0 = now_ns();
  const int64_t end = t0 + static_cast<int64_t>(seconds * 1e9);
  uint32_t seq = 1;
  while (now_ns() < end) {
    // Nothing in this process holds the previous message: dds_write serialised it before publish() returned.
    set_seq(*cloud, seq);
    try {
      pub->publish(std::shared_ptr<const PointCloud2>(cloud));
      ++sent;
      ++seq;
    } catch (const std::exception& e) {
      // A reliable writer blocked longer than max_blocking_time (1 s): the reader did not keep up.
      if (++write_errors <= 3) std::printf("# pub: write failed: %s\n", e.what());
    }
  }
  const double elapsed = (now_ns() - t0) / 1e9;
  const dds_return_t acked = dds_wait_for_acks(pub->writer(), DDS_SECS(5));
  std::printf("# pub: sent %llu clouds in %.2f s (%.1f msg/s, %.1f MB/s), write errors %llu, all acked: %s\n",
              static_cast<unsigned long long>(sent), elapsed, sent / elapsed,
              sent * cloud->data.size() / elapsed / 1e6, static_cast<unsigned long long>(write_errors),
              acked == DDS_RETCODE_OK ? "yes" : "no");
  result("tp_pub_sent", static_cast<double>(sent));
  result("tp_pub_msgs_per_s", sent / elapsed);
  result("tp_pub_write_errors", static_cast<double>(write_errors));
  sleep_ms(200);
  return 0;
}

int run_sub(const Options& o) {
  const double seconds = o.number("--seconds", 10);
  const gpipm::QoS qos = throughput_qos(o);
  // Steady window: skip the first second after the first sample, stop before the publisher does.
  const int64_t warmup_ns = 1'000'000'000;
  const int64_t window_ns = static_cast<int64_t>(std::max(1.0, seconds - 2.5) * 1e9);
  print_context();
  gpipm::Node node("throughput_sub", "/bench", quiet_node());

  int64_t t_first = 0, t_last = 0, window_start = 0, window_end = 0, max_gap = 0;
  uint64_t total = 0, in_window = 0, window_bytes = 0, gaps = 0, out_of_order = 0;
  uint32_t last_seq = 0;
  auto sub = node.create_subscription<PointCloud2>(
      "throughput", qos, [&](const std::shared_ptr<const PointCloud2>& m) {
        const int64_t t = now_ns();
        if (total == 0) {
          t_first = t;
          window_start = t + warmup_ns;
          window_end = window_start + window_ns;
        }
        ++total;
        if (total > 1) max_gap = std::max(max_gap, t - t_last);
        t_last = t;
        const uint32_t seq = get_seq(*m);
        if (last_seq != 0) {
          if (seq > last_seq + 1) gaps += seq - last_seq - 1;
          if (seq <= last_seq) ++out_of_order;
        } else if (seq > 1) {
          gaps += seq - 1;  // the first ones never arrived
        }
        last_seq = std::max(last_seq, seq);
        if (t >= window_start && t < window_end) {
          ++in_window;
          window_bytes += m->data.size();
        }
      });
  std::printf("# sub: QoS %s, window %.1f s after a %.1f s warm-up\n", qos.to_string().c_str(), window_ns / 1e9,
              warmup_ns / 1e9);
  std::fflush(stdout);
  gpipm::SingleThreadedExecutor exec;
  exec.add_node(node);
  // Ends when the publisher has gone (after its run) or nothing arrived for 3 s; 30 s to get the first sample.
  bool seen_publisher = false;
  const int64_t t_start = now_ns();
  exec.spin_until(
      [&] {
        const int64_t t = now_ns();
        if (sub->remote_publisher_count() > 0) seen_publisher = true;
        if (total == 0) return t - t_start > 30'000'000'000;
        if (seen_publisher && sub->remote_publisher_count() == 0 && t > window_end) return true;
        return t - t_last > 3'000'000'000;
      },
      std::chrono::seconds(static_cast<int64_t>(seconds) + 60));
  if (total == 0) throw std::runtime_error("sub: nothing received on /bench/throughput");
  if (t_last < window_end)
    std::printf("WARNING: the stream ended %.2f s before the end of the window\n", (window_end - t_last) / 1e9);

  dds_sample_lost_status_t lost{};
  dds_sample_rejected_status_t rejected{};
  (void)dds_get_sample_lost_status(sub->reader(), &lost);
  (void)dds_get_sample_rejected_status(sub->reader(), &rejected);
  const double window_s = (std::min(window_end, t_last) - window_start) / 1e9;
  const double mbps = window_bytes / window_s / 1e6;
  const double msgs = in_window / window_s;
  std::printf("# sub: received %llu (window %llu in %.2f s), missing sequence numbers %llu, out of order %llu, "
              "subscription dropped_count %llu, DDS sample_lost %u, sample_rejected %u\n",
              static_cast<unsigned long long>(total), static_cast<unsigned long long>(in_window), window_s,
              static_cast<unsigned long long>(gaps), static_cast<unsigned long long>(out_of_order),
              static_cast<unsigned long long>(sub->dropped_count()), lost.total_count, rejected.total_count);
  std::printf("# sub: messages arrived during %.2f s, longest pause between two %.1f ms\n", (t_last - t_first) / 1e9,
              max_gap / 1e6);
  std::printf("throughput: %.1f MB/s = %.2f Gbit/s = %.1f msg/s\n", mbps, mbps * 8 / 1e3, msgs);
  result("tp_mbps", mbps);
  result("tp_gbps", mbps * 8 / 1e3);
  result("tp_msgs_per_s", msgs);
  result("tp_received", static_cast<double>(total));
  result("tp_missing", static_cast<double>(gaps));
  result("tp_out_of_order", static_cast<double>(out_of_order));
  result("tp_dropped", static_cast<double>(sub->dropped_count()));
  result("tp_dds_lost", lost.total_count);
  result("tp_dds_rejected", rejected.total_count);
  result("tp_max_gap_ms", max_gap / 1e6);
  return 0;
}

// ---- inter-process latency ----------------------------------------------------------------------------------

// Ping-pong keeps one sample in flight: reliable keep-last 1, like ddsperf's ping/pong.
const gpipm::QoS kPingPongQos = gpipm::QoS::reliable(1);

template <class T>
int run_pong(const Options& o, const std::string& type) {
  const double seconds = o.number("--seconds", 60);
  print_context();
  gpipm::Node node("pong_" + type, "/bench", quiet_node());
  auto pub = node.create_publisher<T>("pong_" + type, kPingPongQos);
  uint64_t echoed = 0;
  // Sends back the very object it received: no copy beyond the one DDS reception already made.
  auto sub = node.create_subscription<T>("ping_" + type, kPingPongQos, [&](const std::shared_ptr<const T>& m) {
    pub->publish(m);
    ++echoed;
  });
  gpipm::SingleThreadedExecutor exec;
  exec.add_node(node);
  bool seen_ping = false;
  exec.spin_until(
      [&] {
        if (sub->remote_publisher_count() > 0) seen_ping = true;
        return seen_ping && sub->remote_publisher_count() == 0;
      },
      std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000)));
  std::printf("# pong_%s: echoed %llu\n", type.c_str(), static_cast<unsigned long long>(echoed));
  return 0;
}

template <class T>
int run_ping(const Options& o, const std::string& type, T message) {
  const size_t count = static_cast<size_t>(o.number("--count", type == "cloud" ? 300 : 5000));
  const size_t warmup = type == "cloud" ? 20 : 200;
  print_context();
  gpipm::Node node("ping_" + type, "/bench", quiet_node());
  auto pub = node.create_publisher<T>("ping_" + type, kPingPongQos);
  uint32_t received_seq = 0;
  int64_t t_received = 0;
  auto sub = node.create_subscription<T>("pong_" + type, kPingPongQos, [&](const std::shared_ptr<const T>& m) {
    const int64_t t = now_ns();
    received_seq = get_seq(*m);
    t_received = t;
  });
  gpipm::SingleThreadedExecutor exec;
  exec.add_node(node);
  if (!exec.spin_until([&] { return pub->remote_subscription_count() > 0 && sub->remote_publisher_count() > 0; },
                       std::chrono::seconds(30)))
    throw std::runtime_error("ping_" + type + ": no pong process matched within 30 s");
  exec.spin_until([] { return false; }, std::chrono::milliseconds(300));  // the pong side finishes matching too

  auto msg = std::make_shared<T>(std::move(message));
  std::vector<double> latencies;
  size_t timeouts = 0;
  uint32_t seq = 0;
  for (size_t i = 0; i < count + warmup; ++i) {
    set_seq(*msg, ++seq);
    const int64_t t0 = now_ns();
    pub->publish(std::shared_ptr<const T>(msg));
    if (!exec.spin_until([&] { return received_seq == seq; }, std::chrono::seconds(2))) {
      ++timeouts;
      continue;
    }
    if (i >= warmup) latencies.push_back((t_received - t0) / 2e3);
  }
  const Summary s = summarize(latencies);
  report("ping-pong " + type + " (" + std::to_string(payload_size(*msg)) + " B), round trip / 2", "lat_" + type, s);
  result("lat_" + type + "_timeouts", static_cast<double>(timeouts));
  if (timeouts) std::printf("WARNING: %zu pings got no answer within 2 s\n", timeouts);
  return 0;
}

int run(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: transport_bench intra|pub|sub|ping|pong [--option value ...]\n";
    return 2;
  }
  const std::string role = argv[1];
  if (role == "intra") return run_intra(Options(argc, argv, 2, {"--count"}));
  if (role == "pub") return run_pub(Options(argc, argv, 2, {"--seconds", "--depth", "--keep-all", "--buffer-pool"}));
  if (role == "sub") return run_sub(Options(argc, argv, 2, {"--seconds", "--depth", "--keep-all"}));
  if (role == "ping" || role == "pong") {
    const Options o(argc, argv, 2, {"--type", "--count", "--seconds"});
    const std::string type = o.text("--type", "cloud");
    if (type != "cloud" && type != "string")
      throw std::invalid_argument("--type must be 'cloud' or 'string', got '" + type + "'");
    if (role == "pong") return type == "cloud" ? run_pong<PointCloud2>(o, type) : run_pong<StringMsg>(o, type);
    return type == "cloud" ? run_ping(o, type, make_cloud()) : run_ping(o, type, make_string());
  }
  std::cerr << "transport_bench: unknown role '" << role << "' (intra, pub, sub, ping, pong)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  // Line-buffered even into a file, so a run that is killed (timeout) still leaves what it measured.
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "transport_bench " << (argc > 1 ? argv[1] : "") << ": " << e.what() << std::endl;
    return 1;
  }
}
