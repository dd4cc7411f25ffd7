// The soak run, short: two minutes of the sorting demo round after round on generated tables (bench/soak's
// soak_run, as `bench/soak/run.sh 2` runs it). Over that time no container gains a thread or a descriptor, no
// reliable sample is lost, the rounds go on, and memory stays within a bound loose enough for the buffer steps seen
// in the first minutes (a 4-5 MB cloud or MCAP chunk buffer more, once, on a 30-40 MB process) but far below what a
// leak of one view per cycle would add (5 MB x 200 cycles a minute). The 5 % target is the 30-minute bench's.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "process_helpers.hpp"
#include "sorting_test_data.hpp"

using namespace gpipm::system_tests;
using namespace std::chrono_literals;

namespace {

class Soak : public SmallSortingSetupTest {};

TEST_F(Soak, TwoMinutesOfRoundsLeakNoThreadDescriptorOrSampleAndKeepMemoryBounded) {
  const std::string soak = gpipm::launch::find_executable("gpipm_benchmarks", "soak_run");
  const CommandResult r = run_command(
      {"/bin/sh", "-c",
       "cd '" + workspace_file("") + "' && exec '" + soak + "' --minutes 2 --warmup-minutes 0.7 --sample-seconds 2 " +
           "--objects 4 --seed 11 --max-memory-growth 50 --model '" + path("m.gpm") + "' --codebook '" +
           path("cb.txt") + "' --out '" + path("soak") + "'"},
      300s);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "targets: memory growth < 50.0 %, no thread or descriptor growth, no reliable loss: met"))
      << r.output;
  EXPECT_TRUE(contains(r.output, "reliable samples lost: 0 reports (action-id gaps), 0 dropped by the recorder"))
      << r.output;
  // Progress is shown while it runs, and the rounds went on (4 objects a table, well over a round a minute).
  EXPECT_TRUE(contains(r.output, "soak: 1.0 / 2.0 min")) << r.output;
  const auto at = r.output.find(" actions in ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_GE(std::stoi(r.output.substr(at + 12)), 10) << r.output;
  for (const char* container : {"sim_container", "perception_container", "sorting_container", "recorder_container"})
    EXPECT_TRUE(contains(r.output, container)) << "no figures for " << container << "\n" << r.output;
  // The run as files: samples, cycles and the picture.
  for (const char* f : {"usage.csv", "cycles.csv", "soak.png"}) {
    std::ifstream in(path("soak") + "/" + f);
    EXPECT_TRUE(in.good()) << f;
  }
}

}  // namespace
