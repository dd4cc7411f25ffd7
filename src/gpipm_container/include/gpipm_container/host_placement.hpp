#pragma once
// Where the launcher runs a process whose launch entry names a `host:`. On one machine a host is a network
// namespace (`ip netns`), which is how the multi-host tests run a deployment of several hosts here; the
// process is started through `ip netns exec NETNS`, so it sees only that host's interfaces.
//
// A host name resolves to, in this order:
//   1. the namespace it is mapped to (`gpipm launch --host NAME=NETNS`, or GPIPM_HOSTS="NAME=NETNS,...");
//   2. the namespace of the same name, if `ip netns` has one;
//   3. this machine itself, for "localhost" and this machine's host name.
// Anything else is an error before any process starts.
#include <map>
#include <string>
#include <vector>

namespace gpipm::launch {

class HostPlacement {
 public:
  // "NAME=NETNS". Throws std::invalid_argument naming the text.
  void map(const std::string& name_equals_netns);
  // Adds every "NAME=NETNS" of a comma-separated list (GPIPM_HOSTS). Throws std::invalid_argument.
  void map_all(const std::string& comma_separated);

  // The words to put before a process's command line to run it on `host` (empty for this machine or an empty
  // host). `what` names the process and its launch-file line for the error. Throws std::runtime_error when the
  // host is unknown, its namespace does not exist, `ip` is missing or we are not root.
  std::vector<std::string> command_prefix(const std::string& host, const std::string& what) const;

  const std::map<std::string, std::string>& mapped() const { return mapped_; }

 private:
  std::map<std::string, std::string> mapped_;
};

// The path of iproute2's `ip`, or empty when it is not installed.
std::string ip_command();

// Whether `ip netns` has a namespace of this name (in /run/netns).
bool network_namespace_exists(const std::string& name);

}  // namespace gpipm::launch
