#pragma once
// What the sorting system tests share: a small classifier and a fixed world, made with the real commands, and
// the message count per topic of a recording.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace gpipm::system_tests {

// In `dir`: d.csv and cb.txt (turntable views of can, bowl, box and ball, 2 instances, 4 views each, and their
// codebook), m.gpm (the GP trained on them) and world.yaml (4 of those objects, seed 4). Fails the test (gtest
// assertions) when a command fails.
void make_small_sorting_setup(const std::filesystem::path& dir);

// A suite whose tests share one small sorting setup (above), made once in a temporary folder of the process.
class SmallSortingSetupTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  static std::string path(const std::string& name) { return (dir_ / name).string(); }

 private:
  static std::filesystem::path dir_;
};

// Topic -> messages recorded, from the file's statistics.
std::map<std::string, uint64_t> recorded_counts(const std::string& mcap_file);

// Checks (gtest expectations) that a recording of the sorting demo on the small setup's world holds every topic of
// every cycle: each trigger made a frame on every sensor topic; each scene state had its objects, descriptors and
// hypotheses (a best-effort frame may be lost on the way, and the coordinator then asks again: more frames than
// scene states, never fewer); a view before each of at least 4 actions and the empty table seen twice; a result
// and a report per action; the world at the start and after each of the 4 sorts; the static transform once.
struct RecordedCycles {
  uint64_t requests = 0, views = 0, actions = 0;
};
RecordedCycles expect_every_cycle_recorded(const std::string& mcap_file);

}  // namespace gpipm::system_tests
