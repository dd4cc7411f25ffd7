#include "gpipm_interfaces/detail/c_conversion.hpp"

#include <limits>
#include <stdexcept>

namespace gpipm_interfaces::detail {

uint32_t checked_length(std::size_t size, const char* where) {
  if (size > std::numeric_limits<uint32_t>::max()) {
    throw std::length_error(std::string(where) + ": " + std::to_string(size) +
                            " elements exceed the DDS sequence limit of 4294967295");
  }
  return static_cast<uint32_t>(size);
}

void check_c_sequence(uint32_t length, const void* buffer, const char* where) {
  if (length > 0 && buffer == nullptr) {
    throw std::runtime_error(std::string(where) + ": C sample has a sequence of length " +
                             std::to_string(length) + " without a buffer");
  }
}

char* string_to_c(const std::string& value, const char* where) {
  const std::size_t nul = value.find('\0');
  if (nul != std::string::npos) {
    throw std::invalid_argument(std::string(where) + ": string contains a NUL character at offset " +
                                std::to_string(nul) + ", which DDS strings cannot carry");
  }
  // DDS only reads it (dds_write copies); the C struct just has no const.
  return const_cast<char*>(value.c_str());
}

}  // namespace gpipm_interfaces::detail
