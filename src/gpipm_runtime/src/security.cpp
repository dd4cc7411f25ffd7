#include "gpipm/security.hpp"

#include <openssl/crypto.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#ifndef GPIPM_DDS_SECURITY_PLUGIN_DIR
#define GPIPM_DDS_SECURITY_PLUGIN_DIR ""
#endif

namespace gpipm {

namespace {

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

std::string file_uri(const std::string& path) { return "file:" + std::filesystem::absolute(path).string(); }

}  // namespace

bool is_valid_enclave_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name == "." || name == "..") return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

std::vector<std::string> missing_security_files(const SecurityCredentials& c) {
  const KeystoreLayout k{c.keystore};
  std::vector<std::string> missing;
  for (const std::string& f : {k.ca_certificate(), k.governance(), k.certificate(c.enclave), k.private_key(c.enclave),
                               k.permissions(c.enclave)})
    if (::access(f.c_str(), R_OK) != 0) missing.push_back(f);
  return missing;
}

std::optional<SecurityCredentials> security_from_environment() {
  const std::string keystore = env_or_empty("GPIPM_SECURITY_KEYSTORE");
  if (keystore.empty()) return std::nullopt;
  SecurityCredentials c{keystore, env_or_empty("GPIPM_SECURITY_ENCLAVE")};
  if (c.enclave.empty())
    throw std::invalid_argument("GPIPM_SECURITY_KEYSTORE='" + keystore +
                                "' is set but GPIPM_SECURITY_ENCLAVE is not: name the enclave this process uses");
  if (!is_valid_enclave_name(c.enclave))
    throw std::invalid_argument("GPIPM_SECURITY_ENCLAVE='" + c.enclave +
                                "' is not an enclave name (letters, digits, '_', '-', '.')");
  return c;
}

void add_security_properties(dds_qos_t* qos, const SecurityCredentials& c) {
  const std::string plugins = GPIPM_DDS_SECURITY_PLUGIN_DIR;
  if (plugins.empty())
    throw std::runtime_error("DDS Security was asked for (GPIPM_SECURITY_KEYSTORE) but gpipm was built without "
                             "Cyclone DDS's security plugins (libdds_security_auth.so not found at build time)");
  const auto missing = missing_security_files(c);
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw std::runtime_error("enclave '" + c.enclave + "' of keystore '" + c.keystore + "' is incomplete: missing " +
                             list + " (make it with: gpipm security create " + c.keystore + " " + c.enclave + ")");
  }
  // OpenSSL would otherwise free itself in an atexit handler while Cyclone's receive threads still decrypt with
  // it (seen as a crash in EVP_CIPHER_fetch at exit); the process's end frees everything anyway.
  if (OPENSSL_init_crypto(OPENSSL_INIT_NO_ATEXIT, nullptr) != 1)
    throw std::runtime_error("DDS Security: OpenSSL failed to initialise");
  const KeystoreLayout k{c.keystore};
  const auto prop = [qos](const char* name, const std::string& value) { dds_qset_prop(qos, name, value.c_str()); };
  prop("dds.sec.auth.library.path", plugins + "/libdds_security_auth.so");
  prop("dds.sec.auth.library.init", "init_authentication");
  prop("dds.sec.auth.library.finalize", "finalize_authentication");
  prop("dds.sec.auth.identity_ca", file_uri(k.ca_certificate()));
  prop("dds.sec.auth.identity_certificate", file_uri(k.certificate(c.enclave)));
  prop("dds.sec.auth.private_key", file_uri(k.private_key(c.enclave)));
  prop("dds.sec.access.library.path", plugins + "/libdds_security_ac.so");
  prop("dds.sec.access.library.init", "init_access_control");
  prop("dds.sec.access.library.finalize", "finalize_access_control");
  prop("dds.sec.access.permissions_ca", file_uri(k.ca_certificate()));
  prop("dds.sec.access.governance", file_uri(k.governance()));
  prop("dds.sec.access.permissions", file_uri(k.permissions(c.enclave)));
  prop("dds.sec.crypto.library.path", plugins + "/libdds_security_crypto.so");
  prop("dds.sec.crypto.library.init", "init_crypto");
  prop("dds.sec.crypto.library.finalize", "finalize_crypto");
}

}  // namespace gpipm
