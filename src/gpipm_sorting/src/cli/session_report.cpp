#include "session_report.hpp"

#include "gpipm_bag/recorded_message.hpp"
#include "sample_statistics.hpp"

#include <gpipm/command_line.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/cycle_report.hpp>
#include <std_msgs/msg/string.hpp>

#include <algorithm>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_learning/open_set.hpp"
#include "gpipm_sim/world_yaml.hpp"
#include "gpipm_sorting/session_plot.hpp"

namespace gpipm::sorting {

namespace msg = gpipm_interfaces::msg;
using gpipm::bag::decode_recorded;
using gpipm::command_line::UsageError;

int report_command(const std::vector<std::string>& args) {
  std::string path, png, report_topic = "/sorting/report", world_topic = "/sim/world",
                    hypotheses_topic = "/perception/hypotheses";
  double threshold = 0.8;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw UsageError("option " + a + " needs a value");
      return args[++i];
    };
    if (a == "--png") png = value();
    else if (a == "--threshold") threshold = gpipm::command_line::number(a, value());
    else if (a == "--report-topic") report_topic = value();
    else if (a == "--world-topic") world_topic = value();
    else if (a == "--hypotheses-topic") hypotheses_topic = value();
    else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
    else if (path.empty()) path = a;
    else throw UsageError("report takes one recording, got '" + path + "' and '" + a + "'");
  }
  if (path.empty()) throw UsageError("report needs the session's recording (SESSION.mcap)");

  const gpipm::bag::McapReader reader(path);
  std::vector<msg::CycleReport> reports;
  std::vector<sim::World> worlds;  // every state of the simulated world, in order (empty on a real table)
  std::map<std::string, std::vector<double>> perception_ms;  // per stage, from each view's hypotheses
  reader.read_messages(
      [&](const gpipm::bag::MessageView& m) {
        if (m.channel->topic == report_topic) reports.push_back(decode_recorded<msg::CycleReport>(m, path));
        if (m.channel->topic == hypotheses_topic)
          for (const auto& t : decode_recorded<msg::ClassHypotheses>(m, path).timings)
            perception_ms[t.stage].push_back(t.milliseconds);
        if (m.channel->topic == world_topic)
          worlds.push_back(sim::parse_world(decode_recorded<std_msgs::msg::String>(m, path).data, path + ":" + world_topic));
        return true;
      },
      gpipm::bag::ReadOrder::log_time);
  if (reports.empty())
    throw std::runtime_error(path + ": no cycle reports on " + report_topic + " (not a sorting session?)");

  // The n-th accepted sort took the n-th object the simulator lists as removed.
  std::vector<sim::BinnedObject> binned;
  if (!worlds.empty()) binned = worlds.back().removed;
  SessionResult s;
  s.policy = reports.front().policy;
  s.world = worlds.empty() ? "(no simulated world recorded)" : worlds.front().name;
  s.objects = worlds.empty() ? 0 : worlds.front().objects.size() + worlds.front().removed.size();
  s.left = worlds.empty() ? 0 : worlds.back().objects.size();
  std::map<std::string, std::vector<double>> stage_ms;
  std::vector<std::string> wrong, set_aside;
  std::size_t sorts = 0, refused = 0;
  for (const msg::CycleReport& r : reports) {
    CycleRecord c;
    c.cycle = static_cast<int>(r.cycle);
    c.tracks = r.object_count;
    c.decision.kind = r.action.kind == msg::SortingAction::SORT ? Decision::Kind::sort : Decision::Kind::isolate;
    c.decision.track_id = r.action.track_id;
    c.executed = r.result.success;
    c.outcome = r.result.message;
    c.bin = r.action.bin;
    for (const auto& h : r.hypotheses) c.confidences.push_back(h.confidence);
    for (const auto& t : r.timings) stage_ms[t.stage].push_back(t.milliseconds);
    if (!r.result.success) ++refused;
    if (r.result.success && c.decision.kind == Decision::Kind::sort) {
      if (sorts < binned.size()) {
        c.true_category = binned[sorts].object.model.category;
        c.correct = c.true_category == c.bin;
        const bool aside = c.bin == gpipm_learning::kUnknownClass;  // the open set's: neither right nor wrong
        (c.correct ? s.correct : aside ? s.set_aside : s.wrong)++;
        if (aside) set_aside.push_back(c.true_category);
        else if (!c.correct) wrong.push_back(c.true_category + " into the " + c.bin + " bin");
      }
      ++sorts;
    }
    if (r.result.success && c.decision.kind == Decision::Kind::isolate) ++s.investigations;
    s.cycles.push_back(std::move(c));
  }

  std::printf("session %s: policy %s, world '%s'\n", path.c_str(), s.policy.c_str(), s.world.c_str());
  std::printf("  %zu cycles with an action: %zu sorts, %d isolations, %zu refused\n", reports.size(), sorts,
              s.investigations, refused);
  if (!worlds.empty()) {
    std::printf("  %zu objects: %zu in the right bin, %zu in a wrong bin, %s%zu left on the table\n", s.objects,
                s.correct, s.wrong,
                s.set_aside ? (std::to_string(s.set_aside) + " set aside as unknown, ").c_str() : "", s.left);
    for (const auto& w : wrong) std::printf("    wrong: %s\n", w.c_str());
    for (const auto& a : set_aside) std::printf("    set aside as unknown: %s\n", a.c_str());
  } else {
    std::printf("  no %s in the recording: the right bins are unknown\n", world_topic.c_str());
  }
  std::printf("  time per cycle, median ms:");
  for (const auto& [stage, v] : stage_ms) std::printf(" %s %.1f", stage.c_str(), median(v));
  std::printf(" (observation: from the trigger to the scene model's state)\n");
  if (!perception_ms.empty()) {
    std::printf("  of which perception, median ms per view:");
    for (const auto& [stage, v] : perception_ms) std::printf(" %s %.1f", stage.c_str(), median(v));
    std::printf("\n");
  }
  if (!png.empty()) {
    write_session_png(s, png, threshold);
    std::printf("  picture: %s\n", png.c_str());
  }
  return 0;
}

}  // namespace gpipm::sorting
