#include "gpipm_interfaces/cdr_reader.hpp"

#include <cstdio>

namespace gpipm_interfaces {
namespace {

// Encapsulation identifiers (DDS-XTypes 1.3, 7.6.3.1.2), the first two bytes, big-endian.
constexpr uint16_t kCdrBe = 0x0000, kCdrLe = 0x0001;    // XCDR1, @final
constexpr uint16_t kCdr2Be = 0x0006, kCdr2Le = 0x0007;  // XCDR2, @final

bool host_is_little_endian() {
  const uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

}  // namespace

CdrReader::CdrReader(const void* data, std::size_t size, const char* type_name) : type_name_(type_name) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  if (size < 4)
    throw CdrError(std::string(type_name) + ": serialized sample of " + std::to_string(size) +
                   " bytes has no encapsulation header");
  const uint16_t id = static_cast<uint16_t>(bytes[0] << 8 | bytes[1]);
  bool little = false;
  switch (id) {
    case kCdrBe: break;
    case kCdrLe: little = true; break;
    case kCdr2Be: xcdr2_ = true; break;
    case kCdr2Le: xcdr2_ = true; little = true; break;
    default: {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%04x", id);
      throw CdrError(std::string(type_name) + ": unsupported encapsulation " + hex +
                     " (only plain CDR and XCDR2 of @final types are read)");
    }
  }
  swap_ = little != host_is_little_endian();
  origin_ = bytes + 4;
  pos_ = origin_;
  end_ = bytes + size;
}

void CdrReader::align(std::size_t size) {
  const std::size_t a = xcdr2_ && size > 4 ? 4 : size;
  const std::size_t offset = static_cast<std::size_t>(pos_ - origin_);
  const std::size_t pad = (a - offset % a) % a;
  // Padding past the end is caught by the read that follows it.
  pos_ += pad <= remaining() ? pad : remaining();
}

void CdrReader::need(std::size_t bytes, const char* where) const {
  if (bytes > static_cast<std::size_t>(end_ - pos_))
    throw CdrError(std::string(type_name_) + ": sample ends inside " + where + " (needs " + std::to_string(bytes) +
                   " more bytes at offset " + std::to_string(pos_ - origin_) + ", has " +
                   std::to_string(end_ - pos_) + ")");
}

uint32_t CdrReader::length(std::size_t min_bytes, const char* where) {
  uint32_t n = 0;
  primitive(n, where);
  if (min_bytes > 0 && static_cast<uint64_t>(n) * min_bytes > remaining())
    throw CdrError(std::string(type_name_) + ": " + where + " claims " + std::to_string(n) + " elements but only " +
                   std::to_string(remaining()) + " bytes follow");
  return n;
}

void CdrReader::skip_dheader(const char* where) {
  if (!xcdr2_) return;
  uint32_t bytes = 0;
  primitive(bytes, where);
  if (bytes > remaining())
    throw CdrError(std::string(type_name_) + ": " + where + " says it holds " + std::to_string(bytes) +
                   " bytes but only " + std::to_string(remaining()) + " follow");
}

void CdrReader::boolean(bool& value, const char* where) {
  need(1, where);
  if (*pos_ > 1)
    throw CdrError(std::string(type_name_) + ": " + where + " holds " + std::to_string(*pos_) +
                   ", not a boolean (0 or 1)");
  value = *pos_ == 1;
  ++pos_;
}

void CdrReader::string(std::string& value, const char* where) {
  // The length counts the terminating NUL, which must be there.
  const uint32_t n = length(1, where);
  if (n == 0 || pos_[n - 1] != '\0')
    throw CdrError(std::string(type_name_) + ": " + where + " is not a NUL-terminated string");
  value.assign(reinterpret_cast<const char*>(pos_), n - 1);
  pos_ += n;
}

void CdrReader::string_sequence(std::vector<std::string>& values, const char* where) {
  skip_dheader(where);
  const uint32_t n = length(5, where);  // each string takes a length and a NUL at least
  values.resize(n);
  for (auto& v : values) string(v, where);
}

uint32_t CdrReader::struct_sequence_length(const char* where) {
  skip_dheader(where);
  return length(1, where);
}

namespace detail {
void check_read_bound(std::size_t size, std::size_t bound, const char* where) {
  if (size > bound)
    throw CdrError(std::string(where) + ": " + std::to_string(size) + " elements, more than its bound of " +
                   std::to_string(bound));
}
}  // namespace detail

}  // namespace gpipm_interfaces
