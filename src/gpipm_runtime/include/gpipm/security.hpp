#pragma once
// DDS Security for a process: authentication with X.509 certificates, access control with signed governance and
// permissions documents, and encryption, through the security plugins Cyclone DDS ships. The credentials come from
// a keystore made by `gpipm security create`; each process uses one enclave of it (its identity and permissions).
//   GPIPM_SECURITY_KEYSTORE=DIR   turns security on (empty or unset: plain DDS, the default)
//   GPIPM_SECURITY_ENCLAVE=NAME   the enclave (the launcher sets it to each container's or node's name)
// Keystore layout, shared by the writer (gpipm_security) and this reader:
//   DIR/ca.cert.pem                            the identity and permissions CA
//   DIR/governance.p7s                         the domain's rules, signed by the CA
//   DIR/enclaves/NAME/{cert.pem,key.pem,permissions.p7s}
#include <dds/dds.h>

#include <optional>
#include <string>
#include <vector>

namespace gpipm {

struct KeystoreLayout {
  std::string keystore;
  std::string ca_certificate() const { return keystore + "/ca.cert.pem"; }
  std::string ca_private_key() const { return keystore + "/ca.key.pem"; }
  std::string governance_xml() const { return keystore + "/governance.xml"; }
  std::string governance() const { return keystore + "/governance.p7s"; }
  std::string enclave_dir(const std::string& enclave) const { return keystore + "/enclaves/" + enclave; }
  std::string certificate(const std::string& enclave) const { return enclave_dir(enclave) + "/cert.pem"; }
  std::string private_key(const std::string& enclave) const { return enclave_dir(enclave) + "/key.pem"; }
  std::string permissions_xml(const std::string& enclave) const { return enclave_dir(enclave) + "/permissions.xml"; }
  std::string permissions(const std::string& enclave) const { return enclave_dir(enclave) + "/permissions.p7s"; }
};

struct SecurityCredentials {
  std::string keystore;
  std::string enclave;
};

// Enclave names become a certificate's common name and a directory: letters, digits, '_', '-' and '.'.
bool is_valid_enclave_name(const std::string& name);

// The credentials the environment asks for, or nothing when security is off. Throws when the keystore is set but
// the enclave is not, or names something that is not there.
std::optional<SecurityCredentials> security_from_environment();

// The files an enclave of a keystore lacks (empty: complete).
std::vector<std::string> missing_security_files(const SecurityCredentials& credentials);

// Adds the dds.sec.* properties that make a participant created with `qos` secure. Throws when a file is missing
// or this Cyclone DDS has no security plugins.
void add_security_properties(dds_qos_t* qos, const SecurityCredentials& credentials);

}  // namespace gpipm
