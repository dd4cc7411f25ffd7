#pragma once
// A few messages handed out again once nobody holds them, so that their vectors keep their capacity from one use
// to the next. A camera frame is megabytes: allocating it afresh every cycle makes glibc's heap keep one more
// frame-sized block whenever the blocks land in a new order (bench/soak measured the steps), and costs a page
// fault per 4 KB when it is new memory.
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace gpipm {

template <class T>
class MessagePool {
 public:
  explicit MessagePool(std::size_t capacity = 4) : capacity_(capacity) {}

  // A message handed out before that only the pool still holds (its old contents are still in it: the caller
  // overwrites every field), else a new one, kept for next time while the pool has room.
  std::shared_ptr<T> acquire() {
    std::lock_guard<std::mutex> lock(mutex_);
    // use_count() == 1 under the lock: no one else holds it, and no one can get it before we return a copy.
    for (auto& p : pool_)
      if (p.use_count() == 1) return p;
    auto m = std::make_shared<T>();
    if (pool_.size() < capacity_) pool_.push_back(m);
    return m;
  }

  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return pool_.size();
  }

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<T>> pool_;
};

}  // namespace gpipm
