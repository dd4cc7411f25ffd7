#pragma once
// A typed message read back from a recording: the stored CDR (encapsulation header first) decoded into the C++
// message. A sample that does not decode throws, naming the file, the message's sequence and its topic. And the
// way back, for tools and tests that write recordings of typed messages.
// Header-only; it needs gpipm_interfaces (gpipm_bag_dds brings it).
#include <gpipm_interfaces/cdr_reader.hpp>
#include <gpipm_interfaces/cdr_writer.hpp>
#include <gpipm_interfaces/message_traits.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpipm_bag/mcap_reader.hpp"

namespace gpipm::bag {

template <class T>
T decode_recorded(const MessageView& m, const std::string& path) {
  T out;
  try {
    gpipm_interfaces::CdrReader in(m.data, m.size, gpipm::MessageTraits<T>::type_name);
    gpipm::MessageTraits<T>::from_cdr(in, out);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": message " + std::to_string(m.sequence) + " on " + m.channel->topic + ": " +
                             e.what());
  }
  return out;
}

// `msg` as the recorder stores it: plain CDR, little endian, the encapsulation header first.
template <class T>
std::vector<std::uint8_t> encode_recorded(const T& msg) {
  using Traits = gpipm::MessageTraits<T>;
  gpipm_interfaces::CdrSizer sizer;
  Traits::cdr_size(msg, sizer);
  std::vector<std::uint8_t> out(4 + sizer.size());
  out[1] = 0x01;
  gpipm_interfaces::CdrWriter writer(out.data() + 4, sizer.size());
  Traits::to_cdr(msg, writer);
  return out;
}

}  // namespace gpipm::bag
