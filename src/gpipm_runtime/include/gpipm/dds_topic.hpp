#pragma once
// Creates the DDS topic behind a ROS-style name ("/a/b" -> "rt/a/b", services "rq/..Request", "rr/..Reply"), with
// the raw CDR type of the given DDS type name (raw_cdr_type.hpp), as rmw_cyclonedds does.
#include <dds/dds.h>

#include <string>

#include "gpipm/context.hpp"
#include "gpipm/dds_entity.hpp"
#include "gpipm/names.hpp"

struct ddsi_sertype;

namespace gpipm {

// `*sertype` is set to the type the topic uses (it stays the topic's: Cyclone may swap ours for an equal one it
// already has). Throws DdsError naming the topic and the type.
DdsEntity create_dds_topic(Context& context, const std::string& fqn, NameKind kind, const char* type_name,
                           const ddsi_sertype** sertype);

}  // namespace gpipm
