#include "session_compare.hpp"

#include <gpipm/command_line.hpp>
#include <gpipm/command_options.hpp>
#include <gpipm_interfaces/msg/sorting_action.hpp>

#include <cstdio>
#include <map>
#include <stdexcept>
#include <utility>

#include "gpipm_bag/mcap_reader.hpp"
#include "gpipm_bag/recorded_message.hpp"

namespace gpipm::sorting {

namespace msg = gpipm_interfaces::msg;
using gpipm::bag::decode_recorded;
using gpipm::command_line::UsageError;

namespace {

using Stamp = std::pair<int32_t, uint32_t>;

// Views the session requested (the sensor's frames) against those its scene model integrated.
std::pair<std::uint64_t, std::uint64_t> views_requested_and_used(const gpipm::bag::McapReader& reader) {
  std::uint64_t requested = 0, used = 0;
  for (const auto& [id, channel] : reader.channels()) {
    const auto n = reader.statistics().channel_message_counts.find(id);
    const std::uint64_t count = n == reader.statistics().channel_message_counts.end() ? 0 : n->second;
    if (channel.topic == "/sensor/points") requested += count;
    if (channel.topic == "/scene/state") used += count;
  }
  return {requested, used};
}

std::map<Stamp, msg::SortingAction> actions_by_view(const gpipm::bag::McapReader& reader, const std::string& topic) {
  std::map<Stamp, msg::SortingAction> out;
  reader.read_messages([&](const gpipm::bag::MessageView& m) {
    if (m.channel->topic != topic) return true;
    msg::SortingAction a = decode_recorded<msg::SortingAction>(m, reader.path());
    out.emplace(Stamp{a.header.stamp.sec, a.header.stamp.nanosec}, std::move(a));  // the first decision per view
    return true;
  });
  if (out.empty()) throw std::runtime_error(reader.path() + ": no actions on " + topic);
  return out;
}

std::string describe(const msg::SortingAction& a) {
  if (a.kind == msg::SortingAction::SORT) return "sort track " + std::to_string(a.track_id) + " into " + a.bin;
  if (a.kind == msg::SortingAction::ISOLATE) return "isolate track " + std::to_string(a.track_id);
  return "kind " + std::to_string(a.kind) + " on track " + std::to_string(a.track_id);
}

}  // namespace

int compare_command(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  std::string original_topic = "/sim/action", replay_topic = "/replay/action";
  CLI::App app;
  app.set_help_flag();  // sort_main prints the usage for --help
  app.add_option("--original-topic", original_topic);
  app.add_option("--replay-topic", replay_topic);
  app.add_option("ORIGINAL REPLAY", files);
  gpipm::command_line::parse_options(app, args);
  if (files.size() != 2) throw UsageError("compare needs ORIGINAL.mcap and REPLAY.mcap");
  const gpipm::bag::McapReader session(files[0]);
  const auto original = actions_by_view(session, original_topic);
  const auto replay = actions_by_view(gpipm::bag::McapReader(files[1]), replay_topic);
  std::size_t same = 0, missing = 0;
  for (const auto& [stamp, a] : original) {
    const auto it = replay.find(stamp);
    const std::string was = "cycle " + std::to_string(a.cycle) + ": " + describe(a);
    if (it == replay.end()) {
      ++missing;
      std::printf("  %s: no decision on this view in the replay\n", was.c_str());
    } else if (it->second.kind == a.kind && it->second.track_id == a.track_id && it->second.bin == a.bin) {
      ++same;
    } else {
      std::printf("  %s: the replay chose to %s\n", was.c_str(), describe(it->second).c_str());
    }
  }
  std::printf("reproduced %zu of %zu decisions (%zu views without a decision in the replay, %zu different)\n", same,
              original.size(), missing, original.size() - same - missing);
  const auto [requested, used] = views_requested_and_used(session);
  if (requested > used)
    std::printf("note: the session's scene model used %llu of the %llu recorded views (the others were lost on the "
                "way to perception); a replay that plays them all sees more than the session did\n",
                static_cast<unsigned long long>(used), static_cast<unsigned long long>(requested));
  return same == original.size() ? 0 : 1;
}

}  // namespace gpipm::sorting
