#include <algorithm>
#include <cctype>
#include <sstream>

#include "gpipm_container/launch_description.hpp"

// The plan as `gpipm launch --print` shows it: every process, component, parameter and remap with where it came from.
namespace gpipm::launch {

namespace {

void print_params(std::ostringstream& out, const std::vector<ParamEntry>& params, const char* label,
                  const std::string& indent) {
  for (const ParamEntry& p : params) {
    if (!p.file.empty()) {
      out << indent << label << " file " << p.file << "  [" << p.source << "]\n";
    } else {
      out << indent << label << " " << p.name << " := " << p.value_text << "  [" << p.source
          << "]\n";
    }
  }
}

// ", respawn (after 1 s, at most 3 times)" for the printed plan.
std::string respawn_text(const RespawnPolicy& r) {
  if (!r.enabled) return "";
  std::ostringstream out;
  out << ", respawn (after " << r.delay_s << " s"
      << (r.max_retries >= 0 ? ", at most " + std::to_string(r.max_retries) + " times" : std::string()) << ")";
  return out.str();
}

// Quoted only when a shell would split or reinterpret it.
std::string shell_quoted(const std::string& arg) {
  const bool plain = !arg.empty() && std::all_of(arg.begin(), arg.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) ||
           std::string("-_./:=@%+,").find(c) != std::string::npos;
  });
  if (plain) return arg;
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void print_remaps(std::ostringstream& out, const std::vector<Remap>& remaps,
                  const std::string& indent) {
  for (const Remap& r : remaps) out << indent << "remap " << r.from << " := " << r.to << "\n";
}

std::string prefix_text(const std::vector<std::string>& prefix) {
  if (prefix.empty()) return "";
  std::string out = ", under";
  for (const std::string& w : prefix) out += " " + shell_quoted(w);
  return out;
}

// "container /perception  (gpipm_container/component_container, required, ...)  [x.launch.yaml:3]"
void print_process(std::ostringstream& out, const char* kind, const ProcessSpec& p) {
  out << kind << " " << fully_qualified_name(p.ns, p.name) << "  (" << p.pkg << "/" << p.exec
      << (p.required ? ", required" : ", optional") << respawn_text(p.respawn) << prefix_text(p.prefix) << (p.host.empty() ? std::string() : ", host " + p.host)
      << ")  [" << p.source << "]\n";
}

}  // namespace

std::string LaunchPlan::to_string() const {
  std::ostringstream out;
  out << "launch file " << file << "\n";
  for (const auto& [name, value] : args) out << "  arg " << name << " := " << value << "\n";
  for (const EnvironmentSetting& e : environment)
    out << "set_env " << e.name << "=" << shell_quoted(e.value) << "  [" << e.source << "]\n";
  for (const ContainerSpec& c : containers) {
    print_process(out, "container", c);
    for (const ComposableNodeSpec& n : c.nodes) {
      out << "  component " << fully_qualified_name(n.ns, n.name) << "  " << n.plugin << " ("
          << n.pkg << ")  [" << n.source << "]\n";
      print_params(out, n.params, "param", "    ");
      print_remaps(out, n.remaps, "    ");
      print_params(out, n.extra_args, "extra_arg", "    ");
    }
  }
  for (const NodeSpec& n : nodes) {
    print_process(out, "node", n);
    if (!n.args.empty()) {
      out << "    args";
      for (const std::string& a : n.args) out << " " << shell_quoted(a);
      out << "\n";
    }
    print_params(out, n.params, "param", "    ");
    print_remaps(out, n.remaps, "    ");
  }
  return out.str();
}

}  // namespace gpipm::launch
