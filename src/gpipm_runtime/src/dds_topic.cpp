#include "gpipm/dds_topic.hpp"

#include "gpipm/dds_error.hpp"

namespace gpipm {

DdsEntity create_dds_topic(Context& context, const std::string& fqn, NameKind kind, const char* type_name,
                           const dds_topic_descriptor_t* descriptor) {
  const std::string dds_name = to_dds_topic_name(fqn, kind);
  const char* what = kind == NameKind::Topic ? "topic" : kind == NameKind::Request ? "request topic" : "reply topic";
  return DdsEntity(dds_check_entity(
      dds_create_topic(context.participant(), descriptor, dds_name.c_str(), nullptr, nullptr),
      std::string("creating ") + what + " '" + fqn + "' of type " + type_name));
}

}  // namespace gpipm
