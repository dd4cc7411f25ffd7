#include "gpipm_container/launcher.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <list>
#include <optional>
#include <set>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include <gpipm/context.hpp>
#include <gpipm/graph.hpp>
#include <gpipm/names.hpp>
#include <gpipm/parameter_msg.hpp>
#include <gpipm/parameter_value.hpp>
#include <gpipm/security.hpp>
#include <gpipm/service.hpp>
#include <gpipm/signal_pipe.hpp>
#include <composition_interfaces/srv/load_node.hpp>

#include "gpipm_container/child_process.hpp"
#include "gpipm_container/load_node_extras.hpp"

namespace gpipm::launch {

using composition_interfaces::srv::LoadNode;

namespace {

std::vector<std::string> ros_args(const std::string& name, const std::string& ns,
                                  const std::vector<Remap>& remaps, const std::vector<ParamEntry>& params) {
  std::vector<std::string> a{"--ros-args", "-r", "__node:=" + name};
  if (!ns.empty()) a.insert(a.end(), {"-r", "__ns:=" + ns});
  for (const auto& r : remaps) a.insert(a.end(), {"-r", r.from + ":=" + r.to});
  for (const auto& p : params) {
    if (!p.file.empty()) a.insert(a.end(), {"--params-file", p.file});
    else a.insert(a.end(), {"-p", p.name + ":=" + p.value_text});
  }
  return a;
}

LoadNode::Request make_load_request(const ComposableNodeSpec& n) {
  LoadNode::Request rq;
  rq.package_name = n.pkg;
  rq.plugin_name = n.plugin;
  rq.node_name = n.name;
  rq.node_namespace = n.ns;
  for (const auto& r : n.remaps) rq.remap_rules.push_back(r.from + ":=" + r.to);
  std::vector<std::string> files, sources;
  for (const auto& p : n.params) {
    if (!p.file.empty()) {
      files.push_back(p.file);
      continue;
    }
    rcl_interfaces::msg::Parameter m;
    m.name = p.name;
    m.value = to_msg(parse_parameter_value(p.value_text));
    rq.parameters.push_back(std::move(m));
    sources.push_back(p.source);
  }
  if (!files.empty()) rq.extra_arguments.push_back(container::string_array_argument(container::kParameterFilesArgument, files));
  if (!sources.empty())
    rq.extra_arguments.push_back(container::string_array_argument(container::kParameterSourcesArgument, sources));
  for (const auto& p : n.extra_args) {
    rcl_interfaces::msg::Parameter m;
    m.name = p.name;
    m.value = to_msg(parse_parameter_value(p.value_text));
    rq.extra_arguments.push_back(std::move(m));
  }
  return rq;
}

// The request/reply service a container loads components through.
std::string load_service_name(const ContainerSpec& c) {
  return fully_qualified_node_name(c.ns.empty() ? "/" : c.ns, c.name) + "/_container/load_node";
}

std::string env_value(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

void check_enclaves(const std::string& keystore, const std::vector<std::string>& names) {
  std::string missing, bad;
  for (const auto& n : names) {
    if (!is_valid_enclave_name(n)) bad += (bad.empty() ? "" : ", ") + n;
    else if (!missing_security_files({keystore, n}).empty()) missing += " " + n;
  }
  if (!bad.empty())
    throw std::runtime_error("DDS Security: process names that cannot be enclave names: " + bad +
                             " (letters, digits, '_', '-', '.')");
  if (!missing.empty())
    throw std::runtime_error("DDS Security: keystore '" + keystore + "' has no complete enclave for:" + missing +
                             " (each process runs as the enclave of its name); make them with: gpipm security "
                             "create " + keystore + missing);
}

// One process of the plan: how to start it (again), and what became of it.
struct Proc {
  std::string kind, name, host;
  std::vector<std::string> argv, env;
  bool required = false;
  RespawnPolicy respawn;
  const ContainerSpec* container = nullptr;  // its components are loaded again after a respawn
  std::unique_ptr<ChildProcess> child;
  bool reported = false;
  int restarts = 0;
  std::optional<std::chrono::steady_clock::time_point> restart_at;

  std::string started_text() const {
    return kind + " '" + name + "' (pid " + std::to_string(child->pid()) + ")" +
           (host.empty() ? std::string() : " on host '" + host + "'");
  }
};

}  // namespace

Launcher::Launcher(LaunchPlan plan, LauncherOptions options) : plan_(std::move(plan)), options_(options) {}

int Launcher::run() {
  SignalPipe& signals = SignalPipe::instance();
  std::vector<Proc> procs;
  std::mutex out_mutex;
  auto say = [&](const std::string& line) {
    std::lock_guard<std::mutex> lock(out_mutex);
    std::cout << "[launch] " << line << std::endl;
  };

  int exit_code = 0;
  try {
    for (const EnvironmentSetting& e : plan_.environment) {
      if (::setenv(e.name.c_str(), e.value.c_str(), 1) != 0)
        throw std::runtime_error(e.source + ": cannot set " + e.name + ": " + std::strerror(errno));
    }
    // A process's launch-prefix, or the one the command line gives for it.
    const auto append_prefix = [&](std::vector<std::string>& argv, const std::string& name,
                                   const std::vector<std::string>& from_file) {
      const auto given = options_.prefixes.find(name);
      const auto& prefix = given != options_.prefixes.end() ? given->second : from_file;
      argv.insert(argv.end(), prefix.begin(), prefix.end());
    };
    // Every command line, with its host's prefix, is made (and every placement checked) before the first process
    // starts.
    for (const auto& c : plan_.containers) {
      Proc p;
      p.kind = "container", p.name = c.name, p.host = c.host, p.required = c.required, p.respawn = c.respawn;
      p.container = &c;
      p.argv = options_.hosts.command_prefix(c.host, "container '" + c.name + "' (" + c.source + ")");
      append_prefix(p.argv, c.name, c.prefix);
      p.argv.push_back(find_executable(c.pkg, c.exec));
      const auto extra = ros_args(c.name, c.ns, {}, {});
      p.argv.insert(p.argv.end(), extra.begin(), extra.end());
      procs.push_back(std::move(p));
    }
    for (const auto& n : plan_.nodes) {
      Proc p;
      p.kind = "node", p.name = n.name, p.host = n.host, p.required = n.required, p.respawn = n.respawn;
      p.argv = options_.hosts.command_prefix(n.host, "node '" + n.name + "' (" + n.source + ")");
      append_prefix(p.argv, n.name, n.prefix);
      p.argv.push_back(find_executable(n.pkg, n.exec));
      p.argv.insert(p.argv.end(), n.args.begin(), n.args.end());
      const auto extra = ros_args(n.name, n.ns, n.remaps, n.params);
      p.argv.insert(p.argv.end(), extra.begin(), extra.end());
      procs.push_back(std::move(p));
    }
    for (const auto& [name, prefix] : options_.prefixes)
      if (std::none_of(procs.begin(), procs.end(), [&](const Proc& p) { return p.name == name; }))
        throw std::runtime_error("--prefix " + name + "=...: " + plan_.file + " has no container or node named '" +
                                 name + "'");
    // DDS Security: every process runs as the enclave of its name, the launcher (which loads the components) as
    // 'launcher'; a missing enclave is reported for all of them at once, before anything starts.
    const bool secure = !env_value("GPIPM_SECURITY_KEYSTORE").empty();
    if (secure) {
      if (env_value("GPIPM_SECURITY_ENCLAVE").empty()) ::setenv("GPIPM_SECURITY_ENCLAVE", "launcher", 1);
      std::vector<std::string> names{env_value("GPIPM_SECURITY_ENCLAVE")};
      for (const Proc& p : procs) names.push_back(p.name);
      check_enclaves(env_value("GPIPM_SECURITY_KEYSTORE"), names);
      say("DDS Security on: keystore " + env_value("GPIPM_SECURITY_KEYSTORE") + ", one enclave per process");
    }
    for (Proc& p : procs) {
      if (secure) p.env.push_back("GPIPM_SECURITY_ENCLAVE=" + p.name);
      p.child = std::make_unique<ChildProcess>(p.name, p.argv, p.env);
      say("started " + p.started_text());
    }
  } catch (const std::exception& e) {
    say(std::string("error: ") + e.what());
    exit_code = 1;
  }
  procs.erase(std::remove_if(procs.begin(), procs.end(), [](const Proc& p) { return !p.child; }), procs.end());

  // Loading runs beside the monitor loop so that output keeps flowing while components construct.
  std::atomic<bool> loads_done{false};
  std::atomic<bool> load_failed{false};
  std::atomic<bool> stop_loading{false};
  std::mutex ctx_mutex;
  std::shared_ptr<Context> loader_context;  // created by the loader; shut down at the end to end its waits
  struct Joiner {
    std::thread t;
    ~Joiner() {
      if (t.joinable()) t.join();
    }
  } loader;
  // Loads a container's components, one request each; false (and load_failed) when one fails.
  auto load_components = [&](const std::shared_ptr<Context>& ctx, const ContainerSpec& c) {
    const std::string service = load_service_name(c);
    Client<LoadNode::Request, LoadNode::Response> client(ctx, service);
    if (!client.wait_for_service(options_.container_timeout)) {
      if (stop_loading) return false;
      say("error: container '" + c.name + "' did not offer " + service + " within " +
          std::to_string(options_.container_timeout.count()) + " ms");
      load_failed = true;
      return false;
    }
    for (const auto& n : c.nodes) {
      if (stop_loading) return false;
      const auto reply = client.call(make_load_request(n), options_.load_timeout);
      if (!reply.success) {
        say("error: " + n.source + ": " + reply.error_message);
        load_failed = true;
        return false;
      }
      say("loaded " + n.plugin + " as " + reply.full_node_name + " into '" + c.name + "'");
    }
    return true;
  };
  bool anything_to_load = false;
  for (const auto& c : plan_.containers) anything_to_load |= !c.nodes.empty();
  if (exit_code == 0 && anything_to_load) {
    loader.t = std::thread([&] {
      try {
        auto ctx = Context::default_context();
        {
          std::lock_guard<std::mutex> lock(ctx_mutex);
          loader_context = ctx;
        }
        for (const auto& c : plan_.containers)
          if (!c.nodes.empty() && !load_components(ctx, c)) return;
      } catch (const std::exception& e) {
        if (!stop_loading) {
          say(std::string("error: loading components: ") + e.what());
          load_failed = true;
        }
      }
      loads_done = true;
    });
  }
  // A respawned container gets its components again once its new process offers the load service (the dead one
  // stays in discovery until its lease runs out, so the new one is told apart by its participant).
  std::list<Joiner> reloaders;
  auto load_participants = [](GraphView& graph, const std::string& service) {
    std::set<std::string> out;
    for (const auto& e : graph.endpoints())
      if (!e.is_publication && e.kind == NameKind::Request && e.name == service) out.insert(e.participant);
    return out;
  };
  std::unique_ptr<GraphView> graph;
  auto reload = [&](const Proc& p, std::set<std::string> stale, const std::string& service) {
    reloaders.emplace_back();
    reloaders.back().t = std::thread([&, spec = p.container, name = p.name, restart = p.restarts, stale, service] {
      try {
        auto ctx = Context::default_context();
        GraphView view(ctx);
        const auto end = std::chrono::steady_clock::now() + options_.container_timeout;
        for (;;) {
          bool fresh = false;
          for (const auto& who : load_participants(view, service)) fresh |= stale.count(who) == 0;
          if (fresh) break;
          if (stop_loading) return;
          if (std::chrono::steady_clock::now() > end) {
            say("error: restarted container '" + name + "' did not offer " + service + " within " +
                std::to_string(options_.container_timeout.count()) + " ms");
            load_failed = true;
            return;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        if (load_components(ctx, *spec))
          say("components of '" + name + "' loaded again (restart " + std::to_string(restart) + ")");
      } catch (const std::exception& e) {
        if (!stop_loading) {
          say("error: loading components into restarted '" + name + "': " + e.what());
          load_failed = true;
        }
      }
    });
  };

  bool shutting_down = exit_code != 0;
  auto shutdown_started = std::chrono::steady_clock::now();
  int escalation = 0;  // 0: none sent yet, 1: SIGINT sent, 2: SIGTERM sent, 3: SIGKILL sent
  auto begin_shutdown = [&](const std::string& why) {
    if (!shutting_down) say("shutting down: " + why);
    shutting_down = true;
  };

  const auto started = std::chrono::steady_clock::now();
  for (;;) {
    if (options_.run_for.count() > 0 && !shutting_down &&
        std::chrono::steady_clock::now() - started > options_.run_for)
      begin_shutdown("ran for the requested " + std::to_string(options_.run_for.count()) + " ms");
    for (auto& p : procs) {
      if (!p.restart_at || shutting_down || std::chrono::steady_clock::now() < *p.restart_at) continue;
      p.restart_at.reset();
      ++p.restarts;
      std::set<std::string> stale;
      std::string service;
      const bool reload_components = p.container != nullptr && !p.container->nodes.empty();
      try {
        if (reload_components) {
          service = load_service_name(*p.container);
          if (!graph) graph = std::make_unique<GraphView>(Context::default_context());
          stale = load_participants(*graph, service);
        }
        p.child = std::make_unique<ChildProcess>(p.name, p.argv, p.env);
        p.reported = false;
        say("restarted " + p.started_text() + ", restart " + std::to_string(p.restarts));
        if (reload_components) reload(p, stale, service);
      } catch (const std::exception& e) {
        say("error: restarting " + p.kind + " '" + p.name + "': " + e.what());
        exit_code = 1;
        begin_shutdown("a process could not be restarted");
      }
    }
    std::vector<pollfd> fds;
    fds.push_back({signals.read_fd(), POLLIN, 0});
    for (auto& p : procs)
      if (p.child->output_fd() >= 0) fds.push_back({p.child->output_fd(), POLLIN, 0});
    (void)::poll(fds.data(), fds.size(), 50);

    while (const int sig = signals.poll()) begin_shutdown(sig == SIGINT ? "SIGINT received" : "SIGTERM received");

    for (auto& p : procs) {
      std::vector<std::string> lines;
      p.child->read_output(lines);
      if (!lines.empty()) {
        std::lock_guard<std::mutex> lock(out_mutex);
        for (auto& l : lines) std::cout << "[" << p.child->name() << "] " << l << '\n';
        std::cout.flush();
      }
    }
    bool all_exited = true;
    for (auto& p : procs) {
      if (p.restart_at && !shutting_down) all_exited = false;
      if (!p.child->poll_exit()) {
        all_exited = false;
        continue;
      }
      if (p.reported) continue;
      p.reported = true;
      {
        // What the process wrote just before it ended belongs before its report.
        std::vector<std::string> last;
        p.child->read_output(last);
        std::lock_guard<std::mutex> lock(out_mutex);
        for (auto& l : last) std::cout << "[" << p.child->name() << "] " << l << '\n';
      }
      if (shutting_down && p.child->exited_cleanly()) {
        say("process '" + p.child->name() + "' " + p.child->describe_exit());
        continue;
      }
      const bool clean = p.child->exited_cleanly();
      std::string report = "process '" + p.child->name() + "' (pid " + std::to_string(p.child->pid()) + ") " +
                           p.child->describe_exit();
      std::string last_lines;
      if (!clean && !p.child->tail().empty()) {
        last_lines = "; last lines:";
        for (const auto& l : p.child->tail()) last_lines += "\n    " + l;
      }
      const RespawnPolicy& r = p.respawn;
      // Only a failure is respawned: a process that ends with status 0 has done its job (the coordinator when the
      // table is sorted) and ends as it would without respawn.
      if (r.enabled && !clean && !shutting_down && (r.max_retries < 0 || p.restarts < r.max_retries)) {
        char delay[32];
        std::snprintf(delay, sizeof delay, "%.1f", r.delay_s);
        say(report + "; respawning in " + delay + " s" + last_lines);
        p.restart_at = std::chrono::steady_clock::now() +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(r.delay_s));
        all_exited = false;
        continue;
      }
      if (r.enabled && !clean && !shutting_down)
        report += "; not respawned again after " + std::to_string(p.restarts) + " restarts";
      say(report + last_lines);
      if (p.required) {
        // A required process that finishes its job ends the launch; one that fails makes it fail.
        if (!clean) exit_code = 1;
        begin_shutdown("required process '" + p.child->name() + "' " + (clean ? "finished" : "failed"));
      }
    }
    if (load_failed && !shutting_down) {
      exit_code = 1;
      begin_shutdown("a component failed to load");
    }
    if (all_exited) break;
    if (shutting_down) {
      const auto now = std::chrono::steady_clock::now();
      if (escalation == 0) {
        shutdown_started = now;
        for (auto& p : procs) p.child->signal(SIGINT);
        escalation = 1;
      } else if (escalation == 1 && now - shutdown_started > options_.shutdown_timeout) {
        say("processes still running after SIGINT; sending SIGTERM");
        for (auto& p : procs) p.child->signal(SIGTERM);
        escalation = 2;
      } else if (escalation == 2 && now - shutdown_started > 2 * options_.shutdown_timeout) {
        say("processes still running after SIGTERM; sending SIGKILL");
        for (auto& p : procs) p.child->signal(SIGKILL);
        escalation = 3;
        exit_code = exit_code ? exit_code : 1;
      }
    }
  }
  stop_loading = true;
  {
    std::lock_guard<std::mutex> lock(ctx_mutex);
    if (loader_context) loader_context->shutdown("launch ended");  // interrupts a pending load call
  }
  if (loader.t.joinable()) loader.t.join();
  reloaders.clear();  // joins them
  for (auto& p : procs)
    if (p.required && !p.child->exited_cleanly()) exit_code = exit_code ? exit_code : 1;
  say(exit_code == 0 ? "all processes ended cleanly" : "ended with errors (exit code " + std::to_string(exit_code) + ")");
  return exit_code;
}

}  // namespace gpipm::launch
