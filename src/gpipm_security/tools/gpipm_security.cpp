// gpipm security: make and inspect DDS Security keystores (installed as gpipm-security; `gpipm security ...`).
#include <gpipm/command_options.hpp>
#include <gpipm_security/keystore.hpp>

#include <filesystem>
#include <iostream>
#include <stdexcept>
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

// A topic as the permissions take it: a name or pattern from the root, or "*" (every topic).
bool is_topic(const std::string& a) { return !a.empty() && (a[0] == '/' || a == "*"); }

// `--publish /a /b robot`: a topic option takes the topics after it and stops at the first other argument, which
// is an ENCLAVE again. CLI11 has no such stop rule (a list option takes everything up to the next option), so this
// one part stays by hand: each topic becomes its own `--publish=TOPIC` before CLI11 reads the line.
std::vector<std::string> one_topic_per_option(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a != "--publish" && a != "--subscribe") {
      out.push_back(a);
      continue;
    }
    const std::size_t before = out.size();
    while (i + 1 < args.size() && is_topic(args[i + 1])) out.push_back(a + "=" + args[++i]);
    if (out.size() == before) throw std::invalid_argument(a + " needs a topic (a name from /, or *)");
  }
  return out;
}

struct CreateOptions {
  std::vector<std::string> names;  // KEYSTORE, then the enclaves
  gpipm::security::TopicPermissions permissions;
  bool restricted = false;
  int days = 3650;
};

CreateOptions parse_create(const std::vector<std::string>& args) {
  CreateOptions o;
  std::vector<std::string> publish, subscribe;
  const CLI::Validator topic(
      [](std::string& t) { return is_topic(t) ? std::string() : "'" + t + "' is not a topic (a name from /, or *)"; },
      "TOPIC");
  CLI::App app;
  app.set_help_flag();  // main prints the usage for --help
  app.add_option("--publish", publish)->allow_extra_args(false)->check(topic);
  app.add_option("--subscribe", subscribe)->allow_extra_args(false)->check(topic);
  app.add_option("--days", o.days)->check(CLI::Range(1, 36500));
  app.add_option("KEYSTORE ENCLAVE", o.names);
  gpipm::command_line::parse_options(app, one_topic_per_option(args));
  if (o.names.empty()) throw std::invalid_argument("create: name the KEYSTORE directory");
  o.restricted = app.count("--publish") + app.count("--subscribe") > 0;
  if (o.restricted) o.permissions = {publish, subscribe};
  return o;
}

int create(const std::vector<std::string>& args) {
  const CreateOptions o = parse_create(args);
  auto ks = gpipm::security::Keystore::open_or_create(o.names[0], o.days);
  std::cout << (ks.created() ? "created" : "opened") << " keystore " << ks.layout().keystore << "\n";
  for (auto e = o.names.begin() + 1; e != o.names.end(); ++e) {
    ks.create_enclave(*e, o.permissions);
    std::cout << "enclave " << *e << ": " << ks.layout().enclave_dir(*e)
              << (o.restricted ? " (listed topics only)" : " (every topic)") << "\n";
  }
  return 0;
}

int list(const std::vector<std::string>& args) {
  std::vector<std::string> names;
  CLI::App app;
  app.set_help_flag();  // main prints the usage for --help
  app.add_option("KEYSTORE", names);
  gpipm::command_line::parse_options(app, args);
  if (names.size() != 1) throw std::invalid_argument("list: name one KEYSTORE");
  const gpipm::KeystoreLayout layout{names[0]};
  if (!std::filesystem::exists(layout.ca_certificate()))
    throw std::invalid_argument("'" + names[0] + "' is not a keystore (no " + layout.ca_certificate() + ")");
  const auto ks = gpipm::security::Keystore::open_or_create(names[0]);  // opens it: the CA is there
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
