#include "gpipm_security/keystore.hpp"

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "certificates.hpp"

namespace gpipm::security {

namespace fs = std::filesystem;

namespace {

// Every domain id Cyclone's access-control plugin accepts in a document (0..230; ids 231 and 232 cannot be secured).
constexpr const char* kAllDomains = "<domains><id_range><min>0</min><max>230</max></id_range></domains>";

std::string utc_date(std::time_t t) {
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

// Every participant publishes and reads the ROS 2 graph (which nodes it holds) on ros_discovery_info, a DDS topic
// without the "rt/" prefix; as sros2 does, a limited enclave may still use it.
std::string topic_list(const std::vector<std::string>& patterns) {
  std::string out = "<topics><topic>ros_discovery_info</topic>";
  for (const auto& p : patterns) out += "<topic>" + dds_topic_pattern(p) + "</topic>";
  return out + "</topics>";
}

void create_directories(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create directory '" + dir + "': " + ec.message());
}

}  // namespace

std::string dds_topic_pattern(const std::string& pattern) {
  if (pattern == "*") return pattern;
  if (pattern.empty() || pattern[0] != '/')
    throw std::invalid_argument("topic permission '" + pattern +
                                "' is not an absolute topic name or pattern (like /sensor/points or /perception/*)");
  if (pattern.find_first_of("<>&\"'") != std::string::npos)
    throw std::invalid_argument("topic permission '" + pattern + "' has characters a topic name cannot have");
  return "rt" + pattern;  // gpipm topics are "rt" + their name in DDS (names.cpp)
}

std::string governance_document() {
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )") + kAllDomains + R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_document(const std::string& enclave, const std::string& subject_name,
                                 const TopicPermissions& permissions, int days_valid) {
  const std::time_t now = std::time(nullptr);
  std::string rule = std::string("<allow_rule>") + kAllDomains;
  if (!permissions.publish.empty()) rule += "<publish>" + topic_list(permissions.publish) + "</publish>";
  if (!permissions.subscribe.empty()) rule += "<subscribe>" + topic_list(permissions.subscribe) + "</subscribe>";
  rule += "</allow_rule>";
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
     xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")") + enclave + R"(">
      <subject_name>)" + subject_name + R"(</subject_name>
      <validity><not_before>)" + utc_date(now - 24 * 3600) + "</not_before><not_after>" +
         utc_date(now + static_cast<std::time_t>(days_valid) * 24 * 3600) + R"(</not_after></validity>
      )" + rule + R"(
      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
}

Keystore Keystore::open_or_create(const std::string& directory, int days_valid) {
  if (days_valid < 1) throw std::invalid_argument("keystore validity must be at least one day");
  KeystoreLayout layout{fs::absolute(directory).lexically_normal().string()};
  const bool has_ca = fs::exists(layout.ca_certificate()) || fs::exists(layout.ca_private_key());
  if (has_ca) {
    // Both halves must be there and belong together; a half-made keystore is reported, not overwritten.
    Certificate ca = read_certificate(layout.ca_certificate());
    Key key = read_private_key(layout.ca_private_key());
    if (X509_check_private_key(ca.get(), key.get()) != 1)
      throw std::runtime_error("keystore '" + layout.keystore + "': " + layout.ca_private_key() +
                               " is not the key of " + layout.ca_certificate());
    if (!fs::exists(layout.governance()))
      write_text_file(layout.governance(), smime_sign(governance_document(), ca.get(), key.get()));
    return Keystore(layout, days_valid, false);
  }
  create_directories(layout.keystore + "/enclaves");
  Key key = make_private_key();
  Certificate ca = make_ca_certificate(key.get(), "gpipm keystore CA", days_valid);
  write_pem(layout.ca_private_key(), key.get());
  write_pem(layout.ca_certificate(), ca.get());
  const std::string governance = governance_document();
  write_text_file(layout.governance_xml(), governance);
  write_text_file(layout.governance(), smime_sign(governance, ca.get(), key.get()));
  return Keystore(layout, days_valid, true);
}

void Keystore::create_enclave(const std::string& name, const TopicPermissions& permissions) {
  if (!is_valid_enclave_name(name))
    throw std::invalid_argument("'" + name + "' is not an enclave name (letters, digits, '_', '-', '.')");
  Certificate ca = read_certificate(layout_.ca_certificate());
  Key ca_key = read_private_key(layout_.ca_private_key());
  // A bad topic pattern fails here, before any file is written.
  for (const auto* list : {&permissions.publish, &permissions.subscribe})
    for (const auto& p : *list) dds_topic_pattern(p);
  create_directories(layout_.enclave_dir(name));
  Key key = make_private_key();
  Certificate cert = issue_certificate(key.get(), name, ca.get(), ca_key.get(), days_valid_);
  const std::string document = permissions_document(name, subject_name(cert.get()), permissions, days_valid_);
  write_pem(layout_.private_key(name), key.get());
  write_pem(layout_.certificate(name), cert.get());
  write_text_file(layout_.permissions_xml(name), document);
  write_text_file(layout_.permissions(name), smime_sign(document, ca.get(), ca_key.get()));
}

std::vector<std::string> Keystore::enclaves() const {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(layout_.keystore + "/enclaves", ec))
    if (e.is_directory(ec) && fs::exists(layout_.permissions(e.path().filename().string())))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace gpipm::security
