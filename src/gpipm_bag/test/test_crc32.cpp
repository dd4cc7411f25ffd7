#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gpipm_bag/crc32.hpp"

using gpipm::bag::Crc32;
using gpipm::bag::crc32;

namespace {

// Bitwise reference implementation, independent of the table-driven one under test.
std::uint32_t reference_crc32(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint8_t byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
  }
  return crc ^ 0xFFFFFFFFu;
}

}  // namespace

TEST(Crc32, MatchesTheStandardCheckValue) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32(check.data(), check.size()), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
  const std::string fox = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(crc32(fox.data(), fox.size()), 0x414FA339u);
}

TEST(Crc32, AgreesWithBitwiseReferenceForAllLengthsAndAlignments) {
  std::vector<std::uint8_t> bytes(300);
  std::uint32_t state = 12345;
  for (auto& byte : bytes) {
    state = state * 1103515245u + 12345u;
    byte = static_cast<std::uint8_t>(state >> 16);
  }
  for (std::size_t start = 0; start < 9; ++start) {
    for (std::size_t length = 0; start + length <= bytes.size(); length += 7) {
      const std::vector<std::uint8_t> slice(bytes.begin() + start, bytes.begin() + start + length);
      ASSERT_EQ(crc32(slice.data(), slice.size()), reference_crc32(slice)) << "start " << start << " length " << length;
    }
  }
}

TEST(Crc32, IncrementalUpdatesEqualOneShot) {
  std::vector<std::uint8_t> bytes(10007);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 31 + (i >> 5));
  const std::uint32_t whole = crc32(bytes.data(), bytes.size());
  for (std::size_t split : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{4095},
                            bytes.size()}) {
    Crc32 crc;
    crc.update(bytes.data(), split);
    crc.update(bytes.data() + split, bytes.size() - split);
    EXPECT_EQ(crc.value(), whole) << "split at " << split;
  }
  Crc32 crc;
  crc.update(bytes.data(), 100);
  crc.reset();
  crc.update(bytes.data(), bytes.size());
  EXPECT_EQ(crc.value(), whole);
  bytes[5000] ^= 1;
  EXPECT_NE(crc32(bytes.data(), bytes.size()), whole);
}

TEST(Crc32, AppendingAKnownBlockCrcEqualsReadingTheBlock) {
  std::vector<unsigned char> a(1000), b(77777);
  for (size_t i = 0; i < a.size(); ++i) a[i] = static_cast<unsigned char>(i * 7);
  for (size_t i = 0; i < b.size(); ++i) b[i] = static_cast<unsigned char>(i * 13 + 5);
  gpipm::bag::Crc32 read, appended;
  read.update(a.data(), a.size());
  read.update(b.data(), b.size());
  appended.update(a.data(), a.size());
  appended.append(gpipm::bag::crc32(b.data(), b.size()), b.size());
  EXPECT_EQ(appended.value(), read.value());
}
