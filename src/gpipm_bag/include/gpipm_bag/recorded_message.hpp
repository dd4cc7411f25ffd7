#pragma once
// A typed message read back from a recording: the stored CDR (encapsulation header first) decoded into the C++
// message. A sample that does not decode throws, naming the file, the message's sequence and its topic.
// Header-only; it needs gpipm_interfaces (gpipm_bag_dds brings it).
#include <gpipm_interfaces/cdr_reader.hpp>
#include <gpipm_interfaces/message_traits.hpp>

#include <stdexcept>
#include <string>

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

}  // namespace gpipm::bag
