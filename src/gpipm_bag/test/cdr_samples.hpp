#pragma once
// CDR payloads for the export tests: a hand-written builder (either byte order, XCDR1 or XCDR2) for
// small and malformed cases, and, with gpipm_interfaces, the bytes Cyclone's own serializer writes
// for a generated message.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#if GPIPM_BAG_HAVE_INTERFACES
#include "gpipm_interfaces/cdr_writer.hpp"

#include "gpipm_bag/recorded_message.hpp"
#include "gpipm_interfaces/message_traits.hpp"
#include "sensor_msgs/msg/point_field.hpp"
#endif

namespace gpipm::bag::test {

class CdrBuilder {
 public:
  CdrBuilder(bool big_endian, bool xcdr2) : big_(big_endian), xcdr2_(xcdr2) {
    bytes_ = {0x00, static_cast<std::uint8_t>((xcdr2 ? 0x06 : 0x00) | (big_endian ? 0 : 1)), 0x00, 0x00};
  }
  CdrBuilder& u8(std::uint8_t v) { return put(&v, 1); }
  CdrBuilder& u16(std::uint16_t v) { return put(&v, 2); }
  CdrBuilder& u32(std::uint32_t v) { return put(&v, 4); }
  CdrBuilder& i32(std::int32_t v) { return put(&v, 4); }
  CdrBuilder& u64(std::uint64_t v) { return put(&v, 8); }
  CdrBuilder& f32(float v) { return put(&v, 4); }
  CdrBuilder& f64(double v) { return put(&v, 8); }
  CdrBuilder& str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
    return *this;
  }
  CdrBuilder& raw(const std::vector<std::uint8_t>& b) {
    bytes_.insert(bytes_.end(), b.begin(), b.end());
    return *this;
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  CdrBuilder& put(const void* v, std::size_t n) {
    const std::size_t a = xcdr2_ && n > 4 ? 4 : n;
    while ((bytes_.size() - 4) % a) bytes_.push_back(0);
    unsigned char b[8];
    std::memcpy(b, v, n);
    const std::uint16_t probe = 1;
    const bool host_little = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if (big_ == host_little)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    bytes_.insert(bytes_.end(), b, b + n);
    return *this;
  }
  bool big_;
  bool xcdr2_;
  std::vector<std::uint8_t> bytes_;
};

#if GPIPM_BAG_HAVE_INTERFACES
// The serialized sample (encapsulation header first) as gpipm writes it: plain CDR, little endian.
template <class T>
std::vector<std::uint8_t> cdr_of(const T& msg) {
  return gpipm::bag::encode_recorded(msg);
}
#endif

#ifdef GPIPM_BAG_HAVE_INTERFACES
// x, y, z, intensity as float32 at offsets 0, 4, 8, 12 (a 16-byte point).
inline std::vector<sensor_msgs::msg::PointField> xyzi_float_fields() {
  std::vector<sensor_msgs::msg::PointField> fields;
  const char* names[] = {"x", "y", "z", "intensity"};
  for (std::uint32_t i = 0; i < 4; ++i) {
    sensor_msgs::msg::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = 7;  // FLOAT32
    f.count = 1;
    fields.push_back(f);
  }
  return fields;
}
#endif

}  // namespace gpipm::bag::test
