#pragma once
// Creates the DDS topic behind a ROS-style name ("/a/b" -> "rt/a/b", services "rq/..Request", "rr/..Reply").
#include <dds/dds.h>

#include <string>

#include "gpipm/context.hpp"
#include "gpipm/dds_entity.hpp"
#include "gpipm/names.hpp"

namespace gpipm {

// Throws DdsError naming the topic and the type.
DdsEntity create_dds_topic(Context& context, const std::string& fqn, NameKind kind, const char* type_name,
                           const dds_topic_descriptor_t* descriptor);

// The same topic with the raw CDR type of that name (raw_cdr_type.hpp), for writers that serialize themselves;
// `*sertype` is set to the type the topic uses (it stays the topic's).
DdsEntity create_raw_cdr_topic(Context& context, const std::string& fqn, const char* type_name,
                               const ddsi_sertype** sertype);

}  // namespace gpipm
