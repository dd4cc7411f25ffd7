#include "launch_processes.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <gpipm/security.hpp>

#include "gpipm_container/child_process.hpp"

namespace gpipm::launch {

namespace {

std::vector<std::string> ros_args(const std::string& name, const std::string& ns,
                                  const std::vector<Remap>& remaps, const std::vector<ParamEntry>& params) {
  std::vector<std::string> a{"--ros-args", "-r", "__node:=" + name};
  if (!ns.empty()) a.insert(a.end(), {"-r", "__ns:=" + ns});
  for (const auto& r : remaps) a.insert(a.end(), {"-r", r.from + ":=" + r.to});
  for (const auto& p : params) {
    if (!p.file.empty()) a.insert(a.end(), {"--params-file", p.file});
    else a.insert(a.end(), {"-p", p.name + ":=" + p.value_text});
  }
  return a;
}

std::string env_value(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

void check_enclaves(const std::string& keystore, const std::vector<std::string>& names) {
  std::string missing, bad;
  for (const auto& n : names) {
    if (!is_valid_enclave_name(n)) bad += (bad.empty() ? "" : ", ") + n;
    else if (!missing_security_files({keystore, n}).empty()) missing += " " + n;
  }
  if (!bad.empty())
    throw std::runtime_error("DDS Security: process names that cannot be enclave names: " + bad +
                             " (letters, digits, '_', '-', '.')");
  if (!missing.empty())
    throw std::runtime_error("DDS Security: keystore '" + keystore + "' has no complete enclave for:" + missing +
                             " (each process runs as the enclave of its name); make them with: gpipm security "
                             "create " + keystore + missing);
}

// The host's prefix, the launch-prefix (or the one the command line gives for it), the executable.
PlannedProcess start_of(const std::string& kind, const ProcessSpec& spec, const LauncherOptions& options) {
  PlannedProcess p;
  p.kind = kind, p.name = spec.name, p.host = spec.host, p.required = spec.required, p.respawn = spec.respawn;
  p.argv = options.hosts.command_prefix(spec.host, kind + " '" + spec.name + "' (" + spec.source + ")");
  const auto given = options.prefixes.find(spec.name);
  const auto& used = given != options.prefixes.end() ? given->second : spec.prefix;
  p.argv.insert(p.argv.end(), used.begin(), used.end());
  p.argv.push_back(find_executable(spec.pkg, spec.exec));
  return p;
}

void append(std::vector<std::string>& to, const std::vector<std::string>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

}  // namespace

void apply_environment(const LaunchPlan& plan) {
  for (const EnvironmentSetting& e : plan.environment) {
    if (::setenv(e.name.c_str(), e.value.c_str(), 1) != 0)
      throw std::runtime_error(e.source + ": cannot set " + e.name + ": " + std::strerror(errno));
  }
}

std::vector<PlannedProcess> plan_processes(const LaunchPlan& plan, const LauncherOptions& options) {
  std::vector<PlannedProcess> procs;
  for (const auto& c : plan.containers) {
    PlannedProcess p = start_of("container", c, options);
    p.container = &c;
    append(p.argv, ros_args(c.name, c.ns, {}, {}));
    procs.push_back(std::move(p));
  }
  for (const auto& n : plan.nodes) {
    PlannedProcess p = start_of("node", n, options);
    append(p.argv, n.args);
    append(p.argv, ros_args(n.name, n.ns, n.remaps, n.params));
    procs.push_back(std::move(p));
  }
  for (const auto& [name, prefix] : options.prefixes)
    if (std::none_of(procs.begin(), procs.end(), [&](const PlannedProcess& p) { return p.name == name; }))
      throw std::runtime_error("--prefix " + name + "=...: " + plan.file + " has no container or node named '" +
                               name + "'");
  return procs;
}

std::string prepare_security(std::vector<PlannedProcess>& processes) {
  const std::string keystore = env_value("GPIPM_SECURITY_KEYSTORE");
  if (keystore.empty()) return "";
  if (env_value("GPIPM_SECURITY_ENCLAVE").empty()) ::setenv("GPIPM_SECURITY_ENCLAVE", "launcher", 1);
  std::vector<std::string> names{env_value("GPIPM_SECURITY_ENCLAVE")};
  for (const PlannedProcess& p : processes) names.push_back(p.name);
  check_enclaves(keystore, names);
  for (PlannedProcess& p : processes) p.env.push_back("GPIPM_SECURITY_ENCLAVE=" + p.name);
  return "DDS Security on: keystore " + keystore + ", one enclave per process";
}

}  // namespace gpipm::launch
