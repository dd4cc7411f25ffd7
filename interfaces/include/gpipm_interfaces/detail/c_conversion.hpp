#ifndef GPIPM_INTERFACES__DETAIL__C_CONVERSION_HPP_
#define GPIPM_INTERFACES__DETAIL__C_CONVERSION_HPP_

// Building blocks of the generated MessageTraits::to_c / from_c. `where` is the member's
// qualified name ("gpipm_interfaces::msg::PointCloud2.data") for error messages.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

#include "gpipm_interfaces/c_arena.hpp"
#include "gpipm_interfaces/message_traits.hpp"

namespace gpipm_interfaces::detail {

// `size` as a DDS sequence length; throws std::length_error naming `where` above 2^32-1.
uint32_t checked_length(std::size_t size, const char* where);

// Throws std::runtime_error naming `where` when a C sequence claims elements but has no buffer.
void check_c_sequence(uint32_t length, const void* buffer, const char* where);

// The string's characters for a C sample; throws std::invalid_argument naming `where` if it
// holds a NUL, which the C side would silently cut off.
char* string_to_c(const std::string& value, const char* where);

inline void string_from_c(const char* value, std::string& out) {
  if (value == nullptr) {
    out.clear();
  } else {
    out.assign(value);
  }
}

template <class Sequence, class T>
void set_sequence(Sequence& sequence, T* buffer, uint32_t length) {
  sequence._maximum = length;
  sequence._length = length;
  sequence._buffer = buffer;
  sequence._release = false;  // the buffer is borrowed; DDS must never free it
}

// Points the C sequence at the vector's storage: no copy.
template <class T, class Sequence>
void borrow_sequence(const std::vector<T>& values, Sequence& sequence, const char* where) {
  static_assert(std::is_same_v<std::remove_pointer_t<decltype(sequence._buffer)>, T>,
                "C and C++ element types differ");
  const uint32_t length = checked_length(values.size(), where);
  set_sequence(sequence, length == 0 ? nullptr : const_cast<T*>(values.data()), length);
}

// std::vector<bool> has no contiguous bool storage, so booleans are copied into the arena.
template <class Sequence>
void bool_sequence_to_c(const std::vector<bool>& values, Sequence& sequence, gpipm::CArena& arena,
                        const char* where) {
  const uint32_t length = checked_length(values.size(), where);
  bool* buffer = arena.alloc_array<bool>(length);
  std::copy(values.begin(), values.end(), buffer);
  set_sequence(sequence, buffer, length);
}

template <class Sequence>
void string_sequence_to_c(const std::vector<std::string>& values, Sequence& sequence,
                          gpipm::CArena& arena, const char* where) {
  const uint32_t length = checked_length(values.size(), where);
  char** buffer = arena.alloc_array<char*>(length);
  for (uint32_t i = 0; i < length; ++i) {
    buffer[i] = string_to_c(values[i], where);
  }
  set_sequence(sequence, buffer, length);
}

template <class T, class Sequence>
void struct_sequence_to_c(const std::vector<T>& values, Sequence& sequence, gpipm::CArena& arena,
                          const char* where) {
  using CElement = std::remove_pointer_t<decltype(sequence._buffer)>;
  static_assert(std::is_same_v<CElement, typename gpipm::MessageTraits<T>::CType>,
                "C and C++ element types differ");
  const uint32_t length = checked_length(values.size(), where);
  CElement* buffer = arena.alloc_array<CElement>(length);
  for (uint32_t i = 0; i < length; ++i) {
    gpipm::MessageTraits<T>::to_c(values[i], buffer[i], arena);
  }
  set_sequence(sequence, buffer, length);
}

// Primitive (including boolean) sequences.
template <class Sequence, class T>
void sequence_from_c(const Sequence& sequence, std::vector<T>& out, const char* where) {
  check_c_sequence(sequence._length, sequence._buffer, where);
  if (sequence._length == 0) {
    out.clear();
  } else {
    out.assign(sequence._buffer, sequence._buffer + sequence._length);
  }
}

template <class Sequence>
void string_sequence_from_c(const Sequence& sequence, std::vector<std::string>& out,
                            const char* where) {
  check_c_sequence(sequence._length, sequence._buffer, where);
  out.resize(sequence._length);
  for (uint32_t i = 0; i < sequence._length; ++i) {
    string_from_c(sequence._buffer[i], out[i]);
  }
}

template <class Sequence, class T>
void struct_sequence_from_c(const Sequence& sequence, std::vector<T>& out, const char* where) {
  check_c_sequence(sequence._length, sequence._buffer, where);
  out.resize(sequence._length);
  for (uint32_t i = 0; i < sequence._length; ++i) {
    gpipm::MessageTraits<T>::from_c(sequence._buffer[i], out[i]);
  }
}

// Fixed arrays: the sizes and element types must match exactly.
template <class T, std::size_t N>
void array_to_c(const std::array<T, N>& values, T (&out)[N]) {
  std::copy(values.begin(), values.end(), std::begin(out));
}

template <class T, std::size_t N>
void array_from_c(const T (&values)[N], std::array<T, N>& out) {
  std::copy(std::begin(values), std::end(values), out.begin());
}

}  // namespace gpipm_interfaces::detail

#endif  // GPIPM_INTERFACES__DETAIL__C_CONVERSION_HPP_
