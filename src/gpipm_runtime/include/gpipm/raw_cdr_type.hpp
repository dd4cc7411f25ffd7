#pragma once
// A DDS type that is nothing but its serialized bytes, as rmw_cyclonedds's own sertype is: every gpipm topic uses
// it. Writers publish CDR exactly as it is given (encapsulation header included) and readers receive the bytes as
// they came, without Cyclone knowing the layout; the C++ message types (de)serialize themselves
// (gpipm_interfaces/cdr_*.hpp). Endpoints announce no XTypes type information, so matching is by DDS type name
// alone, exactly as with ROS 2 nodes. Only keyless types (every sample one instance): all ROS 2 messages are.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "gpipm/cdr_buffer_pool.hpp"

struct ddsi_sertype;
struct ddsi_serdata;

namespace gpipm {

// A new sertype named `type_name`, to be handed to dds_create_topic_sertype (which takes ownership).
ddsi_sertype* make_raw_cdr_sertype(const std::string& type_name);

// A serdata holding a copy of `size` bytes (the first 4 the encapsulation header), with one reference
// for the caller (dds_writecdr consumes it).
ddsi_serdata* make_raw_cdr_serdata(const ddsi_sertype* type, const std::uint8_t* data, std::size_t size);

// Fills the CDR body of a sample: `size` bytes at `body` (after the encapsulation header).
using CdrBodyWriter = std::function<void(unsigned char* body, std::size_t size)>;

// A serdata of `type` with a `body_size`-byte CDR body written by `fill`, behind an XCDR1 header in this machine's
// byte order, in a block from `pool` (given back when DDS frees the sample) or, without a pool, a block of its own.
// One reference for the caller (dds_writecdr consumes it). What `fill` throws is passed on, nothing leaks.
ddsi_serdata* make_cdr_serdata(const ddsi_sertype* type, std::size_t body_size, const CdrBodyWriter& fill,
                               const std::shared_ptr<CdrBufferPool>& pool);

// The serialized bytes of a serdata of a raw CDR type (encapsulation header first), e.g. one taken with
// dds_takecdr from a reader of such a topic.
const unsigned char* raw_cdr_bytes(const ddsi_serdata* serdata, std::size_t* size);

}  // namespace gpipm
