#include "gpipm_container/host_placement.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <stdexcept>

namespace gpipm::launch {

namespace {

bool valid_name(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) return false;
  return s != "." && s != "..";
}

std::string this_host_name() {
  char name[256] = {0};
  ::gethostname(name, sizeof name - 1);
  return name;
}

}  // namespace

std::string ip_command() {
  for (const char* p : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"})
    if (::access(p, X_OK) == 0) return p;
  return {};
}

bool network_namespace_exists(const std::string& name) {
  struct stat st {};
  return valid_name(name) && ::stat(("/run/netns/" + name).c_str(), &st) == 0;
}

void HostPlacement::map(const std::string& text) {
  const auto eq = text.find('=');
  const std::string name = text.substr(0, eq), netns = eq == std::string::npos ? "" : text.substr(eq + 1);
  if (eq == std::string::npos || !valid_name(name) || !valid_name(netns)) {
    throw std::invalid_argument("host mapping '" + text +
                                "' is not NAME=NETNS (letters, digits, '-', '_' and '.' on each side)");
  }
  mapped_[name] = netns;
}

void HostPlacement::map_all(const std::string& list) {
  std::size_t start = 0;
  while (start <= list.size()) {
    const auto comma = list.find(',', start);
    const std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) map(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
}

std::vector<std::string> HostPlacement::command_prefix(const std::string& host, const std::string& what) const {
  if (host.empty()) return {};
  std::string netns;
  if (const auto it = mapped_.find(host); it != mapped_.end()) {
    netns = it->second;
    if (!network_namespace_exists(netns)) {
      throw std::runtime_error(what + ": host '" + host + "' is mapped to network namespace '" + netns +
                               "', which does not exist (see `ip netns list`)");
    }
  } else if (network_namespace_exists(host)) {
    netns = host;
  } else if (host == "localhost" || host == this_host_name()) {
    return {};
  } else {
    throw std::runtime_error(what + ": host '" + host + "' is not this machine ('" + this_host_name() +
                             "') and no network namespace stands for it: map one with --host " + host +
                             "=NETNS or GPIPM_HOSTS, or create it with `ip netns add " + host + "`");
  }
  const std::string ip = ip_command();
  if (ip.empty()) throw std::runtime_error(what + ": host '" + host + "' needs `ip` (Debian package iproute2)");
  if (::geteuid() != 0) {
    throw std::runtime_error(what + ": host '" + host + "' is network namespace '" + netns +
                             "'; entering it (ip netns exec) needs root");
  }
  return {ip, "netns", "exec", netns};
}

}  // namespace gpipm::launch
