#ifndef GPIPM_INTERFACES__CDR_READER_HPP_
#define GPIPM_INTERFACES__CDR_READER_HPP_

// Reads a serialized sample (the bytes DDS carries, encapsulation header first) straight into the C++
// message: one copy from the network buffer, where going through the idlc C struct costs two. Handles the
// representations Cyclone writes for our @final types: plain CDR (XCDR1, 8-byte alignment) and XCDR2 (4-byte
// alignment, a DHEADER before sequences of non-primitive elements), in either byte order. Every read is
// bounds-checked; a short or inconsistent buffer throws CdrError naming the type and the member.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace gpipm_interfaces {

class CdrError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
// A bounded string or sequence read with more elements than its bound: CdrError.
void check_read_bound(std::size_t size, std::size_t bound, const char* where);
}  // namespace detail

class CdrReader {
 public:
  // `data` holds `size` bytes starting with the 4-byte encapsulation header; `type_name` is for errors.
  CdrReader(const void* data, std::size_t size, const char* type_name);

  bool xcdr2() const { return xcdr2_; }
  bool swap_bytes() const { return swap_; }
  std::size_t remaining() const { return end_ - pos_; }

  template <class T>
  void primitive(T& value, const char* where) {
    static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, "primitive(): arithmetic, not bool");
    align(sizeof(T));
    need(sizeof(T), where);
    std::memcpy(&value, pos_, sizeof(T));
    pos_ += sizeof(T);
    if (swap_) value = byte_swapped(value);
  }
  void boolean(bool& value, const char* where);
  void string(std::string& value, const char* where);

  template <class T, std::size_t N>
  void primitive_array(std::array<T, N>& values, const char* where) {
    primitive_block(values.data(), N, where);
  }
  template <class T>
  void primitive_sequence(std::vector<T>& values, const char* where) {
    const uint32_t n = length(sizeof(T), where);
    if constexpr (std::is_same_v<T, bool>) {
      values.resize(n);
      for (uint32_t i = 0; i < n; ++i) {
        bool b = false;
        boolean(b, where);
        values[i] = b;
      }
    } else {
      // resize() keeps a recycled message's capacity; the bytes then arrive in one memcpy.
      values.resize(n);
      primitive_block(values.data(), n, where);
    }
  }
  void string_sequence(std::vector<std::string>& values, const char* where);

  // Sequences of structs: the element count (after XCDR2's DHEADER); each element's bytes are at least one.
  uint32_t struct_sequence_length(const char* where);

 private:
  template <class T>
  void primitive_block(T* out, std::size_t n, const char* where) {
    if (n == 0) return;
    align(sizeof(T));
    need(n * sizeof(T), where);
    std::memcpy(out, pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    if (swap_ && sizeof(T) > 1)
      for (std::size_t i = 0; i < n; ++i) out[i] = byte_swapped(out[i]);
  }
  template <class T>
  static T byte_swapped(T value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    std::memcpy(&value, bytes, sizeof(T));
    return value;
  }
  void align(std::size_t size);
  void need(std::size_t bytes, const char* where) const;
  // A sequence's element count, checked against what is left (each element takes at least `min_bytes`).
  uint32_t length(std::size_t min_bytes, const char* where);
  void skip_dheader(const char* where);

  const unsigned char* origin_;  // alignment is relative to the byte after the encapsulation header
  const unsigned char* pos_;
  const unsigned char* end_;
  const char* type_name_;
  bool swap_ = false;
  bool xcdr2_ = false;
};

}  // namespace gpipm_interfaces

#endif  // GPIPM_INTERFACES__CDR_READER_HPP_
