#pragma once
// C++ messages to and from the raw CDR serdata every gpipm topic carries (raw_cdr_type.hpp): a message alone, or a
// service request or reply behind rmw_cyclonedds's request id (writer id, sequence number), so that ROS 2 clients
// and services understand ours and we theirs.
#include <gpipm_interfaces/cdr_reader.hpp>
#include <gpipm_interfaces/cdr_writer.hpp>
#include <gpipm_interfaces/message_traits.hpp>

#include <cstdint>
#include <memory>

#include "gpipm/raw_cdr_type.hpp"

namespace gpipm {

// What rmw_cyclonedds puts in front of every request and reply: the client's id for its request writer (a 64-bit
// number that means something only to that client) and the client's sequence number for the call.
struct RequestId {
  uint64_t writer_id = 0;
  int64_t sequence_number = 0;
  bool operator==(const RequestId& o) const { return writer_id == o.writer_id && sequence_number == o.sequence_number; }
};

namespace detail {
template <class T>
ddsi_serdata* serialize(const ddsi_sertype* type, const T& msg, const RequestId* id,
                        const std::shared_ptr<CdrBufferPool>& pool) {
  using Traits = MessageTraits<T>;
  gpipm_interfaces::CdrSizer sizer;
  if (id) {
    sizer.primitive(id->writer_id, "request id");
    sizer.primitive(id->sequence_number, "request id");
  }
  Traits::cdr_size(msg, sizer);
  return make_cdr_serdata(
      type, sizer.size(),
      [&](unsigned char* body, std::size_t size) {
        gpipm_interfaces::CdrWriter out(body, size);
        if (id) {
          out.primitive(id->writer_id, "request id");
          out.primitive(id->sequence_number, "request id");
        }
        Traits::to_cdr(msg, out);
      },
      pool);
}
}  // namespace detail

// The message as a serdata of `type` (one reference for the caller), in a block of `pool` if given.
template <class T>
ddsi_serdata* serialize_message(const ddsi_sertype* type, const T& msg, const std::shared_ptr<CdrBufferPool>& pool = {}) {
  return detail::serialize(type, msg, nullptr, pool);
}

template <class T>
ddsi_serdata* serialize_request(const ddsi_sertype* type, const RequestId& id, const T& msg) {
  return detail::serialize(type, msg, &id, {});
}

// Reads a request or reply (header first) into `out` and returns its id; throws gpipm_interfaces::CdrError.
template <class T>
RequestId deserialize_request(const void* bytes, std::size_t size, T& out) {
  gpipm_interfaces::CdrReader in(bytes, size, MessageTraits<T>::type_name);
  RequestId id;
  in.primitive(id.writer_id, "request id");
  in.primitive(id.sequence_number, "request id");
  MessageTraits<T>::from_cdr(in, out);
  return id;
}

}  // namespace gpipm
