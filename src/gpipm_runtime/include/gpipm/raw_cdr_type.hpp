#pragma once
// A DDS type that is nothing but its serialized bytes: a writer of this type publishes CDR exactly as it is given
// (encapsulation header included), without knowing the type's layout. The recorder's player writes recorded
// samples this way, and a publisher with a buffer pool (publisher.hpp) its own, serialized into pooled blocks.
// Matching with typed readers is by type name; such writers announce no XTypes type information. Only keyless
// types can be written this way (every sample is one instance), which all gpipm messages are.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "gpipm/cdr_buffer_pool.hpp"

struct ddsi_sertype;
struct ddsi_serdata;
struct dds_topic_descriptor;

namespace gpipm {

// A new sertype named `type_name`, to be handed to dds_create_topic_sertype (which takes ownership).
ddsi_sertype* make_raw_cdr_sertype(const std::string& type_name);

// A serdata holding a copy of `size` bytes (the first 4 the encapsulation header), with one reference
// for the caller (dds_writecdr consumes it).
ddsi_serdata* make_raw_cdr_serdata(const ddsi_sertype* type, const std::uint8_t* data, std::size_t size);

// The C sample of `descriptor`'s type serialized (XCDR1, this machine's byte order) into a block from `pool`,
// as a serdata of `type` that gives the block back to the pool when DDS frees it. One reference for the caller.
// Throws std::runtime_error when the sample cannot be serialized (a bound exceeded).
ddsi_serdata* serialize_into_pool(const ddsi_sertype* type, const dds_topic_descriptor* descriptor,
                                  const void* c_sample, const std::shared_ptr<CdrBufferPool>& pool);

}  // namespace gpipm
