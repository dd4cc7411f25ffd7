// `gpipm param list|get|describe|set`: a node's parameters through the ROS 2 parameter services
// (rcl_interfaces), so they work against gpipm nodes and ROS 2 nodes alike.
#include <gpipm/parameter_msg.hpp>
#include <gpipm/service.hpp>
#include <rcl_interfaces/srv/describe_parameters.hpp>
#include <rcl_interfaces/srv/get_parameters.hpp>
#include <rcl_interfaces/srv/list_parameters.hpp>
#include <rcl_interfaces/srv/set_parameters.hpp>

#include <iostream>

#include "cli.hpp"

namespace gpipm::cli {

namespace ri = rcl_interfaces::srv;

namespace {

template <class Srv>
typename Srv::Response call_node(const std::string& node, const std::string& service, typename Srv::Request rq,
                                 std::chrono::milliseconds timeout) {
  return call_service<typename Srv::Request, typename Srv::Response>(absolute_name(node) + "/" + service,
                                                                     std::move(rq), timeout,
                                                                     "node '" + absolute_name(node) + "'");
}

std::vector<std::string> names_under(const std::string& node, const std::string& prefix,
                                     std::chrono::milliseconds timeout) {
  ri::ListParameters::Request rq;
  if (!prefix.empty()) rq.prefixes.push_back(prefix);
  rq.depth = ri::ListParameters::Request::DEPTH_RECURSIVE;
  return call_node<ri::ListParameters>(node, "list_parameters", rq, timeout).result.names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

}  // namespace

int param_list(Args& args) {
  const auto timeout = timeout_option(args, 5);
  const std::string prefix = args.option("--prefix").value_or("");
  auto words = args.positionals();
  if (words.size() != 1) throw UsageError("expected one NODE");
  ri::DescribeParameters::Request rq;
  rq.names = names_under(words[0], prefix, timeout);
  const auto rep = call_node<ri::DescribeParameters>(words[0], "describe_parameters", rq, timeout);
  for (const auto& d : rep.descriptors) {
    std::cout << "  " << d.name << " (" << to_string(static_cast<ParameterType>(d.type)) << ")";
    if (d.read_only) std::cout << " read-only";
    if (!d.description.empty()) std::cout << ": " << d.description;
    std::cout << "\n";
  }
  return 0;
}

int param_get(Args& args) {
  const auto timeout = timeout_option(args, 5);
  auto words = args.positionals();
  if (words.size() < 2) throw UsageError("expected NODE NAME [NAME ...]");
  ri::GetParameters::Request rq;
  rq.names.assign(words.begin() + 1, words.end());
  const auto rep = call_node<ri::GetParameters>(words[0], "get_parameters", rq, timeout);
  if (rep.values.size() != rq.names.size()) {
    std::cerr << "node '" << absolute_name(words[0]) << "' answered " << rep.values.size() << " values for "
              << rq.names.size() << " names\n";
    return 1;
  }
  int status = 0;
  for (size_t i = 0; i < rq.names.size(); ++i) {
    const ParameterValue v = from_msg(rep.values[i]);
    if (v.type() == ParameterType::NotSet) {
      std::cerr << "node '" << absolute_name(words[0]) << "' has no parameter '" << rq.names[i]
                << "' (declared: " << joined(names_under(words[0], "", timeout)) << ")\n";
      status = 1;
      continue;
    }
    std::cout << rq.names[i] << ": " << v.to_string() << "\n";
  }
  return status;
}

int param_set(Args& args) {
  const auto timeout = timeout_option(args, 5);
  auto words = args.positionals();
  if (words.size() != 3) throw UsageError("expected NODE NAME VALUE");
  ri::SetParameters::Request rq;
  rcl_interfaces::msg::Parameter p;
  p.name = words[1];
  p.value = to_msg(parse_parameter_value(words[2]));
  rq.parameters.push_back(p);
  const auto rep = call_node<ri::SetParameters>(words[0], "set_parameters", rq, timeout);
  if (rep.results.size() != 1 || !rep.results[0].successful) {
    std::cerr << "setting parameter '" << words[1] << "' of node '" << absolute_name(words[0])
              << "' failed: " << (rep.results.empty() ? "no result" : rep.results[0].reason) << "\n";
    return 1;
  }
  std::cout << "set " << words[1] << " to " << from_msg(p.value).to_string() << "\n";
  return 0;
}

}  // namespace gpipm::cli
