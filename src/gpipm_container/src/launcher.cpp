#include "gpipm_container/launcher.hpp"

#include <poll.h>
#include <signal.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include <gpipm/signal_pipe.hpp>

#include "component_loading.hpp"
#include "gpipm_container/child_process.hpp"
#include "gpipm_container/supervisor.hpp"
#include "launch_output.hpp"
#include "launch_processes.hpp"

namespace gpipm::launch {

namespace {

using Clock = std::chrono::steady_clock;

// One process of the plan, and its current child (the last one started).
struct Running {
  PlannedProcess plan;
  std::unique_ptr<ChildProcess> child;
  bool reported = false;  // its exit has been handed to the supervisor

  std::string started_text() const {
    return plan.kind + " '" + plan.name + "' (pid " + std::to_string(child->pid()) + ")" +
           (plan.host.empty() ? std::string() : " on host '" + plan.host + "'");
  }
};

// One run of a plan: the I/O (processes, signals, output, loading) around the Supervisor's decisions.
class LaunchRun {
 public:
  LaunchRun(const LaunchPlan& plan, const LauncherOptions& options)
      : plan_(plan), options_(options), loading_(plan, options.container_timeout, options.load_timeout, out_) {}
  int run();

 private:
  bool start_all();
  void begin_shutdown(const std::string& why, bool failure);
  void restart_due();
  void wait_for_activity();
  void relay_output();
  void handle_exit(size_t i);
  void escalate();
  void say(const std::string& line) { out_.say(line); }

  const LaunchPlan& plan_;
  const LauncherOptions& options_;
  LaunchOutput out_;
  std::vector<Running> procs_;
  std::optional<Supervisor> sup_;
  ComponentLoading loading_;
};

// Every process is planned (and checked) before the first starts; on an error, those started are shut down.
bool LaunchRun::start_all() {
  try {
    apply_environment(plan_);
    std::vector<PlannedProcess> planned = plan_processes(plan_, options_);
    const std::string security = prepare_security(planned);
    if (!security.empty()) say(security);
    for (PlannedProcess& p : planned) {
      procs_.push_back(Running{std::move(p), nullptr});
      Running& r = procs_.back();
      r.child = std::make_unique<ChildProcess>(r.plan.name, r.plan.argv, r.plan.env);
      say("started " + r.started_text());
    }
  } catch (const std::exception& e) {
    say(std::string("error: ") + e.what());
    if (!procs_.empty() && !procs_.back().child) procs_.pop_back();
    return false;
  }
  return true;
}

void LaunchRun::begin_shutdown(const std::string& why, bool failure) {
  if (sup_->request_shutdown(failure)) say("shutting down: " + why);
}

void LaunchRun::restart_due() {
  for (const size_t i : sup_->due_restarts(Clock::now())) {
    Running& p = procs_[i];
    const ContainerSpec* reload = p.plan.container != nullptr && !p.plan.container->nodes.empty() ? p.plan.container
                                                                                                  : nullptr;
    try {
      const auto stale = reload ? loading_.load_participants(*reload) : std::set<std::string>{};
      p.child = std::make_unique<ChildProcess>(p.plan.name, p.plan.argv, p.plan.env);
      p.reported = false;
      say("restarted " + p.started_text() + ", restart " + std::to_string(sup_->restarts(i)));
      if (reload) loading_.reload(*reload, sup_->restarts(i), stale);
    } catch (const std::exception& e) {
      say("error: restarting " + p.plan.kind + " '" + p.plan.name + "': " + e.what());
      sup_->restart_failed(i);
      begin_shutdown("a process could not be restarted", true);
    }
  }
}

// Until a signal, output, or 50 ms (the supervisor's clock).
void LaunchRun::wait_for_activity() {
  SignalPipe& signals = SignalPipe::instance();
  std::vector<pollfd> fds;
  fds.push_back({signals.read_fd(), POLLIN, 0});
  for (auto& p : procs_)
    if (p.child->output_fd() >= 0) fds.push_back({p.child->output_fd(), POLLIN, 0});
  (void)::poll(fds.data(), fds.size(), 50);
  while (const int sig = signals.poll())
    begin_shutdown(sig == SIGINT ? "SIGINT received" : "SIGTERM received", false);
}

void LaunchRun::relay_output() {
  for (auto& p : procs_) {
    std::vector<std::string> lines;
    p.child->read_output(lines);
    out_.relay(p.child->name(), lines);
  }
}

void LaunchRun::handle_exit(size_t i) {
  Running& p = procs_[i];
  p.reported = true;
  std::vector<std::string> last;  // what it wrote just before it ended belongs before its report
  p.child->read_output(last);
  out_.relay(p.child->name(), last);
  const bool clean = p.child->exited_cleanly();
  const ExitVerdict v = sup_->exited(i, clean, Clock::now());
  if (v.kind == ExitVerdict::Kind::Stopped) {
    say("process '" + p.child->name() + "' " + p.child->describe_exit());
    return;
  }
  std::string report =
      "process '" + p.child->name() + "' (pid " + std::to_string(p.child->pid()) + ") " + p.child->describe_exit();
  std::string last_lines;
  if (!clean && !p.child->tail().empty()) {
    last_lines = "; last lines:";
    for (const auto& l : p.child->tail()) last_lines += "\n    " + l;
  }
  if (v.kind == ExitVerdict::Kind::Respawning) {
    char delay[32];
    std::snprintf(delay, sizeof delay, "%.1f", p.plan.respawn.delay_s);
    say(report + "; respawning in " + delay + " s" + last_lines);
    return;
  }
  if (v.kind == ExitVerdict::Kind::GaveUp)
    report += "; not respawned again after " + std::to_string(v.restarts) + " restarts";
  say(report + last_lines);
  if (!v.shutdown_reason.empty()) say("shutting down: " + v.shutdown_reason);
}

void LaunchRun::escalate() {
  const std::optional<int> sig = sup_->escalate(Clock::now());
  if (!sig) return;
  if (*sig == SIGTERM) say("processes still running after SIGINT; sending SIGTERM");
  if (*sig == SIGKILL) say("processes still running after SIGTERM; sending SIGKILL");
  for (auto& p : procs_) p.child->signal(*sig);
}

int LaunchRun::run() {
  const bool started_all = start_all();
  std::vector<SupervisedProcess> supervised;
  for (const Running& p : procs_) supervised.push_back({p.plan.name, p.plan.required, p.plan.respawn});
  sup_.emplace(std::move(supervised), options_.shutdown_timeout);
  if (!started_all) sup_->request_shutdown(true);
  else loading_.start();
  const auto started = Clock::now();
  for (;;) {
    if (options_.run_for.count() > 0 && Clock::now() - started > options_.run_for)
      begin_shutdown("ran for the requested " + std::to_string(options_.run_for.count()) + " ms", false);
    restart_due();
    wait_for_activity();
    relay_output();
    for (size_t i = 0; i < procs_.size(); ++i)
      if (procs_[i].child->poll_exit() && !procs_[i].reported) handle_exit(i);
    if (loading_.failed() && !sup_->shutting_down()) begin_shutdown("a component failed to load", true);
    if (sup_->all_ended()) break;
    escalate();
  }
  loading_.stop();
  const int code = sup_->exit_code();
  say(code == 0 ? "all processes ended cleanly" : "ended with errors (exit code " + std::to_string(code) + ")");
  return code;
}

}  // namespace

Launcher::Launcher(LaunchPlan plan, LauncherOptions options) : plan_(std::move(plan)), options_(options) {}

int Launcher::run() { return LaunchRun(plan_, options_).run(); }

}  // namespace gpipm::launch
