#include "gpipm/cdr_buffer_pool.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <optional>

namespace gpipm {

namespace {

unsigned char* allocate(std::size_t capacity) {
  auto* data = static_cast<unsigned char*>(std::malloc(capacity));
  if (data == nullptr) throw std::bad_alloc();
  return data;
}

}  // namespace

CdrBufferPool::~CdrBufferPool() {
  for (const Block& b : spares_) std::free(b.data);
}

CdrBufferPool::Block CdrBufferPool::take(std::size_t size) {
  std::optional<Block> spare;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto best = spares_.end();
    for (auto it = spares_.begin(); it != spares_.end(); ++it)
      if (it->capacity >= size && (best == spares_.end() || it->capacity < best->capacity)) best = it;
    // None large enough: the largest spare, grown below (one realloc instead of a new block).
    if (best == spares_.end() && !spares_.empty())
      best = std::max_element(spares_.begin(), spares_.end(),
                              [](const Block& a, const Block& b) { return a.capacity < b.capacity; });
    if (best != spares_.end()) {
      spare = *best;
      spares_.erase(best);
    } else {
      ++blocks_;
      ++allocated_;
    }
  }
  if (spare) return grown(*spare, size);
  const std::size_t capacity = std::max<std::size_t>(size, 64);
  try {
    return Block{allocate(capacity), capacity};
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    --blocks_;
    throw;
  }
}

// The caller writes `size` bytes into the block: a smaller spare must grow first (a sample a few bytes longer
// than the last, such as a cloud in a frame with a longer name, was written past its end).
CdrBufferPool::Block CdrBufferPool::grown(Block block, std::size_t size) {
  if (block.capacity >= size) return block;
  auto* data = static_cast<unsigned char*>(std::realloc(block.data, size));
  if (data == nullptr) {
    std::free(block.data);
    std::lock_guard<std::mutex> lock(mutex_);
    --blocks_;
    throw std::bad_alloc();
  }
  return Block{data, size};
}

void CdrBufferPool::give(Block block) noexcept {
  if (block.data == nullptr) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (blocks_ <= max_blocks_) {
    spares_.push_back(block);
    return;
  }
  // More blocks than the pool keeps (a reader held many samples in flight): free the smallest of them.
  --blocks_;
  auto smallest = std::min_element(spares_.begin(), spares_.end(),
                                   [](const Block& a, const Block& b) { return a.capacity < b.capacity; });
  if (smallest != spares_.end() && smallest->capacity < block.capacity) std::swap(*smallest, block);
  std::free(block.data);
}

void CdrBufferPool::fill(std::size_t capacity) {
  std::lock_guard<std::mutex> lock(mutex_);
  while (blocks_ < max_blocks_) {
    Block b{allocate(capacity), capacity};
    std::memset(b.data, 0, capacity);  // touched now: resident from the start, not at some later cycle
    spares_.push_back(b);
    ++blocks_;
    ++allocated_;
  }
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
