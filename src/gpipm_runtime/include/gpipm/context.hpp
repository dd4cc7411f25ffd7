#pragma once
// One Context per process: the DDS participant, the intra-process manager, and the shutdown state that every
// executor watches. Domain id: GPIPM_DOMAIN_ID, else ROS_DOMAIN_ID, else 0. DDS configuration: CYCLONEDDS_URI when
// the user sets it, else the installed share/gpipm_runtime/cyclonedds.xml (loopback, large messages).
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gpipm/dds_entity.hpp"
#include "gpipm/ros_graph.hpp"

namespace gpipm {

class IntraProcessManager;

class Context {
 public:
  struct Options {
    int domain_id = -1;           // -1: from the environment
    std::string config_xml;       // empty: CYCLONEDDS_URI or the installed default
  };

  explicit Context(const Options& options);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // The process-wide context, created on first use.
  static std::shared_ptr<Context> default_context();

  dds_entity_t participant() const noexcept { return participant_.get(); }
  int domain_id() const noexcept { return domain_id_; }
  const std::string& config_source() const noexcept { return config_source_; }
  IntraProcessManager& intra_process() noexcept { return *intra_process_; }
  // This participant's nodes in the ROS 2 graph (ros_discovery_info).
  RosGraph& ros_graph() noexcept { return *ros_graph_; }
  // A string unique to this process (used as request/reply client id prefix).
  const std::string& process_id() const noexcept { return process_id_; }

  bool ok() const noexcept { return !shutdown_.load(); }
  // Ends every spin on this context; safe to call from any thread (not from a signal handler directly: use
  // install_signal_handlers()).
  void shutdown(const std::string& reason = "shutdown requested");
  const std::string& shutdown_reason() const;

  // Called on shutdown (executors use this to wake up). Returns an id for remove_on_shutdown.
  uint64_t on_shutdown(std::function<void()> callback);
  void remove_on_shutdown(uint64_t id);

 private:
  DdsEntity participant_;
  int domain_id_ = 0;
  std::string config_source_;
  std::string process_id_;
  std::unique_ptr<IntraProcessManager> intra_process_;
  std::unique_ptr<RosGraph> ros_graph_;
  std::atomic<bool> shutdown_{false};
  mutable std::mutex mutex_;
  std::string shutdown_reason_;
  uint64_t next_callback_id_ = 1;
  std::vector<std::pair<uint64_t, std::function<void()>>> shutdown_callbacks_;
};

// SIGINT and SIGTERM shut the default context down (handled on a helper thread, not in the signal handler).
void install_signal_handlers();

// The DDS domain id this process uses when none is given explicitly.
int domain_id_from_environment();

// The installed configuration file of a DDS profile: "loopback" (or empty) -> cyclonedds.xml, every process on
// this machine over loopback; "network" -> cyclonedds_network.xml, several hosts on one network (interface
// GPIPM_DDS_INTERFACE, multicast discovery). Throws std::invalid_argument for another name.
std::string dds_profile_file(const std::string& profile);

// The configuration file a process uses: GPIPM_DDS_CONFIG, else the installed file of GPIPM_DDS_PROFILE
// (loopback by default); empty if the loopback file is not installed. Throws for an unknown profile or a
// missing profile file.
std::string default_dds_config_path();

}  // namespace gpipm
