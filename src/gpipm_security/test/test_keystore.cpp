// The keystore on disk: what `gpipm security create` makes must be what Cyclone's plugins accept (certificates
// from the CA, S/MIME documents that verify against it, subject names that match), and mistakes are refused
// before anything is written.
#include <gtest/gtest.h>
#include <openssl/pem.h>
#include <openssl/x509_vfy.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "certificates.hpp"
#include "gpipm_security/keystore.hpp"

namespace fs = std::filesystem;
using namespace gpipm::security;
using gpipm::KeystoreLayout;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag = "a")
      : path(fs::temp_directory_path() / ("gpipm_keystore_" + std::to_string(::getpid()) + "_" +
                                          ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                                          tag)) {
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

// What the access-control plugin does with a signed document: S/MIME read, verified with the CA as the only trust.
std::string verify_smime(const std::string& path, X509* ca) {
  const std::string text = slurp(path);
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  Bio content_owner(content);
  if (!p7) return "not S/MIME";
  std::unique_ptr<X509_STORE, OpenSslDeleter<X509_STORE, X509_STORE_free>> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) return "does not verify";
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  std::string document(data, static_cast<size_t>(n));
  document.erase(std::remove(document.begin(), document.end(), '\r'), document.end());  // S/MIME text is CRLF
  return document;
}

bool issued_by(X509* cert, X509* ca) {
  std::unique_ptr<X509_STORE, OpenSslDeleter<X509_STORE, X509_STORE_free>> store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  std::unique_ptr<X509_STORE_CTX, OpenSslDeleter<X509_STORE_CTX, X509_STORE_CTX_free>> ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  return X509_verify_cert(ctx.get()) == 1;
}

}  // namespace

TEST(Keystore, CaGovernanceAndEnclaveVerifyAgainstTheCa) {
  TempDir dir;
  Keystore ks = Keystore::open_or_create(dir.path.string());
  EXPECT_TRUE(ks.created());
  ks.create_enclave("perception_container");
  const auto& k = ks.layout();
  Certificate ca = read_certificate(k.ca_certificate());
  Certificate cert = read_certificate(k.certificate("perception_container"));
  EXPECT_TRUE(issued_by(cert.get(), ca.get()));
  EXPECT_EQ(subject_name(cert.get()), "CN=perception_container,O=gpipm");
  EXPECT_EQ(verify_smime(k.governance(), ca.get()), governance_document());
  const std::string permissions = verify_smime(k.permissions("perception_container"), ca.get());
  EXPECT_EQ(permissions, slurp(k.permissions_xml("perception_container")));
  EXPECT_NE(permissions.find("<max>230</max>"), std::string::npos);
  EXPECT_NE(permissions.find("<subject_name>CN=perception_container,O=gpipm</subject_name>"), std::string::npos);
  EXPECT_NE(permissions.find("<topic>*</topic>"), std::string::npos);
  EXPECT_TRUE(gpipm::missing_security_files({k.keystore, "perception_container"}).empty());
  // Private keys are for their owner only.
  struct stat st{};
  ASSERT_EQ(::stat(k.private_key("perception_container").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  ASSERT_EQ(::stat(k.ca_private_key().c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
}

TEST(Keystore, ReopeningKeepsTheCaSoEarlierEnclavesStayValid) {
  TempDir dir;
  Keystore::open_or_create(dir.path.string()).create_enclave("a");
  const std::string ca_before = slurp(KeystoreLayout{dir.path.string()}.ca_certificate());
  Keystore again = Keystore::open_or_create(dir.path.string());
  EXPECT_FALSE(again.created());
  again.create_enclave("b");
  EXPECT_EQ(slurp(again.layout().ca_certificate()), ca_before);
  EXPECT_EQ(again.enclaves(), (std::vector<std::string>{"a", "b"}));
  Certificate ca = read_certificate(again.layout().ca_certificate());
  Certificate a = read_certificate(again.layout().certificate("a"));
  EXPECT_TRUE(issued_by(a.get(), ca.get()));
}

TEST(Keystore, AnotherKeystoresCaDoesNotVouchForThisOne) {
  TempDir one("one"), other("other");
  Keystore::open_or_create(one.path.string()).create_enclave("x");
  Keystore::open_or_create(other.path.string());
  Certificate x = read_certificate(KeystoreLayout{one.path.string()}.certificate("x"));
  Certificate foreign_ca = read_certificate(KeystoreLayout{other.path.string()}.ca_certificate());
  EXPECT_FALSE(issued_by(x.get(), foreign_ca.get()));
  EXPECT_EQ(verify_smime(KeystoreLayout{one.path.string()}.permissions("x"), foreign_ca.get()), "does not verify");
}

TEST(Keystore, TopicPatternsBecomeDdsNamesAndOnlyThoseAreGranted) {
  TempDir dir;
  Keystore ks = Keystore::open_or_create(dir.path.string());
  ks.create_enclave("camera", TopicPermissions{{"/sensor/*"}, {}});
  const std::string p = slurp(ks.layout().permissions_xml("camera"));
  EXPECT_NE(p.find("<publish><topics><topic>ros_discovery_info</topic><topic>rt/sensor/*</topic></topics></publish>"),
            std::string::npos);
  EXPECT_EQ(p.find("<subscribe>"), std::string::npos);
  EXPECT_EQ(dds_topic_pattern("*"), "*");
  EXPECT_EQ(dds_topic_pattern("/perception/objects"), "rt/perception/objects");
}

TEST(Keystore, BadInputIsRefusedBeforeAnythingIsWritten) {
  TempDir dir;
  Keystore ks = Keystore::open_or_create(dir.path.string());
  EXPECT_THROW(ks.create_enclave("a/b"), std::invalid_argument);
  EXPECT_THROW(ks.create_enclave(""), std::invalid_argument);
  try {
    ks.create_enclave("cam", TopicPermissions{{"sensor/points"}, {}});
    FAIL() << "a relative topic was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'sensor/points'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(ks.layout().enclave_dir("cam")));
  EXPECT_THROW(ks.create_enclave("x", TopicPermissions{{"/a<b"}, {}}), std::invalid_argument);
  EXPECT_THROW(Keystore::open_or_create(dir.path.string(), 0), std::invalid_argument);
}

TEST(Keystore, AKeyThatIsNotTheCasIsReportedNotOverwritten) {
  TempDir dir("dir"), other("other");
  Keystore::open_or_create(dir.path.string());
  Keystore::open_or_create(other.path.string());
  const KeystoreLayout k{dir.path.string()};
  fs::remove(k.ca_private_key());
  fs::copy_file(KeystoreLayout{other.path.string()}.ca_private_key(), k.ca_private_key());
  const std::string key_before = slurp(k.ca_private_key());
  try {
    Keystore::open_or_create(dir.path.string());
    FAIL() << "a mismatched CA key was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is not the key of"), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(k.ca_private_key()), key_before);
  fs::remove(k.ca_certificate());
  EXPECT_THROW(Keystore::open_or_create(dir.path.string()), std::runtime_error);  // half a CA
}

TEST(Keystore, EnvironmentSelectsTheEnclave) {
  ::unsetenv("GPIPM_SECURITY_KEYSTORE");
  ::unsetenv("GPIPM_SECURITY_ENCLAVE");
  EXPECT_FALSE(gpipm::security_from_environment().has_value());
  ::setenv("GPIPM_SECURITY_KEYSTORE", "/tmp/ks", 1);
  EXPECT_THROW(gpipm::security_from_environment(), std::invalid_argument);  // no enclave named
  ::setenv("GPIPM_SECURITY_ENCLAVE", "../x", 1);
  EXPECT_THROW(gpipm::security_from_environment(), std::invalid_argument);
  ::setenv("GPIPM_SECURITY_ENCLAVE", "camera", 1);
  const auto c = gpipm::security_from_environment();
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->enclave, "camera");
  ::unsetenv("GPIPM_SECURITY_KEYSTORE");
  ::unsetenv("GPIPM_SECURITY_ENCLAVE");
}
