#pragma once
// Loading the plan's composable nodes into their containers over request/reply, beside the launcher's monitor loop
// so that output keeps flowing while components construct; and loading them again into a respawned container.
#include <atomic>
#include <chrono>
#include <list>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include <gpipm/context.hpp>
#include <gpipm/graph.hpp>

#include "gpipm_container/launch_description.hpp"
#include "launch_output.hpp"

namespace gpipm::launch {

class ComponentLoading {
 public:
  ComponentLoading(const LaunchPlan& plan, std::chrono::milliseconds container_timeout,
                   std::chrono::milliseconds load_timeout, LaunchOutput& out);
  ~ComponentLoading();  // stops and joins every loader
  ComponentLoading(const ComponentLoading&) = delete;
  ComponentLoading& operator=(const ComponentLoading&) = delete;

  // Loads every container's components, in a thread (nothing to do when no container has any).
  void start();
  // Before a container with components is started again: what offers its load service now (the dead process stays
  // in discovery until its lease runs out, so the new one is told apart by its participant).
  std::set<std::string> load_participants(const ContainerSpec& c);
  // After it was started again: loads its components once a participant not in `stale` offers the service.
  void reload(const ContainerSpec& c, int restart, std::set<std::string> stale);
  bool failed() const { return failed_; }
  // Ends pending waits and calls, and joins the threads.
  void stop();

 private:
  struct Joiner {
    std::thread t;
    ~Joiner() {
      if (t.joinable()) t.join();
    }
  };
  bool load_components(const std::shared_ptr<Context>& ctx, const ContainerSpec& c);
  bool wait_for_fresh_service(GraphView& view, const ContainerSpec& c, const std::set<std::string>& stale);
  void report_failure(const std::string& what);

  const LaunchPlan& plan_;
  std::chrono::milliseconds container_timeout_, load_timeout_;
  LaunchOutput& out_;
  std::atomic<bool> failed_{false};
  std::atomic<bool> stopping_{false};
  std::mutex ctx_mutex_;
  std::shared_ptr<Context> loader_context_;  // created by the loader; shut down at the end to end its waits
  std::unique_ptr<GraphView> graph_;
  Joiner loader_;
  std::list<Joiner> reloaders_;
};

// The request/reply service a container loads components through.
std::string load_service_name(const ContainerSpec& c);

}  // namespace gpipm::launch
