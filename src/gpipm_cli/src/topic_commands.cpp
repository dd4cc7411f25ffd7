// topic list / echo / hz: type-agnostic through the interfaces' type registry (every gpipm message type is known
// to this binary; the type of a topic comes from discovery).
#include <gpipm/dds_error.hpp>
#include <gpipm/dds_topic.hpp>
#include <gpipm/graph.hpp>
#include <gpipm/qos.hpp>
#include <gpipm/raw_cdr_type.hpp>
#include <gpipm_interfaces/cdr_reader.hpp>
#include <gpipm_interfaces/type_names.hpp>
#include <gpipm_interfaces/type_support.hpp>

#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "cli.hpp"

namespace gpipm::cli {

namespace {

struct TopicReader {
  const gpipm_interfaces::TypeSupport* type = nullptr;
  DdsEntity topic, reader, waitset, condition;
};

// Waits for the topic to appear, then subscribes with QoS every publisher can serve (reliable only if all are).
TopicReader open_topic(const std::string& name, std::chrono::milliseconds timeout) {
  auto ctx = Context::default_context();
  GraphView graph(ctx);
  const auto end = std::chrono::steady_clock::now() + timeout;
  std::vector<GraphEndpoint> pubs;
  std::string type_name;
  while (std::chrono::steady_clock::now() < end && ctx->ok()) {
    pubs.clear();
    for (auto& e : graph.endpoints())
      if (e.is_publication && e.kind == NameKind::Topic && e.name == name) pubs.push_back(e);
    if (!pubs.empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (pubs.empty()) {
    // Stopped by Ctrl-C or by the timeout: say which, and how long it really waited.
    const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(
        std::chrono::steady_clock::now() - (end - timeout));
    throw std::runtime_error("no publisher on topic '" + name + "' (" +
                             (ctx->ok() ? "waited " : "interrupted after ") + std::to_string(waited.count()) +
                             " ms); see `gpipm topic list`");
  }
  type_name = pubs.front().type_name;
  TopicReader r;
  r.type = gpipm_interfaces::find_type(type_name);
  if (r.type == nullptr) throw std::runtime_error("topic '" + name + "' has type '" + type_name +
                                                  "', which this gpipm build does not know");
  QoS qos = QoS::reliable(100);
  if (std::any_of(pubs.begin(), pubs.end(), [](auto& p) { return !p.reliable; })) qos.best_effort();
  if (std::all_of(pubs.begin(), pubs.end(), [](auto& p) { return p.transient_local; })) qos.transient_local();
  r.topic = create_dds_topic(*ctx, name, NameKind::Topic, r.type->type_name, nullptr);
  auto q = to_dds_qos(qos);
  r.reader = DdsEntity(dds_check_entity(dds_create_reader(ctx->participant(), r.topic.get(), q.get(), nullptr),
                                        "creating reader for " + name));
  r.waitset = DdsEntity(dds_check_entity(dds_create_waitset(ctx->participant()), "creating waitset"));
  r.condition = DdsEntity(dds_check_entity(dds_create_readcondition(r.reader.get(), DDS_ANY_STATE), "read condition"));
  dds_check(dds_waitset_attach(r.waitset.get(), r.condition.get(), 0), "attaching read condition");
  return r;
}

// Takes whatever is there, calling f(bytes, size) with each valid sample's CDR (encapsulation header first);
// waits up to `wait` when nothing is.
template <class F>
void take_samples(TopicReader& r, std::chrono::milliseconds wait, F&& f) {
  dds_attach_t x;
  (void)dds_waitset_wait(r.waitset.get(), &x, 1, std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count());
  for (;;) {
    ddsi_serdata* samples[16] = {nullptr};
    dds_sample_info_t infos[16];
    const dds_return_t n = dds_takecdr(r.reader.get(), samples, 16, infos, DDS_ANY_STATE);
    if (n <= 0) return;
    struct Release {
      ddsi_serdata** s;
      dds_return_t n;
      ~Release() { for (dds_return_t i = 0; i < n; ++i) ddsi_serdata_unref(s[i]); }
    } release{samples, n};
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      std::size_t size = 0;
      const unsigned char* bytes = raw_cdr_bytes(samples[i], &size);
      f(bytes, size);
    }
    if (n < 16) return;
  }
}

}  // namespace

int topic_list(Args& args) {
  const bool with_types = args.flag("-t") || args.flag("--show-types");
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(args.number("--timeout", 1.5) * 1000));
  (void)args.positionals();
  GraphView graph;
  graph.endpoints_after(timeout);
  for (const auto& [name, type] : graph.topics()) {
    std::cout << name;
    if (with_types) std::cout << " [" << gpipm_interfaces::ros_type_name(type) << "]";  // as `ros2 topic list -t`
    std::cout << "\n";
  }
  return 0;
}

int topic_echo(Args& args) {
  const long count = static_cast<long>(args.number("--count", 0));
  const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(args.number("--timeout", 10) * 1000));
  gpipm_interfaces::YamlOptions yaml;
  yaml.max_array_elements = static_cast<size_t>(args.number("--max-array", 16));
  auto words = args.positionals();
  if (words.size() != 1) throw UsageError("expected one TOPIC");
  install_signal_handlers();
  auto ctx = Context::default_context();
  TopicReader r = open_topic(words[0], timeout);
  long printed = 0;
  while (ctx->ok() && (count == 0 || printed < count)) {
    take_samples(r, std::chrono::milliseconds(200), [&](const void* bytes, std::size_t size) {
      if (count != 0 && printed >= count) return;
      try {
        std::cout << r.type->cdr_to_yaml(bytes, size, yaml) << "---\n";
      } catch (const gpipm_interfaces::CdrError& e) {
        std::cerr << "skipping a sample that does not decode as " << r.type->ros_type_name << ": " << e.what() << "\n";
        return;
      }
      ++printed;
    });
    std::cout.flush();
  }
  return 0;
}

int topic_hz(Args& args) {
  const size_t window = static_cast<size_t>(args.number("--window", 1000));
  const double duration = args.number("--duration", 0);
  auto words = args.positionals();
  if (words.size() != 1) throw UsageError("expected one TOPIC");
  install_signal_handlers();
  auto ctx = Context::default_context();
  TopicReader r = open_topic(words[0], std::chrono::seconds(10));
  std::vector<double> stamps;
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  auto seconds_since = [](auto t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  while (ctx->ok() && (duration <= 0 || seconds_since(start) < duration)) {
    take_samples(r, std::chrono::milliseconds(100), [&](const void*, std::size_t) {
      stamps.push_back(seconds_since(start));
      if (stamps.size() > window) stamps.erase(stamps.begin());
    });
    if (seconds_since(last_report) >= 1.0) {
      last_report = std::chrono::steady_clock::now();
      if (stamps.size() < 2) {
        std::cout << "no new messages\n";
        continue;
      }
      std::vector<double> d;
      for (size_t i = 1; i < stamps.size(); ++i) d.push_back(stamps[i] - stamps[i - 1]);
      double mean = 0, var = 0;
      for (double v : d) mean += v;
      mean /= static_cast<double>(d.size());
      for (double v : d) var += (v - mean) * (v - mean);
      var /= static_cast<double>(d.size());
      std::printf("average rate: %.3f\n\tmin: %.3fs max: %.3fs std dev: %.5fs window: %zu\n", 1.0 / mean,
                  *std::min_element(d.begin(), d.end()), *std::max_element(d.begin(), d.end()), std::sqrt(var),
                  stamps.size());
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace gpipm::cli
