#pragma once
// Executors run the callbacks of the nodes added to them. One waitset per executor; the spinning thread collects
// ready work and either runs it (SingleThreadedExecutor) or hands it to a pool (MultiThreadedExecutor). Executors
// keep weak references: a destroyed node or subscription simply stops being served.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "gpipm/context.hpp"
#include "gpipm/dds_entity.hpp"
#include "gpipm/waitable.hpp"

namespace gpipm {

class Node;
class ThreadPool;

class Executor {
 public:
  explicit Executor(std::shared_ptr<Context> context = Context::default_context());
  virtual ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  void add_node(Node& node);
  void add_waitables(const std::shared_ptr<WaitableSet>& set);
  void remove_node(Node& node);
  void remove_waitables(const std::shared_ptr<WaitableSet>& set);

  // Until the context shuts down or cancel() is called.
  void spin();
  // Waits at most `timeout` for work, runs what is ready, returns.
  void spin_once(std::chrono::nanoseconds timeout);
  // Spins until predicate() is true (checked after each round) or the timeout passes; returns predicate().
  bool spin_until(const std::function<bool()>& predicate, std::chrono::nanoseconds timeout);
  // Wakes spin() and makes it return; callable from any thread.
  void cancel();
  Context& context() { return *context_; }

 protected:
  virtual void dispatch(const std::shared_ptr<Waitable>& w);
  // Returns once no callback dispatched by this executor is still running (spin() ends with it).
  virtual void wait_idle() {}
  static void run(const std::shared_ptr<Waitable>& w);

 private:
  // What callbacks from other objects (context shutdown, node listeners) may touch: shared, so a call that
  // races the executor's destruction only reaches live memory.
  struct WakeState {
    DdsEntity guard;
    std::atomic<bool> dirty{true};
    void wake() { (void)dds_set_guardcondition(guard.get(), true); }
  };
  void wake() { wake_->wake(); }
  void sync_attachments();
  std::vector<std::shared_ptr<Waitable>> wait_for_work(std::chrono::nanoseconds max_wait);

  std::shared_ptr<Context> context_;
  DdsEntity waitset_;
  std::shared_ptr<WakeState> wake_;
  uint64_t shutdown_callback_ = 0;
  std::atomic<bool> cancelled_{false};
  std::mutex spin_mutex_;  // one spinning thread at a time

  struct Attached {
    std::weak_ptr<WaitableSet> set;
    uint64_t listener = 0;
    uint64_t generation = UINT64_MAX;
  };
  std::mutex sets_mutex_;
  std::vector<Attached> sets_;
  std::map<dds_entity_t, std::weak_ptr<Waitable>> by_condition_;
  std::vector<std::weak_ptr<Waitable>> timers_;
};

class SingleThreadedExecutor : public Executor {
 public:
  using Executor::Executor;
};

// Callbacks run on `threads` pool threads; each subscription/timer/service still runs one callback at a time.
class MultiThreadedExecutor : public Executor {
 public:
  explicit MultiThreadedExecutor(std::shared_ptr<Context> context = Context::default_context(), size_t threads = 0);
  ~MultiThreadedExecutor() override;

 protected:
  void dispatch(const std::shared_ptr<Waitable>& w) override;
  void wait_idle() override;

 private:
  std::mutex idle_mutex_;
  std::condition_variable idle_;
  int in_flight_ = 0;
  std::unique_ptr<ThreadPool> pool_;
};

}  // namespace gpipm
