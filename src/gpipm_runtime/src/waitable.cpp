#include "gpipm/waitable.hpp"

#include <algorithm>
#include <chrono>
#include <functional>

namespace gpipm {

int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool CallbackGate::enter() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!open_) return false;
  ++running_;
  running_threads_.push_back(std::this_thread::get_id());
  return true;
}

void CallbackGate::leave() {
  std::lock_guard<std::mutex> lock(mutex_);
  --running_;
  auto it = std::find(running_threads_.begin(), running_threads_.end(), std::this_thread::get_id());
  if (it != running_threads_.end()) running_threads_.erase(it);
  idle_.notify_all();
}

void CallbackGate::close() {
  std::unique_lock<std::mutex> lock(mutex_);
  open_ = false;
  const auto self = std::this_thread::get_id();
  idle_.wait(lock, [&] {
    const auto own = std::count(running_threads_.begin(), running_threads_.end(), self);
    return running_ - static_cast<int>(own) == 0;
  });
}

bool CallbackGate::is_open() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return open_;
}

void WaitableSet::add(const std::shared_ptr<Waitable>& w) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    w->gate = gate_;
    std::weak_ptr<WaitableSet> weak = shared_from_this();
    w->wake_hook = [weak] {
      if (auto set = weak.lock()) set->notify();
    };
    items_.push_back(w);
    ++generation_;
  }
  notify();
}

void WaitableSet::notify() {
  std::vector<std::function<void()>> wake;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [id, f] : listeners_) wake.push_back(f);
  }
  // Listeners capture only shared state of their executor, so calling a copy after the executor is gone is safe.
  for (auto& f : wake) f();
}

std::vector<std::shared_ptr<Waitable>> WaitableSet::snapshot() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::shared_ptr<Waitable>> out;
  auto keep = items_.begin();
  for (auto& weak : items_) {
    if (auto w = weak.lock()) {
      out.push_back(std::move(w));
      *keep++ = weak;
    }
  }
  items_.erase(keep, items_.end());
  return out;
}

uint64_t WaitableSet::add_listener(std::function<void()> wake) {
  std::lock_guard<std::mutex> lock(mutex_);
  listeners_.emplace_back(next_listener_, std::move(wake));
  return next_listener_++;
}

void WaitableSet::remove_listener(uint64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  listeners_.erase(std::remove_if(listeners_.begin(), listeners_.end(), [&](auto& p) { return p.first == id; }),
                   listeners_.end());
}

}  // namespace gpipm
