#pragma once
// Blocks for serialized samples, given back when DDS is done with a sample (every reader acknowledged it, or it
// left the writer's history) and handed out again for the next one. A camera publishing a 4.9 MB cloud each
// cycle then allocates nothing after its first frames; letting DDS allocate a block per sample made glibc's heap
// keep one more frame-sized block whenever the blocks landed in a new order (bench/soak measured the steps).
// Thread-safe: DDS frees samples on its own threads.
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

namespace gpipm {

class CdrBufferPool {
 public:
  // malloc'ed memory, so that DDS's serializer may realloc it when a sample outgrows it.
  struct Block {
    unsigned char* data = nullptr;
    std::size_t capacity = 0;
  };

  explicit CdrBufferPool(std::size_t max_spare = 4) : max_spare_(max_spare) {}
  ~CdrBufferPool();
  CdrBufferPool(const CdrBufferPool&) = delete;
  CdrBufferPool& operator=(const CdrBufferPool&) = delete;

  // The smallest spare block of at least `size` bytes, else a new one of `size` (throws std::bad_alloc).
  Block take(std::size_t size);
  // Kept as a spare, or freed when max_spare are kept already and all of them are at least as large.
  void give(Block block) noexcept;

  std::size_t spare_count() const;
  // Blocks allocated so far: constant once the pool is warm (what the soak relies on).
  std::uint64_t allocated_count() const;

 private:
  const std::size_t max_spare_;
  mutable std::mutex mutex_;
  std::vector<Block> spares_;
  std::uint64_t allocated_ = 0;
};

}  // namespace gpipm
