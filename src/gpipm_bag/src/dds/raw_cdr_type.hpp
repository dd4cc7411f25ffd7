#pragma once
// A DDS type that is nothing but its serialized bytes: a writer of this type publishes recorded CDR
// exactly as it was received (encapsulation header included), without knowing the type's layout.
// Matching with typed readers is by type name. Only keyless types can be replayed this way (every
// sample is one instance), which is what recorded gpipm topics are.
#include <cstddef>
#include <cstdint>
#include <string>

struct ddsi_sertype;
struct ddsi_serdata;

namespace gpipm::bag::detail {

// A new sertype named `type_name`, to be handed to dds_create_topic_sertype (which takes ownership).
ddsi_sertype* make_raw_cdr_sertype(const std::string& type_name);

// A serdata holding a copy of `size` bytes (the first 4 the encapsulation header), with one reference
// for the caller (dds_writecdr consumes it).
ddsi_serdata* make_raw_cdr_serdata(const ddsi_sertype* type, const std::uint8_t* data, std::size_t size);

}  // namespace gpipm::bag::detail
