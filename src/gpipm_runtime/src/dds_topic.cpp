#include "gpipm/dds_topic.hpp"

#include "gpipm/dds_error.hpp"
#include "gpipm/raw_cdr_type.hpp"

namespace gpipm {

DdsEntity create_dds_topic(Context& context, const std::string& fqn, NameKind kind, const char* type_name,
                           const ddsi_sertype** sertype) {
  const std::string dds_name = to_dds_topic_name(fqn, kind);
  const char* what = kind == NameKind::Topic ? "topic" : kind == NameKind::Request ? "request topic" : "reply topic";
  ddsi_sertype* st = make_raw_cdr_sertype(type_name);
  // Cyclone takes the sertype, and may swap it for an equal one it already has.
  const dds_entity_t topic =
      dds_create_topic_sertype(context.participant(), dds_name.c_str(), &st, nullptr, nullptr, nullptr);
  DdsEntity entity(dds_check_entity(topic, std::string("creating ") + what + " '" + fqn + "' of type " + type_name));
  if (sertype) *sertype = st;
  return entity;
}

}  // namespace gpipm
