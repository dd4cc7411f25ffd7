#pragma once
// A DDS Security keystore on disk (layout in gpipm/security.hpp): one CA that is both the identity and the
// permissions CA, the domain's governance signed by it, and enclaves, each a certificate, its private key and
// signed permissions. A process runs as one enclave (GPIPM_SECURITY_ENCLAVE); the launcher gives each container
// and node its own, named after it.
//
// Governance (every domain 0..232): unauthenticated participants are not admitted, joining is access-controlled,
// discovery and liveliness are encrypted, and every topic is read- and write-access-controlled with encrypted
// metadata and data.
#include <gpipm/security.hpp>

#include <string>
#include <vector>

namespace gpipm::security {

// What an enclave may publish and subscribe to: gpipm topic names ("/sensor/points") or patterns of them with
// *, ? and [...] ("/perception/*"). "*" alone is everything, services and parameters included; topic patterns
// cover topics only (a node whose parameters are served needs "*").
struct TopicPermissions {
  std::vector<std::string> publish{"*"};
  std::vector<std::string> subscribe{"*"};
};

class Keystore {
 public:
  // Opens the keystore in `directory`, making the CA and the governance first when it has none. The CA is never
  // replaced: enclaves made earlier stay valid.
  static Keystore open_or_create(const std::string& directory, int days_valid = 3650);

  // Makes (or replaces) an enclave: a new key, a certificate from the CA, and permissions signed by the CA.
  void create_enclave(const std::string& name, const TopicPermissions& permissions = {});

  // Names of the enclaves present, sorted.
  std::vector<std::string> enclaves() const;

  const KeystoreLayout& layout() const { return layout_; }
  bool created() const { return created_; }  // whether open_or_create made the CA

 private:
  Keystore(KeystoreLayout layout, int days_valid, bool created)
      : layout_(std::move(layout)), days_valid_(days_valid), created_(created) {}
  KeystoreLayout layout_;
  int days_valid_;
  bool created_;
};

// The documents, as text (exposed for tests and for users who sign them with their own CA).
std::string governance_document();
std::string permissions_document(const std::string& enclave, const std::string& subject_name,
                                 const TopicPermissions& permissions, int days_valid);

// A gpipm topic pattern as the DDS topic pattern the permissions list ("*" stays "*"); throws on a relative name.
std::string dds_topic_pattern(const std::string& pattern);

}  // namespace gpipm::security
