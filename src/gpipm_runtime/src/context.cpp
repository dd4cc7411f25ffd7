#include "gpipm/context.hpp"

#include <malloc.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "gpipm/dds_error.hpp"
#include "gpipm/intra_process.hpp"
#include "gpipm/security.hpp"
#include "gpipm/signal_pipe.hpp"

#ifndef GPIPM_RUNTIME_INSTALL_SHARE
#define GPIPM_RUNTIME_INSTALL_SHARE ""
#endif

namespace gpipm {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read DDS configuration '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool file_exists(const std::string& path) { return ::access(path.c_str(), R_OK) == 0; }

// glibc serves blocks of a point cloud's size (megabytes) with mmap and gives them back to the kernel on free, so
// every received cloud faults its pages in again: measured here at 13-17 ms per 4.9 MB block against 0.1-0.4 ms
// for the copy itself (bench/transport). Keeping large blocks in the heap makes inter-process clouds ~18x faster.
// Skipped when the user tunes malloc themselves, or sets GPIPM_MALLOC_TUNING=0.
void tune_malloc_for_large_messages() {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* opt_out = std::getenv("GPIPM_MALLOC_TUNING");
    if (opt_out != nullptr && std::string(opt_out) == "0") return;
    for (const char* v : {"GLIBC_TUNABLES", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_"})
      if (std::getenv(v) != nullptr) return;
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 128 << 20);
  });
}

}  // namespace

int domain_id_from_environment() {
  for (const char* var : {"GPIPM_DOMAIN_ID", "ROS_DOMAIN_ID"}) {
    const char* v = std::getenv(var);
    if (v == nullptr || *v == '\0') continue;
    char* end = nullptr;
    const long id = std::strtol(v, &end, 10);
    if (*end != '\0' || id < 0 || id > 232)
      throw std::invalid_argument(std::string(var) + "='" + v + "' is not a DDS domain id (0..232)");
    return static_cast<int>(id);
  }
  return 0;
}

std::string dds_profile_file(const std::string& profile) {
  if (profile.empty() || profile == "loopback") return "cyclonedds.xml";
  if (profile == "network") return "cyclonedds_network.xml";
  throw std::invalid_argument("GPIPM_DDS_PROFILE='" + profile +
                              "' is not a DDS profile: use loopback (one machine) or network (several hosts)");
}

std::string default_dds_config_path() {
  if (const char* p = std::getenv("GPIPM_DDS_CONFIG"); p != nullptr && *p != '\0') return p;
  const char* profile = std::getenv("GPIPM_DDS_PROFILE");
  const std::string file = dds_profile_file(profile != nullptr ? profile : "");
  const std::string installed = std::string(GPIPM_RUNTIME_INSTALL_SHARE) + "/" + file;
  if (file_exists(installed)) return installed;
  if (file != "cyclonedds.xml") throw std::runtime_error("DDS profile file " + installed + " is missing");
  return {};
}

Context::Context(const Options& options) : intra_process_(std::make_unique<IntraProcessManager>()) {
  tune_malloc_for_large_messages();  // before DDS allocates its receive buffers
  domain_id_ = options.domain_id >= 0 ? options.domain_id : domain_id_from_environment();
  std::string xml = options.config_xml;
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (xml.empty() && (uri == nullptr || *uri == '\0')) {
    const std::string path = default_dds_config_path();
    if (!path.empty()) {
      xml = read_file(path);
      config_source_ = path;
    } else {
      config_source_ = "Cyclone DDS defaults";
    }
  } else if (xml.empty()) {
    config_source_ = std::string("CYCLONEDDS_URI=") + uri;
  } else {
    config_source_ = "explicit configuration";
  }
  // With a keystore in the environment the participant authenticates, is access-controlled and encrypts.
  const auto security = security_from_environment();
  std::unique_ptr<dds_qos_t, decltype(&dds_delete_qos)> qos(dds_create_qos(), &dds_delete_qos);
  if (security) {
    add_security_properties(qos.get(), *security);  // checks the files first, before any DDS entity exists
    // Cyclone 0.10.2 (Debian 12) aborts creating a topic of a secure participant when topic discovery endpoints
    // are on, so a later fragment turns them off (the recorder discovers through publications, not topics).
    if (xml.empty() && uri != nullptr && *uri != '\0') xml = uri;
    xml += ",<CycloneDDS><Domain Id=\"any\"><Discovery><EnableTopicDiscoveryEndpoints>false"
           "</EnableTopicDiscoveryEndpoints></Discovery></Domain></CycloneDDS>";
  }
  if (!xml.empty()) {
    // An explicit domain with our configuration; with CYCLONEDDS_URI set, Cyclone reads it itself.
    const dds_entity_t d = dds_create_domain(static_cast<dds_domainid_t>(domain_id_), xml.c_str());
    if (d < 0 && d != DDS_RETCODE_PRECONDITION_NOT_MET)  // already created in this process: reuse it
      dds_check(d, "creating DDS domain " + std::to_string(domain_id_) + " with configuration " + config_source_);
    // The domain is deliberately not owned: it must outlive every participant of the process.
  }
  if (security) {
    config_source_ += ", DDS Security enclave '" + security->enclave + "' of " + security->keystore;
  }
  // As rmw_cyclonedds: the ROS 2 security enclave in the participant's user data ("enclave=/;" without security).
  const std::string user_data = "enclave=/" + (security ? security->enclave : std::string()) + ";";
  dds_qset_userdata(qos.get(), user_data.data(), user_data.size());
  participant_ = DdsEntity(dds_check_entity(
      dds_create_participant(static_cast<dds_domainid_t>(domain_id_), qos.get(), nullptr),
      "creating DDS participant on domain " + std::to_string(domain_id_) + " (configuration: " + config_source_ +
          ")"));
  ros_graph_ = std::make_unique<RosGraph>(participant_.get());
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  process_id_ = std::string(host) + "/" + std::to_string(::getpid()) + "/" +
                std::to_string(reinterpret_cast<uintptr_t>(this) & 0xffffff);
}

Context::~Context() {
  shutdown("context destroyed");
  participant_.reset();
}

std::shared_ptr<Context> Context::default_context() {
  static std::mutex m;
  static std::shared_ptr<Context> instance;
  std::lock_guard<std::mutex> lock(m);
  if (!instance) instance = std::make_shared<Context>(Options{});
  return instance;
}

void Context::shutdown(const std::string& reason) {
  std::vector<std::function<void()>> callbacks;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (shutdown_.exchange(true)) return;
    shutdown_reason_ = reason;
    for (auto& [id, cb] : shutdown_callbacks_) callbacks.push_back(cb);
  }
  for (auto& cb : callbacks) cb();
}

const std::string& Context::shutdown_reason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return shutdown_reason_;
}

uint64_t Context::on_shutdown(std::function<void()> callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  const uint64_t id = next_callback_id_++;
  shutdown_callbacks_.emplace_back(id, std::move(callback));
  return id;
}

void Context::remove_on_shutdown(uint64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = shutdown_callbacks_.begin(); it != shutdown_callbacks_.end(); ++it) {
    if (it->first == id) {
      shutdown_callbacks_.erase(it);
      return;
    }
  }
}

void install_signal_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    SignalPipe& pipe = SignalPipe::instance();
    // The watcher thread turns the async signal into an ordinary shutdown call.
    std::thread([&pipe] {
      for (;;) {
        const int s = pipe.wait();
        if (s == 0) return;
        Context::default_context()->shutdown(s == SIGINT ? "SIGINT received" : "SIGTERM received");
      }
    }).detach();
  });
}

}  // namespace gpipm
