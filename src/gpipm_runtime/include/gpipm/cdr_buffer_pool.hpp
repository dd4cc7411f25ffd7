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

  // `blocks`: how many the pool keeps (in use and spare); a block given back beyond that is freed.
  explicit CdrBufferPool(std::size_t blocks = 4) : max_blocks_(blocks) {}
  ~CdrBufferPool();
  CdrBufferPool(const CdrBufferPool&) = delete;
  CdrBufferPool& operator=(const CdrBufferPool&) = delete;

  // The smallest spare block of at least `size` bytes, else the largest spare grown to `size`, else a new one of
  // `size` (throws std::bad_alloc). Its capacity is at least `size`.
  Block take(std::size_t size);
  // Kept as a spare, or freed when the pool holds its number of blocks already (the smallest one goes).
  void give(Block block) noexcept;
  // Allocates and touches blocks of `capacity` until the pool holds its number of blocks, so that its memory is
  // all there from the first sample on, not when a slow reader first keeps more samples in flight (which the
  // soak saw as a frame-sized step long after the start). Once the pool is full, does nothing.
  void fill(std::size_t capacity);

  std::size_t spare_count() const;
  // Blocks allocated so far: constant once the pool is warm (what the soak relies on).
  std::uint64_t allocated_count() const;

 private:
  Block grown(Block block, std::size_t size);

  const std::size_t max_blocks_;
  mutable std::mutex mutex_;
  std::vector<Block> spares_;
  std::size_t blocks_ = 0;  // spares and blocks handed out
  std::uint64_t allocated_ = 0;
};

}  // namespace gpipm
