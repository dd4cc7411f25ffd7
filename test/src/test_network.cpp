#include "test_network.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <gpipm_container/host_placement.hpp>

#include "process_helpers.hpp"

namespace gpipm::system_tests {

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

std::string ip(const std::vector<std::string>& args) {
  std::vector<std::string> argv{launch::ip_command()};
  argv.insert(argv.end(), args.begin(), args.end());
  const CommandResult r = run_command(argv, 20s);
  if (r.exit_code != 0) {
    std::string cmd;
    for (const auto& a : argv) cmd += a + " ";
    throw std::runtime_error("test network: '" + cmd + "' failed: " + r.output);
  }
  return r.output;
}

// Namespaces named gpt<pid>-... whose process is gone (a test killed by its timeout).
void remove_stale_namespaces() {
  if (!fs::exists("/run/netns")) return;
  for (const auto& e : fs::directory_iterator("/run/netns")) {
    const std::string name = e.path().filename().string();
    if (name.rfind("gpt", 0) != 0) continue;
    const auto dash = name.find('-');
    if (dash == std::string::npos) continue;
    const std::string pid = name.substr(3, dash - 3);
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) == 0 || errno == EPERM) continue;
    try {
      ip({"netns", "del", name});
    } catch (const std::exception&) {
      // Another test may be removing it at the same time.
    }
  }
}

}  // namespace

std::string TestNetwork::unavailable_reason() {
  if (::geteuid() != 0) return "multi-host tests need root (network namespaces, veth pairs)";
  if (launch::ip_command().empty()) return "multi-host tests need `ip` (Debian package iproute2)";
  return {};
}

TestNetwork::TestNetwork(const std::vector<std::string>& hosts) : prefix_("gpt" + std::to_string(::getpid()) + "-") {
  const std::string why = unavailable_reason();
  if (!why.empty()) throw std::runtime_error(why);
  remove_stale_namespaces();
  try {
    switch_ = prefix_ + "switch";
    ip({"netns", "add", switch_});
    created_.push_back(switch_);
    ip({"-n", switch_, "link", "set", "lo", "up"});
    ip({"-n", switch_, "link", "add", "br0", "type", "bridge"});
    ip({"-n", switch_, "link", "set", "br0", "up"});
    int n = 1;
    for (const std::string& host : hosts) {
      const std::string ns = prefix_ + host;
      // The switch-side end is created inside the switch, the host-side end straight into the host.
      const std::string port = "p" + std::to_string(n);
      ip({"netns", "add", ns});
      created_.push_back(ns);
      ip({"-n", switch_, "link", "add", port, "type", "veth", "peer", "name", "gpipm0", "netns", ns});
      ip({"-n", switch_, "link", "set", port, "master", "br0"});
      ip({"-n", switch_, "link", "set", port, "up"});
      const std::string address = "10.213.0." + std::to_string(n);
      ip({"-n", ns, "addr", "add", address + "/24", "dev", "gpipm0"});
      ip({"-n", ns, "link", "set", "gpipm0", "up"});
      ip({"-n", ns, "link", "set", "lo", "up"});
      netns_[host] = ns;
      address_[host] = address;
      ++n;
    }
  } catch (...) {
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) run_command({launch::ip_command(), "netns", "del", *it}, 20s);
    throw;
  }
}

TestNetwork::~TestNetwork() {
  for (auto it = created_.rbegin(); it != created_.rend(); ++it) run_command({launch::ip_command(), "netns", "del", *it}, 20s);
}

const std::string& TestNetwork::netns(const std::string& host) const { return netns_.at(host); }
const std::string& TestNetwork::address(const std::string& host) const { return address_.at(host); }

std::string TestNetwork::host_map() const {
  std::string s;
  for (const auto& [host, ns] : netns_) s += (s.empty() ? "" : ",") + host + "=" + ns;
  return s;
}

std::vector<std::string> TestNetwork::on(const std::string& host, const std::vector<std::string>& argv) const {
  std::vector<std::string> a{launch::ip_command(), "netns", "exec", netns(host)};
  a.insert(a.end(), argv.begin(), argv.end());
  return a;
}

void TestNetwork::set_link(const std::string& host, bool up) const {
  ip({"-n", netns(host), "link", "set", "gpipm0", up ? "up" : "down"});
}

std::pair<unsigned long long, unsigned long long> TestNetwork::link_bytes(const std::string& host) const {
  const CommandResult r = run_command(on(host, {"/bin/cat", "/sys/class/net/gpipm0/statistics/rx_bytes",
                                                 "/sys/class/net/gpipm0/statistics/tx_bytes"}),
                                      10s);
  unsigned long long rx = 0, tx = 0;
  if (r.exit_code == 0 && std::sscanf(r.output.c_str(), "%llu %llu", &rx, &tx) == 2) return {rx, tx};
  throw std::runtime_error("test network: cannot read the statistics of " + host + "'s link: " + r.output);
}

}  // namespace gpipm::system_tests
