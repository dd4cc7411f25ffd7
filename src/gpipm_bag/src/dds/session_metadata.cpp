#include "session_metadata.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iterator>
#include <stdexcept>

#ifndef GPIPM_GIT_REVISION
#define GPIPM_GIT_REVISION "unknown"
#endif

namespace gpipm::bag::detail {

KeyValueMap session_metadata(dds_entity_t participant, const KeyValueMap& extra) {
  KeyValueMap m;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char when[32];
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
  m["start_time"] = when;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0) m["host"] = host;
  const char* revision = std::getenv("GPIPM_GIT_REVISION");
  m["git_revision"] = revision && *revision ? revision : GPIPM_GIT_REVISION;
  dds_domainid_t domain = 0;
  if (dds_get_domainid(participant, &domain) == DDS_RETCODE_OK) m["domain_id"] = std::to_string(domain);
  m["pid"] = std::to_string(getpid());
  for (const auto& [k, v] : extra) m[k] = v;
  return m;
}

std::vector<std::pair<std::string, std::vector<std::uint8_t>>> read_attachments(const std::vector<std::string>& paths) {
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> out;
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path + " to attach it: " + std::strerror(errno));
    out.emplace_back(path, std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {}));
  }
  return out;
}

}  // namespace gpipm::bag::detail
