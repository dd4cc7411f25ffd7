#include "gpipm/cdr_buffer_pool.hpp"

#include <algorithm>
#include <cstdlib>
#include <new>

namespace gpipm {

CdrBufferPool::~CdrBufferPool() {
  for (const Block& b : spares_) std::free(b.data);
}

CdrBufferPool::Block CdrBufferPool::take(std::size_t size) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto best = spares_.end();
    for (auto it = spares_.begin(); it != spares_.end(); ++it)
      if (it->capacity >= size && (best == spares_.end() || it->capacity < best->capacity)) best = it;
    if (best != spares_.end()) {
      const Block b = *best;
      spares_.erase(best);
      return b;
    }
    ++allocated_;
  }
  const std::size_t capacity = std::max<std::size_t>(size, 64);
  auto* data = static_cast<unsigned char*>(std::malloc(capacity));
  if (data == nullptr) throw std::bad_alloc();
  return Block{data, capacity};
}

void CdrBufferPool::give(Block block) noexcept {
  if (block.data == nullptr) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (spares_.size() < max_spare_) {
    spares_.push_back(block);
    return;
  }
  // Full: keep the larger blocks (they serve any sample), free the smallest.
  auto smallest = std::min_element(spares_.begin(), spares_.end(),
                                   [](const Block& a, const Block& b) { return a.capacity < b.capacity; });
  if (smallest->capacity < block.capacity) std::swap(*smallest, block);
  std::free(block.data);
}

std::size_t CdrBufferPool::spare_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return spares_.size();
}

std::uint64_t CdrBufferPool::allocated_count() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return allocated_;
}

}  // namespace gpipm
