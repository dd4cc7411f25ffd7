#include "gpipm/executor.hpp"

#include <algorithm>
#include <exception>
#include <iostream>
#include <thread>

#include "gpipm/dds_error.hpp"
#include "gpipm/node.hpp"
#include "gpipm/thread_pool.hpp"

namespace gpipm {

Executor::Executor(std::shared_ptr<Context> context) : context_(std::move(context)) {
  waitset_ = DdsEntity(dds_check_entity(dds_create_waitset(context_->participant()), "creating executor waitset"));
  wake_ = std::make_shared<WakeState>();
  wake_->guard = DdsEntity(
      dds_check_entity(dds_create_guardcondition(context_->participant()), "creating executor guard condition"));
  dds_check(dds_waitset_attach(waitset_.get(), wake_->guard.get(), 0), "attaching executor guard condition");
  shutdown_callback_ = context_->on_shutdown([w = wake_] { w->wake(); });
}

Executor::~Executor() {
  context_->remove_on_shutdown(shutdown_callback_);
  std::lock_guard<std::mutex> lock(sets_mutex_);
  for (auto& a : sets_)
    if (auto s = a.set.lock()) s->remove_listener(a.listener);
}

void Executor::add_node(Node& node) { add_waitables(node.waitables()); }
void Executor::remove_node(Node& node) { remove_waitables(node.waitables()); }

void Executor::add_waitables(const std::shared_ptr<WaitableSet>& set) {
  {
    std::lock_guard<std::mutex> lock(sets_mutex_);
    for (auto& a : sets_)
      if (a.set.lock() == set) throw std::invalid_argument("node already added to this executor");
    Attached a;
    a.set = set;
    a.listener = set->add_listener([w = wake_] {
      w->dirty = true;
      w->wake();
    });
    sets_.push_back(a);
  }
  wake_->dirty = true;
  wake();
}

void Executor::remove_waitables(const std::shared_ptr<WaitableSet>& set) {
  {
    std::lock_guard<std::mutex> lock(sets_mutex_);
    auto it = std::find_if(sets_.begin(), sets_.end(), [&](const Attached& a) { return a.set.lock() == set; });
    if (it == sets_.end()) return;
    set->remove_listener(it->listener);
    sets_.erase(it);
  }
  wake_->dirty = true;
  wake();
}

// Rebuilds the waitset from the current nodes; cheap enough to do whenever something was added or removed.
void Executor::sync_attachments() {
  if (!wake_->dirty.exchange(false)) return;
  std::vector<std::shared_ptr<Waitable>> all;
  {
    std::lock_guard<std::mutex> lock(sets_mutex_);
    sets_.erase(std::remove_if(sets_.begin(), sets_.end(), [](const Attached& a) { return a.set.expired(); }),
                sets_.end());
    for (auto& a : sets_) {
      auto s = a.set.lock();
      auto items = s->snapshot();
      all.insert(all.end(), items.begin(), items.end());
    }
  }
  std::map<dds_entity_t, std::weak_ptr<Waitable>> wanted;
  std::vector<std::weak_ptr<Waitable>> timers;
  std::vector<dds_entity_t> conds;
  for (auto& w : all) {
    // A stopped node's conditions stay triggered (nobody takes its data): attaching them would spin the loop.
    if (w->gate && !w->gate->is_open()) continue;
    conds.clear();
    w->conditions(conds);
    for (auto c : conds) wanted[c] = w;
    if (w->next_deadline_ns() != INT64_MAX || conds.empty()) timers.push_back(w);
  }
  for (auto& [cond, w] : by_condition_)
    if (!wanted.count(cond)) (void)dds_waitset_detach(waitset_.get(), cond);  // may already be deleted
  for (auto& [cond, w] : wanted)
    if (!by_condition_.count(cond))
      dds_check(dds_waitset_attach(waitset_.get(), cond, static_cast<dds_attach_t>(cond)),
                "attaching a condition to the executor waitset");
  by_condition_ = std::move(wanted);
  timers_ = std::move(timers);
}

std::vector<std::shared_ptr<Waitable>> Executor::wait_for_work(std::chrono::nanoseconds max_wait) {
  sync_attachments();
  const int64_t now = steady_now_ns();
  // Saturating: nanoseconds::max() means "wait as long as needed".
  int64_t deadline = max_wait.count() > INT64_MAX - now ? INT64_MAX : now + max_wait.count();
  for (auto& t : timers_)
    if (auto w = t.lock()) deadline = std::min(deadline, w->next_deadline_ns());
  const dds_duration_t timeout = deadline == INT64_MAX ? DDS_INFINITY : std::max<int64_t>(0, deadline - now);

  dds_attach_t triggered[64];
  const dds_return_t n = dds_waitset_wait(waitset_.get(), triggered, 64, timeout);
  if (n < 0) dds_check(n, "waiting on the executor waitset");
  std::vector<std::shared_ptr<Waitable>> ready;
  for (dds_return_t i = 0; i < std::min<dds_return_t>(n, 64); ++i) {
    const auto cond = static_cast<dds_entity_t>(triggered[i]);
    if (cond == 0) {
      (void)dds_set_guardcondition(wake_->guard.get(), false);
      continue;
    }
    auto it = by_condition_.find(cond);
    if (it == by_condition_.end()) continue;
    if (auto w = it->second.lock())
      if (std::find(ready.begin(), ready.end(), w) == ready.end()) ready.push_back(std::move(w));
  }
  // More conditions than the array holds: catch the rest on the next round (they stay triggered).
  for (auto& t : timers_)
    if (auto w = t.lock())
      if (std::find(ready.begin(), ready.end(), w) == ready.end()) ready.push_back(std::move(w));
  std::vector<std::shared_ptr<Waitable>> work;
  for (auto& w : ready) {
    if (w->gate && !w->gate->is_open()) {
      wake_->dirty = true;  // detach it on the next round
      continue;
    }
    if (w->collect()) work.push_back(w);
  }
  return work;
}

void Executor::run(const std::shared_ptr<Waitable>& w) {
  if (w->gate && !w->gate->enter()) return;
  struct Leave {
    CallbackGate* gate;
    ~Leave() {
      if (gate) gate->leave();
    }
  } leave{w->gate.get()};
  try {
    w->execute();
  } catch (const std::exception& e) {
    // A throwing callback must not take the whole container down; it is reported and the executor goes on.
    std::cerr << "[ERROR] callback threw: " << e.what() << std::endl;
  } catch (...) {
    std::cerr << "[ERROR] callback threw something that is not a std::exception" << std::endl;
  }
}

void Executor::dispatch(const std::shared_ptr<Waitable>& w) { run(w); }

void Executor::spin_once(std::chrono::nanoseconds timeout) {
  std::lock_guard<std::mutex> lock(spin_mutex_);
  for (auto& w : wait_for_work(timeout)) dispatch(w);
}

void Executor::spin() {
  // cancel() is sticky: a cancel that arrives before spin() starts still stops it.
  while (context_->ok() && !cancelled_) spin_once(std::chrono::seconds(1));
  wait_idle();
}

bool Executor::spin_until(const std::function<bool()>& predicate, std::chrono::nanoseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!predicate()) {
    const auto left = end - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds(0) || !context_->ok()) return predicate();
    spin_once(std::min<std::chrono::nanoseconds>(left, std::chrono::milliseconds(50)));
  }
  return true;
}

void Executor::cancel() {
  cancelled_ = true;
  wake();
}

MultiThreadedExecutor::MultiThreadedExecutor(std::shared_ptr<Context> context, size_t threads)
    : Executor(std::move(context)),
      pool_(std::make_unique<ThreadPool>(threads ? threads : std::max(2u, std::thread::hardware_concurrency()))) {}

MultiThreadedExecutor::~MultiThreadedExecutor() { pool_.reset(); }

void MultiThreadedExecutor::dispatch(const std::shared_ptr<Waitable>& w) {
  // One pool task per waitable at a time, so a busy waitable never parks a second pool thread (with two threads
  // that would stall everything else). Requests made while it runs coalesce into one more run: the run drains all
  // queued messages, and a timer that fell behind fires once, not once per missed period.
  enum : int { kIdle = 0, kScheduled = 1, kDirty = 2 };
  int state = w->pending.load();
  for (;;) {
    if (state == kIdle) {
      if (w->pending.compare_exchange_weak(state, kScheduled)) break;
    } else if (state == kScheduled) {
      if (w->pending.compare_exchange_weak(state, kDirty)) return;
    } else {
      return;
    }
  }
  {
    std::lock_guard<std::mutex> lock(idle_mutex_);
    ++in_flight_;
  }
  pool_->post([this, w] {
    for (;;) {
      run(w);
      int expected = kScheduled;
      if (w->pending.compare_exchange_strong(expected, kIdle)) break;
      w->pending.store(kScheduled);  // was dirty: run once more
    }
    std::lock_guard<std::mutex> lock(idle_mutex_);
    if (--in_flight_ == 0) idle_.notify_all();
  });
}

void MultiThreadedExecutor::wait_idle() {
  std::unique_lock<std::mutex> lock(idle_mutex_);
  idle_.wait(lock, [this] { return in_flight_ == 0; });
}

}  // namespace gpipm
