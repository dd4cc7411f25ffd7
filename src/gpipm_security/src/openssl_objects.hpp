#pragma once
// OpenSSL objects owned by unique_ptr (one deleter each), and the error text of the calling thread's OpenSSL
// error queue, so that every failure names the step and OpenSSL's reason.
#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>

#include <memory>
#include <string>

namespace gpipm::security {

template <class T, void (*Free)(T*)>
struct OpenSslDeleter {
  void operator()(T* p) const { Free(p); }
};

using Key = std::unique_ptr<EVP_PKEY, OpenSslDeleter<EVP_PKEY, EVP_PKEY_free>>;
using Certificate = std::unique_ptr<X509, OpenSslDeleter<X509, X509_free>>;
using Bio = std::unique_ptr<BIO, OpenSslDeleter<BIO, BIO_free_all>>;
using Pkcs7 = std::unique_ptr<PKCS7, OpenSslDeleter<PKCS7, PKCS7_free>>;

// "what: reason[; reason...]" from OpenSSL's error queue (which it empties); throws std::runtime_error.
[[noreturn]] void throw_openssl_error(const std::string& what);

}  // namespace gpipm::security
