#include <gpipm/parameter_msg.hpp>
#include <gpipm/service.hpp>
#include <gpipm_interfaces/msg/get_parameters_reply.hpp>
#include <gpipm_interfaces/msg/get_parameters_request.hpp>
#include <gpipm_interfaces/msg/list_parameters_reply.hpp>
#include <gpipm_interfaces/msg/list_parameters_request.hpp>

#include <iostream>

#include "cli.hpp"

namespace gpipm::cli {

namespace msg = gpipm_interfaces::msg;

namespace {
template <class Req, class Rep>
Rep call_node(const std::string& node, const std::string& service, Req rq, std::chrono::milliseconds timeout) {
  return call_service<Req, Rep>(absolute_name(node) + "/" + service, std::move(rq), timeout,
                                "node '" + absolute_name(node) + "'");
}
}  // namespace

int param_list(Args& args) {
  const auto timeout = timeout_option(args, 5);
  msg::ListParametersRequest rq;
  rq.prefix = args.option("--prefix").value_or("");
  auto words = args.positionals();
  if (words.size() != 1) throw UsageError("expected one NODE");
  const auto rep =
      call_node<msg::ListParametersRequest, msg::ListParametersReply>(words[0], "list_parameters", rq, timeout);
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
  msg::GetParametersRequest rq;
  rq.names.assign(words.begin() + 1, words.end());
  const auto rep =
      call_node<msg::GetParametersRequest, msg::GetParametersReply>(words[0], "get_parameters", rq, timeout);
  if (!rep.success) {
    std::cerr << rep.error_message << "\n";
    return 1;
  }
  for (const auto& p : rep.parameters) std::cout << p.name << ": " << from_msg(p.value).to_string() << "\n";
  return 0;
}

}  // namespace gpipm::cli
