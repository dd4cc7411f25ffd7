#pragma once
// The launcher's supervision without processes or DDS: which process starts again and when, when the launch shuts
// down and why, and the escalation SIGINT -> SIGTERM -> SIGKILL. The launcher feeds it events with the time (a
// process exited, a signal came, a load failed) and carries out what it answers; tests drive it the same way.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "gpipm_container/launch_description.hpp"

namespace gpipm::launch {

// What the supervisor needs of one process of the plan.
struct SupervisedProcess {
  std::string name;
  bool required = false;
  RespawnPolicy respawn;
};

// What became of a process that exited.
struct ExitVerdict {
  enum class Kind {
    Stopped,     // ended cleanly while the launch shuts down
    Ended,       // ended, and stays ended
    Respawning,  // starts again after `delay`
    GaveUp,      // failed once more with no restart left (`restarts` made)
  };
  Kind kind = Kind::Ended;
  std::chrono::steady_clock::duration delay{};
  int restarts = 0;
  std::string shutdown_reason;  // set when this exit began the shutdown ("required process 'x' failed")
};

class Supervisor {
 public:
  using Clock = std::chrono::steady_clock;
  enum class ProcessState { Running, AwaitingRestart, Ended };
  // The shutdown's stages: the signal last sent to every process.
  enum class Stage { Supervising, ShutdownRequested, Interrupted, Terminated, Killed };

  Supervisor(std::vector<SupervisedProcess> processes, std::chrono::milliseconds shutdown_timeout);

  // Events. True when this request began the shutdown (false: it was under way already).
  bool request_shutdown(bool failure);
  ExitVerdict exited(size_t process, bool clean, Clock::time_point now);
  void restart_failed(size_t process);

  // The processes to start again now (none once shutting down); each counts as running and restarted once more.
  std::vector<size_t> due_restarts(Clock::time_point now);
  // The signal every process gets now, if any: SIGINT at once, SIGTERM after the timeout, SIGKILL after twice it.
  std::optional<int> escalate(Clock::time_point now);

  bool shutting_down() const { return stage_ != Stage::Supervising; }
  bool all_ended() const;  // nothing runs, and nothing will be started again
  int exit_code() const;   // 0, or 1 after a failure or an unclean end of a required process
  int restarts(size_t process) const { return procs_.at(process).restarts; }
  ProcessState state(size_t process) const { return procs_.at(process).state; }
  Stage stage() const { return stage_; }

 private:
  struct Tracked {
    SupervisedProcess spec;
    ProcessState state = ProcessState::Running;
    Clock::time_point restart_at{};
    int restarts = 0;
    bool clean = true;  // how it last ended
  };
  bool may_respawn(const Tracked& p) const;

  std::vector<Tracked> procs_;
  std::chrono::milliseconds shutdown_timeout_;
  Stage stage_ = Stage::Supervising;
  Clock::time_point shutdown_started_{};
  bool failed_ = false;
};

}  // namespace gpipm::launch
