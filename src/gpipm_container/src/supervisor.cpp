#include "gpipm_container/supervisor.hpp"

#include <signal.h>

namespace gpipm::launch {

Supervisor::Supervisor(std::vector<SupervisedProcess> processes, std::chrono::milliseconds shutdown_timeout)
    : shutdown_timeout_(shutdown_timeout) {
  for (auto& p : processes) procs_.push_back(Tracked{std::move(p)});
}

bool Supervisor::request_shutdown(bool failure) {
  failed_ |= failure;
  if (shutting_down()) return false;
  stage_ = Stage::ShutdownRequested;
  return true;
}

// Only a failure is respawned: a process that ends with status 0 has done its job (the coordinator when the table
// is sorted) and ends as it would without respawn.
bool Supervisor::may_respawn(const Tracked& p) const {
  const RespawnPolicy& r = p.spec.respawn;
  return r.enabled && !p.clean && !shutting_down() && (r.max_retries < 0 || p.restarts < r.max_retries);
}

ExitVerdict Supervisor::exited(size_t process, bool clean, Clock::time_point now) {
  Tracked& p = procs_.at(process);
  p.clean = clean;
  ExitVerdict v;
  v.restarts = p.restarts;
  if (shutting_down() && clean) {
    p.state = ProcessState::Ended;
    v.kind = ExitVerdict::Kind::Stopped;
    return v;
  }
  if (may_respawn(p)) {
    v.kind = ExitVerdict::Kind::Respawning;
    v.delay = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(p.spec.respawn.delay_s));
    p.state = ProcessState::AwaitingRestart;
    p.restart_at = now + v.delay;
    return v;
  }
  v.kind = p.spec.respawn.enabled && !clean && !shutting_down() ? ExitVerdict::Kind::GaveUp : ExitVerdict::Kind::Ended;
  p.state = ProcessState::Ended;
  // A required process that finishes its job ends the launch; one that fails makes it fail.
  if (p.spec.required && request_shutdown(!clean))
    v.shutdown_reason = "required process '" + p.spec.name + "' " + (clean ? "finished" : "failed");
  return v;
}

void Supervisor::restart_failed(size_t process) {
  Tracked& p = procs_.at(process);
  p.state = ProcessState::Ended;
  p.clean = false;
}

std::vector<size_t> Supervisor::due_restarts(Clock::time_point now) {
  std::vector<size_t> due;
  if (shutting_down()) return due;
  for (size_t i = 0; i < procs_.size(); ++i) {
    Tracked& p = procs_[i];
    if (p.state != ProcessState::AwaitingRestart || now < p.restart_at) continue;
    p.state = ProcessState::Running;
    ++p.restarts;
    due.push_back(i);
  }
  return due;
}

std::optional<int> Supervisor::escalate(Clock::time_point now) {
  switch (stage_) {
    case Stage::Supervising:
    case Stage::Killed:
      return std::nullopt;
    case Stage::ShutdownRequested:
      shutdown_started_ = now;
      stage_ = Stage::Interrupted;
      return SIGINT;
    case Stage::Interrupted:
      if (now - shutdown_started_ <= shutdown_timeout_) return std::nullopt;
      stage_ = Stage::Terminated;
      return SIGTERM;
    case Stage::Terminated:
      if (now - shutdown_started_ <= 2 * shutdown_timeout_) return std::nullopt;
      stage_ = Stage::Killed;
      failed_ = true;  // a process that had to be killed did not end cleanly
      return SIGKILL;
  }
  return std::nullopt;
}

// A process waiting for its restart when the shutdown began is never started again.
bool Supervisor::all_ended() const {
  for (const Tracked& p : procs_) {
    if (p.state == ProcessState::Running) return false;
    if (p.state == ProcessState::AwaitingRestart && !shutting_down()) return false;
  }
  return true;
}

int Supervisor::exit_code() const {
  if (failed_) return 1;
  for (const Tracked& p : procs_)
    if (p.spec.required && p.state != ProcessState::Running && !p.clean) return 1;
  return 0;
}

}  // namespace gpipm::launch
