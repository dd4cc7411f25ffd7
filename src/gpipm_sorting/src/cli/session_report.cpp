#include "session_report.hpp"

#include "gpipm_bag/recorded_message.hpp"
#include "sample_statistics.hpp"

#include <gpipm/command_line.hpp>
#include <gpipm/command_options.hpp>
#include <gpipm_interfaces/msg/class_hypotheses.hpp>
#include <gpipm_interfaces/msg/cycle_report.hpp>
#include <std_msgs/msg/string.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_learning/open_set.hpp"
#include "gpipm_sim/world_yaml.hpp"
#include "gpipm_sorting/operator_dialogue.hpp"
#include "gpipm_sorting/session_plot.hpp"

namespace gpipm::sorting {

namespace msg = gpipm_interfaces::msg;
using gpipm::bag::decode_recorded;
using gpipm::command_line::UsageError;

namespace {

struct ReportOptions {
  std::string path, png, report_topic = "/sorting/report", world_topic = "/sim/world",
                         hypotheses_topic = "/perception/hypotheses";
  double threshold = 0.8;
};

ReportOptions parse_report_options(const std::vector<std::string>& args) {
  ReportOptions o;
  std::vector<std::string> files;
  CLI::App app;
  app.set_help_flag();  // sort_main prints the usage for --help
  app.add_option("--png", o.png);
  app.add_option("--threshold", o.threshold);
  app.add_option("--report-topic", o.report_topic);
  app.add_option("--world-topic", o.world_topic);
  app.add_option("--hypotheses-topic", o.hypotheses_topic);
  app.add_option("SESSION", files);
  gpipm::command_line::parse_options(app, args);
  if (files.empty()) throw UsageError("report needs the session's recording (SESSION.mcap)");
  if (files.size() > 1) throw UsageError("report takes one recording, got '" + files[0] + "' and '" + files[1] + "'");
  o.path = files[0];
  if (!o.png.empty()) gpipm::command_line::prepare_output_file("--png", o.png);  // before the recording is read
  return o;
}

// What the recording holds on the report's three topics.
struct RecordedSession {
  std::vector<msg::CycleReport> reports;
  std::vector<sim::World> worlds;  // every state of the simulated world, in order (empty on a real table)
  std::map<std::string, std::vector<double>> perception_ms;  // per stage, from each view's hypotheses
};

RecordedSession read_session(const ReportOptions& o) {
  const gpipm::bag::McapReader reader(o.path);
  RecordedSession r;
  reader.read_messages(
      [&](const gpipm::bag::MessageView& m) {
        if (m.channel->topic == o.report_topic) r.reports.push_back(decode_recorded<msg::CycleReport>(m, o.path));
        if (m.channel->topic == o.hypotheses_topic)
          for (const auto& t : decode_recorded<msg::ClassHypotheses>(m, o.path).timings)
            r.perception_ms[t.stage].push_back(t.milliseconds);
        if (m.channel->topic == o.world_topic)
          r.worlds.push_back(
              sim::parse_world(decode_recorded<std_msgs::msg::String>(m, o.path).data, o.path + ":" + o.world_topic));
        return true;
      },
      gpipm::bag::ReadOrder::log_time);
  if (r.reports.empty())
    throw std::runtime_error(o.path + ": no cycle reports on " + o.report_topic + " (not a sorting session?)");
  return r;
}

// The session as the report tells it: the result, what the cycles add up to, and per cycle the confidence of
// the track acted on (NaN: none, or not among the cycle's hypotheses).
struct SessionSummary {
  SessionResult result;
  std::map<std::string, std::vector<double>> stage_ms;
  std::vector<std::string> wrong, set_aside;
  std::size_t sorts = 0, looks = 0, refused = 0;
  std::vector<double> acted_confidence;
};

// The recorded action's kind; a number none of the four constants is an error naming the recording and cycle.
Decision::Kind decision_kind(const msg::CycleReport& r, const std::string& path) {
  switch (r.action.kind) {
    case msg::SortingAction::SORT: return Decision::Kind::sort;
    case msg::SortingAction::ISOLATE: return Decision::Kind::isolate;
    case msg::SortingAction::LOOK_AGAIN: return Decision::Kind::look;
    case msg::SortingAction::NONE: return Decision::Kind::none;
    default: break;
  }
  throw std::runtime_error(path + ": cycle " + std::to_string(r.cycle) + "'s action has kind " +
                           std::to_string(r.action.kind) + ", none of SORT, ISOLATE, LOOK_AGAIN and NONE");
}

CycleRecord cycle_record(const msg::CycleReport& r, const std::string& path) {
  CycleRecord c;
  c.cycle = static_cast<int>(r.cycle);
  c.tracks = r.object_count;
  c.decision.kind = decision_kind(r, path);
  c.decision.track_id = r.action.track_id;
  c.executed = r.result.success;
  c.outcome = r.result.message;
  c.corrected_to = c.executed ? "" : parse_correction(r.result.message);
  c.bin = r.action.bin;
  for (const auto& h : r.hypotheses) c.confidences.push_back(h.confidence);
  return c;
}

double acted_confidence(const msg::CycleReport& r) {
  if (r.action.kind == msg::SortingAction::NONE) return std::nan("");
  for (const auto& h : r.hypotheses)
    if (h.object_id == r.action.track_id) return h.confidence;
  return std::nan("");
}

// An accepted sort against the object the simulator binned for it: right, wrong or set aside.
void tally_sort(CycleRecord& c, const sim::BinnedObject& binned, SessionSummary& out) {
  SessionResult& s = out.result;
  c.object_id = binned.object.id;
  c.true_category = binned.object.model.category;
  c.correct = c.true_category == c.bin;
  const bool aside = c.bin == gpipm::learning::kUnknownClass;  // the open set's: neither right nor wrong
  (c.correct ? s.correct : aside ? s.set_aside : s.wrong)++;
  if (aside) out.set_aside.push_back(c.true_category);
  else if (!c.correct) out.wrong.push_back(c.true_category + " into the " + c.bin + " bin");
}

SessionSummary summarize(const RecordedSession& recorded, const std::string& path) {
  const auto& worlds = recorded.worlds;
  SessionSummary out;
  SessionResult& s = out.result;
  s.policy = recorded.reports.front().policy;
  s.world = worlds.empty() ? "(no simulated world recorded)" : worlds.front().name;
  s.objects = worlds.empty() ? 0 : worlds.front().objects.size() + worlds.front().removed.size();
  s.left = worlds.empty() ? 0 : worlds.back().objects.size();
  // The n-th accepted sort took the n-th object the simulator lists as removed.
  const std::vector<sim::BinnedObject> binned =
      worlds.empty() ? std::vector<sim::BinnedObject>{} : worlds.back().removed;
  for (const msg::CycleReport& r : recorded.reports) {
    CycleRecord c = cycle_record(r, path);
    out.acted_confidence.push_back(acted_confidence(r));
    for (const auto& t : r.timings) out.stage_ms[t.stage].push_back(t.milliseconds);
    if (!r.result.success) ++out.refused;
    if (r.result.success && c.decision.kind == Decision::Kind::sort) {
      if (out.sorts < binned.size()) tally_sort(c, binned[out.sorts], out);
      ++out.sorts;
    }
    if (r.result.success && c.decision.kind == Decision::Kind::isolate) ++s.investigations;
    if (r.result.success && c.decision.kind == Decision::Kind::look) ++out.looks;
    s.cycles.push_back(std::move(c));
  }
  return out;
}

void print_medians(const char* title, const std::map<std::string, std::vector<double>>& ms) {
  std::printf("%s", title);
  for (const auto& [stage, v] : ms) std::printf(" %s %.1f", stage.c_str(), median(v));
}

void print_report(const ReportOptions& o, const RecordedSession& recorded, const SessionSummary& summary) {
  const SessionResult& s = summary.result;
  std::printf("session %s: policy %s, world '%s'\n", o.path.c_str(), s.policy.c_str(), s.world.c_str());
  std::printf("  %zu cycles with an action: %zu sorts, %d isolations, %zu looks again, %zu refused\n",
              recorded.reports.size(), summary.sorts, s.investigations, summary.looks, summary.refused);
  if (!recorded.worlds.empty()) {
    std::printf("  %zu objects: %zu in the right bin, %zu in a wrong bin, %s%zu left on the table\n", s.objects,
                s.correct, s.wrong,
                s.set_aside ? (std::to_string(s.set_aside) + " set aside as unknown, ").c_str() : "", s.left);
    for (const auto& w : summary.wrong) std::printf("    wrong: %s\n", w.c_str());
    for (const auto& a : summary.set_aside) std::printf("    set aside as unknown: %s\n", a.c_str());
  } else {
    std::printf("  no %s in the recording: the right bins are unknown\n", o.world_topic.c_str());
  }
  print_medians("  time per cycle, median ms:", summary.stage_ms);
  std::printf(" (observation: from the trigger to the scene model's state)\n");
  if (!recorded.perception_ms.empty()) {
    print_medians("  of which perception, median ms per view:", recorded.perception_ms);
    std::printf("\n");
  }
}

}  // namespace

int report_command(const std::vector<std::string>& args) {
  const ReportOptions o = parse_report_options(args);
  const RecordedSession recorded = read_session(o);
  const SessionSummary summary = summarize(recorded, o.path);
  print_report(o, recorded, summary);
  if (!o.png.empty()) {
    write_session_png(summary.result, o.png, o.threshold, summary.acted_confidence);
    std::printf("  picture: %s\n", o.png.c_str());
  }
  return 0;
}

}  // namespace gpipm::sorting
