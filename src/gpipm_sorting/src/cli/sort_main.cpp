// gpipm-sort (run as `gpipm sort ...`):
//   gpipm sort evaluate ...     policies compared on generated worlds (sort_evaluate.cpp)
//   gpipm sort report|compare   recorded sessions (session_report.cpp, session_compare.cpp)
//   gpipm sort --operator tty   a person executes the actions (tty_operator.cpp)
#include <iostream>
#include <string>
#include <vector>

#include <gpipm/command_line.hpp>

#include "session_compare.hpp"
#include "session_report.hpp"
#include "sort_evaluate.hpp"
#include "tty_operator.hpp"

namespace {

using namespace gpipm::sorting;

const char* kReportUsage =
    "usage: gpipm sort report SESSION.mcap [--png FILE] [--threshold T] [--report-topic T] [--world-topic T]\n"
    "                         [--hypotheses-topic T]\n"
    "  what a recorded session did: objects, cycles, actions, right bins (from the recorded /sim/world), time per\n"
    "  cycle; --png draws it (confidence of every object per cycle, the action taken).\n"
    "  Defaults: --threshold 0.8, --report-topic /sorting/report, --world-topic /sim/world,\n"
    "  --hypotheses-topic /perception/hypotheses.\n";
const char* kCompareUsage =
    "usage: gpipm sort compare ORIGINAL.mcap REPLAY.mcap [--original-topic T] [--replay-topic T]\n"
    "  whether a replay (bringup/sorting_replay.launch.yaml) took the original's decisions, view by view.\n"
    "  Defaults: --original-topic /sim/action, --replay-topic /replay/action.\n";
const char* kOperatorUsage =
    "usage: gpipm sort --operator tty [--action T] [--result T] [--forward T --forward-result T] [--domain N]\n"
    "  a person at the terminal executes the coordinator's actions (or, with --forward, approves them for an\n"
    "  arm); --operator tty --help for the answers it takes and the defaults.\n";
const std::string kUsage = evaluate_usage() + kReportUsage + kCompareUsage + kOperatorUsage;

using gpipm::command_line::UsageError;

}  // namespace

int main(int argc, char** argv) {
  return gpipm::command_line::run_tool(argc, argv, "sort", kUsage.c_str(), [](const std::vector<std::string>& args) {
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (args[0] != "--operator" && gpipm::command_line::wants_help(rest)) {
      if (args[0] == "evaluate") std::cout << evaluate_usage();
      else if (args[0] == "report") std::cout << kReportUsage;
      else if (args[0] == "compare") std::cout << kCompareUsage;
      else throw UsageError("unknown verb '" + args[0] + "'");
      return 0;
    }
    if (args[0] == "--operator") {
      if (args.size() < 2 || args[1] != "tty")
        throw UsageError("--operator expects 'tty', got '" + (args.size() < 2 ? std::string() : args[1]) + "'");
      return run_tty_operator({args.begin() + 2, args.end()});
    }
    if (args[0] == "evaluate") return evaluate_command({args.begin() + 1, args.end()});
    if (args[0] == "report") return report_command({args.begin() + 1, args.end()});
    if (args[0] == "compare") return compare_command({args.begin() + 1, args.end()});
    throw UsageError("unknown verb '" + args[0] + "'");
  });
}
