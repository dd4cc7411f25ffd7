#include "coordinator_parameters.hpp"

#include <stdexcept>

namespace gpipm::sorting {

namespace {

int integer(gpipm::Node& node, const std::string& name, int fallback, const std::string& description, int at_least) {
  const int64_t v = node.declare_parameter<int64_t>(name, fallback, description);
  if (v < at_least || v > 1000000)
    throw std::invalid_argument("parameter " + name + " must be in [" + std::to_string(at_least) + ", 1000000], got " +
                                std::to_string(v));
  return static_cast<int>(v);
}

CoordinatorParameters::Seconds seconds(gpipm::Node& node, const std::string& name, double fallback,
                                       const std::string& description) {
  return CoordinatorParameters::Seconds(node.declare_parameter<double>(name, fallback, description));
}

void declare_loop(gpipm::Node& node, CoordinatorParameters& p) {
  p.policy = node.declare_parameter<std::string>("policy", "gp_ipm", "gp_ipm, svm, greedy or random");
  PolicyOptions& po = p.policy_options;
  po.confidence_threshold = node.declare_parameter<double>("confidence_threshold", po.confidence_threshold,
                                                           "sort only above this confidence (gp_ipm, svm)");
  po.max_investigations =
      integer(node, "max_investigations", po.max_investigations, "isolate an object at most this often", 0);
  po.seed = static_cast<uint64_t>(node.declare_parameter<int64_t>("seed", 1, "seed of the random policy"));
  po.max_looks = integer(node, "max_looks", po.max_looks,
                         "look at an object again from another side at most this often (gp_ipm, svm; the arm's "
                         "camera moves, nothing is touched; 0: never)", 0);
  p.loop.max_cycles = integer(node, "max_cycles", 40, "stop after this many cycles of a round", 1);
  p.loop.rounds = integer(node, "rounds", 1, "tables to sort, one after the other", 1);
}

void declare_waits(gpipm::Node& node, CoordinatorParameters& p) {
  p.round_delay = seconds(node, "round_delay", 0.5, "seconds between announcing a new round and its first view");
  p.observation_timeout =
      seconds(node, "observation_timeout", 20.0, "seconds to wait for the scene state of a view");
  p.action_timeout = seconds(node, "action_timeout", 20.0, "seconds to wait for an action's result");
  p.retrigger_after =
      seconds(node, "retrigger_after", 4.0, "seconds without a scene state before the view is requested again");
  p.max_retries = integer(node, "max_retries", 3, "view requests per cycle beyond the first", 0);
  p.start_delay = seconds(node, "start_delay", 2.0, "seconds before the first cycle (discovery settles)");
  p.max_pause =
      seconds(node, "max_pause", 120.0, "seconds to wait for a missing required publisher before the session ends");
  p.resume_grace = seconds(
      node, "resume_grace", 1.5,
      "seconds the required publishers must be back before a paused cycle resumes (the other hosts, such as a "
      "recorder's, find a rejoined host at its next discovery announcement, up to one SPDP interval later)");
}

void declare_mode(gpipm::Node& node, CoordinatorParameters& p) {
  p.exit_when_done = node.declare_parameter<bool>("exit_when_done", false, "shut the process down when finished");
  const auto mode = node.declare_parameter<std::string>(
      "mode", "drive", "drive: run the cycles; follow: decide on every scene state without triggering or "
                       "waiting (replaying a recorded session)");
  if (mode != "drive" && mode != "follow")
    throw std::invalid_argument("parameter mode must be drive or follow, got '" + mode + "'");
  p.follow = mode == "follow";
  p.required = node.declare_parameter<std::vector<std::string>>(
      "required_publishers", {},
      "topics that must have a publisher somewhere on the network, else the cycle pauses (empty: state and result)");
}

}  // namespace

CoordinatorParameters declare_coordinator_parameters(gpipm::Node& node) {
  CoordinatorParameters p;
  declare_loop(node, p);
  declare_waits(node, p);
  declare_mode(node, p);
  return p;
}

}  // namespace gpipm::sorting
