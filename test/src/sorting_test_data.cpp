#include "sorting_test_data.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "gpipm_bag/mcap_reader.hpp"
#include "process_helpers.hpp"

namespace gpipm::system_tests {

using namespace std::chrono_literals;

void make_small_sorting_setup(const std::filesystem::path& dir) {
  const auto path = [&](const char* name) { return (dir / name).string(); };
  const CommandResult d = run_command(
      {gpipm_exe(), "sim", "dataset", "-o", path("d.csv"), "--categories", "can,bowl,box,ball", "--instances", "2",
       "--poses", "1", "--azimuths", "4", "--elevations", "45", "--words", "32", "--save-codebook", path("cb.txt")},
      300s);
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const CommandResult t = run_command({gpipm_exe(), "learn", "train", path("d.csv"), "-o", path("m.gpm"), "--quiet"}, 120s);
  ASSERT_EQ(t.exit_code, 0) << t.output;
  const CommandResult w = run_command(
      {gpipm_exe(), "sim", "render", "--seed", "4", "--objects", "4", "--categories", "can,bowl,box,ball", "-o", path("world")},
      60s);
  ASSERT_EQ(w.exit_code, 0) << w.output;
}

std::filesystem::path SmallSortingSetupTest::dir_;

void SmallSortingSetupTest::SetUpTestSuite() {
  dir_ = std::filesystem::temp_directory_path() / ("gpipm_sorting_setup_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir_);
  make_small_sorting_setup(dir_);
}

void SmallSortingSetupTest::TearDownTestSuite() { std::filesystem::remove_all(dir_); }

std::map<std::string, uint64_t> recorded_counts(const std::string& mcap_file) {
  std::map<std::string, uint64_t> n;
  bag::McapReader r(mcap_file);
  for (const auto& [id, c] : r.channels()) {
    const auto it = r.statistics().channel_message_counts.find(id);
    n[c.topic] += it == r.statistics().channel_message_counts.end() ? 0 : it->second;
  }
  return n;
}

RecordedCycles expect_every_cycle_recorded(const std::string& mcap_file) {
  const auto n = recorded_counts(mcap_file);
  const auto count = [&](const char* topic) { return n.count(topic) ? n.at(topic) : 0; };
  RecordedCycles c;
  c.requests = count("/sensor/trigger");
  for (const char* topic : {"/sensor/points", "/sensor/image", "/sensor/depth", "/sensor/ground_truth"})
    EXPECT_EQ(count(topic), c.requests) << topic;
  c.views = count("/scene/state");
  for (const char* topic : {"/perception/objects", "/perception/descriptors", "/perception/hypotheses"})
    EXPECT_EQ(count(topic), c.views) << topic;
  EXPECT_LE(c.views, c.requests);
  c.actions = count("/sim/action");
  EXPECT_GE(c.actions, 4u);
  EXPECT_GE(c.views, c.actions + 2) << "a view before every action, and the empty table seen twice";
  EXPECT_EQ(count("/sim/result"), c.actions);
  EXPECT_EQ(count("/sorting/report"), c.actions);
  EXPECT_EQ(count("/sim/world"), 5u) << "the world at the start and after each of the 4 sorts";
  EXPECT_EQ(count("/tf_static"), 1u);
  return c;
}

}  // namespace gpipm::system_tests
