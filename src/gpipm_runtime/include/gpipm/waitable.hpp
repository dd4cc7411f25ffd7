#pragma once
// What an executor waits on: a subscription, a timer, a service. The executor's thread collects ready work
// (taking samples out of DDS so the waitset does not stay triggered) and then runs execute(), possibly on a pool
// thread; execute() never runs concurrently for one waitable, so its callbacks see messages in order.
#include <dds/dds.h>

#include <atomic>
#include <climits>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace gpipm {

// Lets a node stop its callbacks: once closed, no new callback starts, and close() waits for running ones.
class CallbackGate {
 public:
  bool enter();
  void leave();
  // Idempotent. A callback of this gate may close it (e.g. a component unloading itself): close() then does
  // not wait for the calling thread's own callback.
  void close();
  bool is_open() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable idle_;
  bool open_ = true;
  int running_ = 0;
  std::vector<std::thread::id> running_threads_;
};

class Waitable {
 public:
  virtual ~Waitable() = default;
  // DDS conditions (read conditions, guard conditions) to attach to the executor's waitset.
  virtual void conditions(std::vector<dds_entity_t>& out) const { (void)out; }
  // On the waiting thread: move ready work in, reset triggers. True when execute() has work.
  virtual bool collect() = 0;
  // Runs the callbacks for what collect() gathered.
  virtual void execute() = 0;
  // Timers: the steady-clock time (ns) when collect() will next return true; INT64_MAX for none.
  virtual int64_t next_deadline_ns() const { return INT64_MAX; }

  // Asks the executors serving this waitable to look at it again (e.g. a timer that was reset).
  void request_wake() const {
    if (wake_hook) wake_hook();
  }

  std::shared_ptr<CallbackGate> gate;     // the owning node's gate
  std::function<void()> wake_hook;        // set by WaitableSet::add
  std::atomic<int> pending{0};            // multi-threaded executor: idle, scheduled, or scheduled again
};

// The waitables of one node, shared with executors (which keep only weak references).
class WaitableSet : public std::enable_shared_from_this<WaitableSet> {
 public:
  WaitableSet() : gate_(std::make_shared<CallbackGate>()) {}
  void add(const std::shared_ptr<Waitable>& w);
  // Strong references to every live waitable (expired ones are dropped).
  std::vector<std::shared_ptr<Waitable>> snapshot();
  uint64_t generation() const { return generation_.load(); }
  const std::shared_ptr<CallbackGate>& gate() const { return gate_; }
  // Executors register a wake-up so a waitable created later (e.g. inside a callback) is attached promptly.
  uint64_t add_listener(std::function<void()> wake);
  void remove_listener(uint64_t id);
  // Calls every listener (executors then re-read this set and wake up).
  void notify();

 private:
  std::shared_ptr<CallbackGate> gate_;
  std::mutex mutex_;
  std::vector<std::weak_ptr<Waitable>> items_;
  std::atomic<uint64_t> generation_{0};
  uint64_t next_listener_ = 1;
  std::vector<std::pair<uint64_t, std::function<void()>>> listeners_;
};

int64_t steady_now_ns();

}  // namespace gpipm
