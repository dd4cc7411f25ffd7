// The serialization blocks a publisher of camera frames reuses (PublisherOptions::buffer_pool).
#include <gtest/gtest.h>

#include <gpipm/cdr_buffer_pool.hpp>

#include <cstring>

using gpipm::CdrBufferPool;

TEST(CdrBufferPool, ASampleLongerThanEverySpareGetsABlockItFits) {
  // A cloud a few bytes longer than the last (a frame named camera_look after camera) was written past the end
  // of the largest spare, which was handed out as it was.
  CdrBufferPool pool(2);
  CdrBufferPool::Block small = pool.take(1000);
  pool.fill(small.capacity);
  pool.give(small);
  CdrBufferPool::Block b = pool.take(1008);
  ASSERT_GE(b.capacity, 1008u);
  std::memset(b.data, 1, 1008);
  pool.give(b);
  EXPECT_EQ(pool.allocated_count(), 2u) << "grown, not allocated anew";
  EXPECT_GE(pool.take(1008).capacity, 1008u) << "the grown block is the spare that fits next time";
}

TEST(CdrBufferPool, TheSmallestSpareThatFitsIsHandedOut) {
  CdrBufferPool pool(3);
  CdrBufferPool::Block a = pool.take(100), b = pool.take(5000);
  pool.give(b);
  pool.give(a);
  const CdrBufferPool::Block c = pool.take(90);
  EXPECT_EQ(c.capacity, 100u);
  pool.give(c);
}
