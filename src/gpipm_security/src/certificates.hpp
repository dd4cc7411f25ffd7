#pragma once
// The X.509 and S/MIME steps a DDS Security keystore needs: EC P-256 keys (one of the two key types the DDS
// Security specification's builtin authentication accepts), a self-signed CA, certificates it issues, and S/MIME
// signatures of the governance and permissions documents in the form Cyclone's access-control plugin verifies
// (detached, text).
#include <string>

#include "openssl_objects.hpp"

namespace gpipm::security {

Key make_private_key();

// Self-signed, CA:TRUE, may sign certificates; valid from a day ago for `days`.
Certificate make_ca_certificate(EVP_PKEY* key, const std::string& common_name, int days);

// For `subject_key`, signed by the CA; subject O=gpipm, CN=common_name.
Certificate issue_certificate(EVP_PKEY* subject_key, const std::string& common_name, X509* ca, EVP_PKEY* ca_key,
                              int days);

// The subject as the access-control plugin prints it (RFC 2253), e.g. "CN=perception,O=gpipm".
std::string subject_name(X509* certificate);

// S/MIME (multipart/signed, detached, text) of `document`, signed by the CA.
std::string smime_sign(const std::string& document, X509* signer, EVP_PKEY* signer_key);

// PEM files; keys are written readable by their owner only. Errors name the file.
void write_pem(const std::string& path, X509* certificate);
void write_pem(const std::string& path, EVP_PKEY* key);
Certificate read_certificate(const std::string& path);
Key read_private_key(const std::string& path);

void write_text_file(const std::string& path, const std::string& text, bool private_to_owner = false);

}  // namespace gpipm::security
