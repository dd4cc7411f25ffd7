#ifndef GPIPM_INTERFACES__CDR_WRITER_HPP_
#define GPIPM_INTERFACES__CDR_WRITER_HPP_

// Writes a C++ message as plain CDR (XCDR1, this machine's byte order), the representation rmw_cyclonedds and
// Cyclone write for ROS 2's @final, keyless types. Serializing is two passes: CdrSizer measures the body, then
// CdrWriter fills a buffer of exactly that size, so that a large message needs one allocation and no growth.
// Both see the same generated calls (MessageTraits<T>::cdr_size / to_cdr) in the same order.
//
// Alignment is relative to the start of the body, the byte after the 4-byte encapsulation header, and caps at 8.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gpipm_interfaces {

// Thrown when a message cannot be serialized: a string or sequence longer than CDR's 2^32-1 bound.
class CdrWriteError : public std::length_error {
 public:
  using std::length_error::length_error;
};

namespace detail {
inline std::size_t cdr_pad(std::size_t offset, std::size_t size) {
  const std::size_t a = size > 8 ? 8 : size;
  return (a - offset % a) % a;
}
uint32_t cdr_length(std::size_t n, const char* where);  // throws CdrWriteError past 2^32-1
// A bounded string or sequence (IDL `string<N>`, `sequence<T, N>`) longer than its bound: CdrWriteError.
void check_bound(std::size_t size, std::size_t bound, const char* where);
}  // namespace detail

class CdrSizer {
 public:
  explicit CdrSizer(std::size_t start = 0) : pos_(start) {}
  std::size_t size() const { return pos_; }

  template <class T>
  void primitive(const T&, const char*) { add(sizeof(T), sizeof(T)); }
  void boolean(bool, const char*) { ++pos_; }
  void string(const std::string& s, const char* where) {
    add(4, 4);
    pos_ += detail::cdr_length(s.size() + 1, where);
  }
  template <class T, std::size_t N>
  void primitive_array(const std::array<T, N>&, const char*) {
    if (N) add(sizeof(T), sizeof(T) * N);
  }
  template <class T>
  void primitive_sequence(const std::vector<T>& v, const char* where) {
    add(4, 4);
    (void)detail::cdr_length(v.size(), where);
    if (v.empty()) return;
    if constexpr (std::is_same_v<T, bool>) pos_ += v.size();
    else add(sizeof(T), sizeof(T) * v.size());
  }
  void string_sequence(const std::vector<std::string>& v, const char* where) {
    sequence_length(v.size(), where);
    for (const std::string& s : v) string(s, where);
  }
  void sequence_length(std::size_t n, const char* where) {
    add(4, 4);
    (void)detail::cdr_length(n, where);
  }

 private:
  void add(std::size_t align, std::size_t bytes) { pos_ += detail::cdr_pad(pos_, align) + bytes; }
  std::size_t pos_;
};

class CdrWriter {
 public:
  // `body` has room for exactly what a CdrSizer measured for the same message.
  CdrWriter(unsigned char* body, std::size_t size) : origin_(body), pos_(body), end_(body + size) {}
  std::size_t written() const { return static_cast<std::size_t>(pos_ - origin_); }

  template <class T>
  void primitive(const T& value, const char*) {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "primitive(): arithmetic, not bool");
    align(sizeof(T));
    put(&value, sizeof(T));
  }
  void boolean(bool value, const char*) {
    const unsigned char b = value ? 1 : 0;
    put(&b, 1);
  }
  void string(const std::string& s, const char* where) {
    const uint32_t n = detail::cdr_length(s.size() + 1, where);
    primitive(n, where);
    put(s.c_str(), n);  // with its NUL
  }
  template <class T, std::size_t N>
  void primitive_array(const std::array<T, N>& values, const char* where) {
    block(values.data(), N, where);
  }
  template <class T>
  void primitive_sequence(const std::vector<T>& values, const char* where) {
    const uint32_t n = detail::cdr_length(values.size(), where);
    primitive(n, where);
    if constexpr (std::is_same_v<T, bool>) {
      for (bool b : values) boolean(b, where);
    } else {
      block(values.data(), n, where);
    }
  }
  void string_sequence(const std::vector<std::string>& values, const char* where) {
    sequence_length(values.size(), where);
    for (const std::string& s : values) string(s, where);
  }
  void sequence_length(std::size_t n, const char* where) { primitive(detail::cdr_length(n, where), where); }

 private:
  template <class T>
  void block(const T* values, std::size_t n, const char* where) {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "block(): arithmetic, not bool");
    (void)where;
    if (n == 0) return;
    align(sizeof(T));
    put(values, n * sizeof(T));
  }
  void align(std::size_t size) {
    const std::size_t pad = detail::cdr_pad(written(), size);
    check(pad);
    std::memset(pos_, 0, pad);
    pos_ += pad;
  }
  void put(const void* data, std::size_t n) {
    check(n);
    std::memcpy(pos_, data, n);
    pos_ += n;
  }
  void check(std::size_t n) const {
    if (n > static_cast<std::size_t>(end_ - pos_))
      throw std::logic_error("CdrWriter: the message changed between measuring and writing it");
  }
  unsigned char* origin_;
  unsigned char* pos_;
  unsigned char* end_;
};

}  // namespace gpipm_interfaces

#endif  // GPIPM_INTERFACES__CDR_WRITER_HPP_
