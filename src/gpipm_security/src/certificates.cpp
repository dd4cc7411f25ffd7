#include "certificates.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509v3.h>

#include <cerrno>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace gpipm::security {

void throw_openssl_error(const std::string& what) {
  std::string reasons;
  for (unsigned long e = ERR_get_error(); e != 0; e = ERR_get_error()) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    reasons += (reasons.empty() ? "" : "; ") + std::string(buf);
  }
  throw std::runtime_error(what + (reasons.empty() ? "" : ": " + reasons));
}

namespace {

void check(int ok, const std::string& what) {
  if (ok <= 0) throw_openssl_error(what);
}

// A 128-bit random serial, as RFC 5280 advises against predictable ones.
void set_random_serial(X509* x) {
  unsigned char bytes[16];
  check(RAND_bytes(bytes, sizeof bytes), "random certificate serial");
  bytes[0] &= 0x7f;  // positive
  std::unique_ptr<BIGNUM, OpenSslDeleter<BIGNUM, BN_free>> bn(BN_bin2bn(bytes, sizeof bytes, nullptr));
  if (!bn) throw_openssl_error("certificate serial");
  check(BN_to_ASN1_INTEGER(bn.get(), X509_get_serialNumber(x)) != nullptr, "certificate serial");
}

void add_extension(X509* x, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, x, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (ext == nullptr) throw_openssl_error(std::string("certificate extension ") + OBJ_nid2sn(nid));
  const int ok = X509_add_ext(x, ext, -1);
  X509_EXTENSION_free(ext);
  check(ok, "adding a certificate extension");
}

Certificate new_certificate(EVP_PKEY* subject_key, const std::string& common_name, int days) {
  Certificate x(X509_new());
  if (!x) throw_openssl_error("new certificate");
  check(X509_set_version(x.get(), 2), "certificate version");
  set_random_serial(x.get());
  // From a day ago, so that a clock a little behind on another host still accepts it.
  check(X509_gmtime_adj(X509_getm_notBefore(x.get()), -24L * 3600) != nullptr, "certificate validity");
  check(X509_gmtime_adj(X509_getm_notAfter(x.get()), static_cast<long>(days) * 24 * 3600) != nullptr,
        "certificate validity");
  check(X509_set_pubkey(x.get(), subject_key), "certificate key");
  X509_NAME* name = X509_get_subject_name(x.get());
  const auto add = [name](const char* field, const std::string& value) {
    check(X509_NAME_add_entry_by_txt(name, field, MBSTRING_UTF8,
                                     reinterpret_cast<const unsigned char*>(value.c_str()), -1, -1, 0),
          "certificate subject");
  };
  add("O", "gpipm");
  add("CN", common_name);
  return x;
}

}  // namespace

Key make_private_key() {
  Key key(EVP_EC_gen("P-256"));
  if (!key) throw_openssl_error("generating an EC P-256 key");
  return key;
}

Certificate make_ca_certificate(EVP_PKEY* key, const std::string& common_name, int days) {
  Certificate x = new_certificate(key, common_name, days);
  check(X509_set_issuer_name(x.get(), X509_get_subject_name(x.get())), "CA issuer");
  add_extension(x.get(), x.get(), NID_basic_constraints, "critical,CA:TRUE");
  add_extension(x.get(), x.get(), NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  add_extension(x.get(), x.get(), NID_subject_key_identifier, "hash");
  check(X509_sign(x.get(), key, EVP_sha256()), "signing the CA certificate");
  return x;
}

Certificate issue_certificate(EVP_PKEY* subject_key, const std::string& common_name, X509* ca, EVP_PKEY* ca_key,
                              int days) {
  Certificate x = new_certificate(subject_key, common_name, days);
  check(X509_set_issuer_name(x.get(), X509_get_subject_name(ca)), "certificate issuer");
  add_extension(x.get(), ca, NID_basic_constraints, "critical,CA:FALSE");
  add_extension(x.get(), ca, NID_key_usage, "critical,digitalSignature,keyAgreement");
  add_extension(x.get(), ca, NID_subject_key_identifier, "hash");
  add_extension(x.get(), ca, NID_authority_key_identifier, "keyid");
  check(X509_sign(x.get(), ca_key, EVP_sha256()), "signing the certificate of '" + common_name + "'");
  return x;
}

std::string subject_name(X509* certificate) {
  Bio bio(BIO_new(BIO_s_mem()));
  if (!bio) throw_openssl_error("memory BIO");
  check(X509_NAME_print_ex(bio.get(), X509_get_subject_name(certificate), 0, XN_FLAG_RFC2253) >= 0 ? 1 : 0,
        "printing a subject name");
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

std::string smime_sign(const std::string& document, X509* signer, EVP_PKEY* signer_key) {
  const int flags = PKCS7_DETACHED | PKCS7_TEXT;
  Bio in(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())));
  if (!in) throw_openssl_error("memory BIO");
  Pkcs7 p7(PKCS7_sign(signer, signer_key, nullptr, in.get(), flags));
  if (!p7) throw_openssl_error("S/MIME signing");
  // The detached content is read again for the multipart body.
  Bio again(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())));
  Bio out(BIO_new(BIO_s_mem()));
  if (!again || !out) throw_openssl_error("memory BIO");
  check(SMIME_write_PKCS7(out.get(), p7.get(), again.get(), flags), "writing S/MIME");
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<size_t>(n));
}

namespace {

Bio open_for_writing(const std::string& path, bool private_to_owner) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, private_to_owner ? 0600 : 0644);
  if (fd < 0) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  if (private_to_owner) ::fchmod(fd, 0600);  // also when the file was there with wider rights
  FILE* f = ::fdopen(fd, "w");
  if (f == nullptr) {
    ::close(fd);
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  }
  Bio bio(BIO_new_fp(f, BIO_CLOSE));
  if (!bio) {
    std::fclose(f);
    throw_openssl_error("cannot write '" + path + "'");
  }
  return bio;
}

Bio open_for_reading(const std::string& path) {
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) throw_openssl_error("cannot read '" + path + "'");
  return bio;
}

}  // namespace

void write_pem(const std::string& path, X509* certificate) {
  Bio out = open_for_writing(path, false);
  check(PEM_write_bio_X509(out.get(), certificate), "writing '" + path + "'");
  check(BIO_flush(out.get()), "writing '" + path + "'");
}

void write_pem(const std::string& path, EVP_PKEY* key) {
  Bio out = open_for_writing(path, true);
  check(PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr),
        "writing '" + path + "'");
  check(BIO_flush(out.get()), "writing '" + path + "'");
}

Certificate read_certificate(const std::string& path) {
  Bio in = open_for_reading(path);
  Certificate x(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!x) throw_openssl_error("'" + path + "' is not a PEM certificate");
  return x;
}

Key read_private_key(const std::string& path) {
  Bio in = open_for_reading(path);
  Key k(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr));
  if (!k) throw_openssl_error("'" + path + "' is not a PEM private key (without a pass phrase)");
  return k;
}

void write_text_file(const std::string& path, const std::string& text, bool private_to_owner) {
  Bio out = open_for_writing(path, private_to_owner);
  check(BIO_write(out.get(), text.data(), static_cast<int>(text.size())) == static_cast<int>(text.size()) ? 1 : 0,
        "writing '" + path + "'");
  check(BIO_flush(out.get()), "writing '" + path + "'");
}

}  // namespace gpipm::security
