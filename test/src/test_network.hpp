#pragma once
// Hosts for multi-host tests on one machine. Each host is a network namespace whose only link, `gpipm0`, is one
// end of a veth pair; the other ends are ports of one bridge in a namespace of its own (the switch). Addresses
// (10.213.0.N/24) exist only inside these namespaces: nothing of the test reaches the machine's own interfaces.
// Everything is removed by the destructor, so also when a test fails; namespaces left by a test process that
// was killed are removed by the next TestNetwork.
#include <map>
#include <string>
#include <vector>

namespace gpipm::system_tests {

class TestNetwork {
 public:
  // Creates the switch and one namespace per host. Throws std::runtime_error with the failing command and its
  // output (not root, no `ip`, no veth support).
  explicit TestNetwork(const std::vector<std::string>& hosts);
  ~TestNetwork();
  TestNetwork(const TestNetwork&) = delete;
  TestNetwork& operator=(const TestNetwork&) = delete;

  const std::string& netns(const std::string& host) const;
  const std::string& address(const std::string& host) const;
  // "host=netns,..." for GPIPM_HOSTS / gpipm launch --host.
  std::string host_map() const;
  // `argv` run on `host` (ip netns exec NETNS argv...).
  std::vector<std::string> on(const std::string& host, const std::vector<std::string>& argv) const;
  // Cuts or restores the host's link (ip link set gpipm0 down|up inside its namespace).
  void set_link(const std::string& host, bool up) const;
  // Interface statistics of a host's link: bytes received and sent.
  std::pair<unsigned long long, unsigned long long> link_bytes(const std::string& host) const;

  // Why multi-host tests cannot run here (not root, no `ip`, no network namespaces), or empty.
  static std::string unavailable_reason();

 private:
  std::string prefix_;  // gpt<pid>-
  std::string switch_;
  std::map<std::string, std::string> netns_, address_;
  std::vector<std::string> created_;
};

}  // namespace gpipm::system_tests
