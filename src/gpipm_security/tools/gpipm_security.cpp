// gpipm security: make and inspect DDS Security keystores (installed as gpipm-security; `gpipm security ...`).
#include <gpipm_security/keystore.hpp>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "usage: gpipm security create KEYSTORE [ENCLAVE ...] [--publish TOPIC ...] [--subscribe TOPIC ...] [--days N]\n"
    "       gpipm security list KEYSTORE\n"
    "  create makes KEYSTORE's CA and signed governance when it has none (an existing CA is kept), then one\n"
    "  enclave per ENCLAVE: a key, a certificate from the CA, and permissions signed by the CA. An enclave named\n"
    "  again is replaced. Without --publish/--subscribe an enclave may use every topic and service; with either,\n"
    "  exactly the topics listed (names or patterns with * ? [...], e.g. /perception/*). Defaults: --days 3650\n"
    "  (how long the CA and the certificates are valid), every topic.\n"
    "  list prints the enclaves of KEYSTORE, one a line.\n"
    "  The launcher runs each container and node as the enclave of its name and itself as 'launcher':\n"
    "    gpipm launch FILE ... with GPIPM_SECURITY_KEYSTORE=KEYSTORE (or the launch file's set_env).\n"
    "  One process by hand: GPIPM_SECURITY_KEYSTORE=KEYSTORE GPIPM_SECURITY_ENCLAVE=NAME gpipm topic echo ...\n";

int create(const std::vector<std::string>& args) {
  std::string keystore;
  std::vector<std::string> enclaves;
  gpipm::security::TopicPermissions permissions;
  bool restricted = false;
  int days = 3650;
  std::vector<std::string>* list = nullptr;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--publish" || a == "--subscribe") {
      if (!restricted) permissions = {{}, {}};
      restricted = true;
      list = a == "--publish" ? &permissions.publish : &permissions.subscribe;
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a topic");
      continue;
    }
    if (a == "--days") {
      if (i + 1 >= args.size()) throw std::invalid_argument("--days needs a number");
      char* end = nullptr;
      const long d = std::strtol(args[++i].c_str(), &end, 10);
      if (*end != '\0' || d < 1 || d > 36500) throw std::invalid_argument("--days '" + args[i] + "': 1..36500");
      days = static_cast<int>(d);
      list = nullptr;
      continue;
    }
    if (a.size() > 1 && a[0] == '-') throw std::invalid_argument("unknown option '" + a + "'");
    if (list != nullptr && !a.empty() && (a[0] == '/' || a == "*")) {
      list->push_back(a);
      continue;
    }
    list = nullptr;
    (keystore.empty() ? keystore : enclaves.emplace_back()) = a;
  }
  if (keystore.empty()) throw std::invalid_argument("create: name the KEYSTORE directory");
  auto ks = gpipm::security::Keystore::open_or_create(keystore, days);
  std::cout << (ks.created() ? "created" : "opened") << " keystore " << ks.layout().keystore << "\n";
  for (const auto& e : enclaves) {
    ks.create_enclave(e, permissions);
    std::cout << "enclave " << e << ": " << ks.layout().enclave_dir(e)
              << (restricted ? " (listed topics only)" : " (every topic)") << "\n";
  }
  return 0;
}

int list(const std::vector<std::string>& args) {
  if (args.size() != 1) throw std::invalid_argument("list: name one KEYSTORE");
  const gpipm::KeystoreLayout layout{args[0]};
  if (!std::filesystem::exists(layout.ca_certificate()))
    throw std::invalid_argument("'" + args[0] + "' is not a keystore (no " + layout.ca_certificate() + ")");
  const auto ks = gpipm::security::Keystore::open_or_create(args[0]);  // opens it: the CA is there
  for (const auto& e : ks.enclaves()) std::cout << e << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "-h") {
    std::cout << kUsage;
    return words.empty() ? 2 : 0;
  }
  try {
    const std::vector<std::string> rest(words.begin() + 1, words.end());
    for (const auto& w : rest)
      if (w == "--help" || w == "-h") {  // every command's help is the one usage: it is short
        std::cout << kUsage;
        return 0;
      }
    if (words[0] == "create") return create(rest);
    if (words[0] == "list") return list(rest);
    std::cerr << "gpipm security: unknown command '" << words[0] << "'\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "gpipm security: error: " << e.what() << "\n";
    return 1;
  }
}
