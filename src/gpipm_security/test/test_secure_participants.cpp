// DDS Security between real processes: security_probe publishes or subscribes as the credentials its environment
// names. Valid credentials from one keystore talk; no credentials, another CA's credentials, or permissions that do
// not cover the topic get nothing through, in either direction.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "gpipm_security/keystore.hpp"

namespace fs = std::filesystem;
using gpipm::security::Keystore;
using gpipm::security::TopicPermissions;

namespace {

struct Result {
  int exit_code = -1;
  std::string output;
};

// The probe as a process, started now and collected by finish().
class Probe {
 public:
  Probe(const std::string& keystore, const std::string& enclave, const std::string& mode, const std::string& topic,
        double seconds) {
    std::string env = keystore.empty() ? "env -u GPIPM_SECURITY_KEYSTORE"
                                       : "env GPIPM_SECURITY_KEYSTORE=" + keystore + " GPIPM_SECURITY_ENCLAVE=" + enclave;
    const std::string cmd = env + " " + SECURITY_PROBE + " " + mode + " " + topic + " " + std::to_string(seconds) +
                            " 2>&1";
    pipe_ = ::popen(cmd.c_str(), "r");
  }
  // Reads output until a line starts with `word` (true) or the probe ends (false).
  bool wait_for_line(const std::string& word) {
    char buf[512];
    while (pipe_ != nullptr && std::fgets(buf, sizeof buf, pipe_) != nullptr) {
      output_ += buf;
      if (std::string(buf).rfind(word, 0) == 0) return true;
    }
    return false;
  }
  Result finish() {
    Result r;
    if (pipe_ == nullptr) return r;
    char buf[512];
    r.output = std::move(output_);
    while (std::fgets(buf, sizeof buf, pipe_) != nullptr) r.output += buf;
    const int status = ::pclose(pipe_);
    pipe_ = nullptr;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
  }
  ~Probe() {
    if (pipe_ != nullptr) finish();
  }

 private:
  FILE* pipe_ = nullptr;
  std::string output_;  // read by wait_for_line
};

long count_after(const std::string& output, const std::string& word) {
  const auto at = output.rfind(word + " ");
  return at == std::string::npos ? -1 : std::stol(output.substr(at + word.size() + 1));
}

class SecureParticipants : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("gpipm_secure_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    Keystore ours = Keystore::open_or_create((root_ / "ours").string());
    ours.create_enclave("talker");
    ours.create_enclave("listener");
    ours.create_enclave("narrow", TopicPermissions{{"/allowed/*"}, {"/allowed/*"}});
    Keystore::open_or_create((root_ / "theirs").string()).create_enclave("talker");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static std::string ours() { return (root_ / "ours").string(); }
  static std::string theirs() { return (root_ / "theirs").string(); }

  // A subscriber (6 s) and a publisher (5 s, starting once the subscriber's reader exists, or the subscriber was
  // refused) on one topic; returns (received, matched).
  static std::pair<Result, Result> exchange(const std::string& pub_keystore, const std::string& pub_enclave,
                                            const std::string& sub_keystore, const std::string& sub_enclave,
                                            const std::string& topic) {
    Probe sub(sub_keystore, sub_enclave, "sub", topic, 6.0);
    sub.wait_for_line("reading");  // or it ended, refused: the publisher must then get nothing through either
    Probe pub(pub_keystore, pub_enclave, "pub", topic, 5.0);
    Result p = pub.finish();
    Result s = sub.finish();
    return {p, s};
  }

  static fs::path root_;
};

fs::path SecureParticipants::root_;

TEST_F(SecureParticipants, ValidCredentialsFromOneKeystoreTalk) {
  const auto [pub, sub] = exchange(ours(), "talker", ours(), "listener", "/chatter");
  ASSERT_EQ(pub.exit_code, 0) << pub.output;
  ASSERT_EQ(sub.exit_code, 0) << sub.output;
  EXPECT_EQ(count_after(pub.output, "matched"), 1) << pub.output;
  // 250 messages in 5 s; the handshake takes some of the first second.
  EXPECT_GT(count_after(sub.output, "received"), 100) << sub.output;
}

TEST_F(SecureParticipants, AParticipantWithoutCredentialsGetsNothingInEitherDirection) {
  const auto [pub, rogue_sub] = exchange(ours(), "talker", "", "", "/chatter");
  EXPECT_EQ(count_after(rogue_sub.output, "received"), 0) << rogue_sub.output;
  EXPECT_EQ(count_after(pub.output, "matched"), 0) << pub.output;
  const auto [rogue_pub, sub] = exchange("", "", ours(), "listener", "/chatter");
  EXPECT_EQ(count_after(sub.output, "received"), 0) << sub.output;
  EXPECT_EQ(count_after(rogue_pub.output, "matched"), 0) << rogue_pub.output;
}

TEST_F(SecureParticipants, CredentialsFromAnotherCaGetNothingInEitherDirection) {
  const auto [pub, rogue_sub] = exchange(ours(), "talker", theirs(), "talker", "/chatter");
  EXPECT_EQ(count_after(rogue_sub.output, "received"), 0) << rogue_sub.output;
  EXPECT_EQ(count_after(pub.output, "matched"), 0) << pub.output;
  const auto [rogue_pub, sub] = exchange(theirs(), "talker", ours(), "listener", "/chatter");
  EXPECT_EQ(count_after(sub.output, "received"), 0) << sub.output;
  EXPECT_EQ(count_after(rogue_pub.output, "matched"), 0) << rogue_pub.output;
}

TEST_F(SecureParticipants, PermissionsThatDoNotCoverATopicRefuseItButAllowTheirOwn) {
  // Outside its permissions: DDS refuses to create the reader or the writer.
  Result sub = Probe(ours(), "narrow", "sub", "/chatter", 1.0).finish();
  EXPECT_EQ(sub.exit_code, 3) << sub.output;
  EXPECT_NE(sub.output.find("error:"), std::string::npos) << sub.output;
  Result pub = Probe(ours(), "narrow", "pub", "/chatter", 1.0).finish();
  EXPECT_EQ(pub.exit_code, 3) << pub.output;
  // Inside them it works with the others of its keystore.
  const auto [talker, narrow] = exchange(ours(), "talker", ours(), "narrow", "/allowed/x");
  EXPECT_GT(count_after(narrow.output, "received"), 100) << narrow.output;
}

TEST_F(SecureParticipants, AMissingEnclaveIsAnErrorNamingTheFiles) {
  Result r = Probe(ours(), "nobody", "sub", "/chatter", 0.5).finish();
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("enclave 'nobody'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("gpipm security create"), std::string::npos) << r.output;
}

}  // namespace
