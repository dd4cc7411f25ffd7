// `gpipm sort` as a newcomer runs it, as a real process: every verb has --help, output folders are made (or
// refused) before any training, and the SVM's training says that it trains and how long it took.
#include <gpipm/testing/command_run.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gpipm_interfaces/msg/cycle_report.hpp>
#include <std_msgs/msg/string.hpp>

#include "gpipm_bag/mcap_writer.hpp"
#include "gpipm_bag/recorded_message.hpp"
#include "gpipm_perception/codebook.hpp"
#include "gpipm_perception/fpfh_features.hpp"
#include "gpipm_sim/world_generator.hpp"
#include "gpipm_sim/world_yaml.hpp"

namespace fs = std::filesystem;

namespace {

using gpipm::testing::CommandRun;

CommandRun sort(const std::string& args) { return gpipm::testing::run_command_line(std::string(GPIPM_SORT_EXECUTABLE) + " " + args); }

bool has(const std::string& text, const std::string& part) { return gpipm::testing::contains(text, part); }

class SortCommand : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.path(name); }

  // A codebook of 8 words and 40 codes of two (or three) simulator categories: enough to train on, nothing to
  // learn from.
  void write_small_data(int categories = 2) {
    const char* names[] = {"box", "can", "bottle"};
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Eigen::MatrixXf centres(8, gpipm::perception::kFpfhBins);
    for (Eigen::Index i = 0; i < centres.size(); ++i) centres(i) = u(rng);
    gpipm::perception::Codebook(centres).save(path("codebook.txt"));
    std::ofstream csv(path("views.csv"));
    for (int w = 0; w < 8; ++w) csv << "w" << w << ",";
    csv << "label,group\n";
    for (int i = 0; i < 40; ++i) {
      const int c = i % categories;
      for (int w = 0; w < 8; ++w) csv << u(rng) + c * (w % 2) << ",";
      csv << names[c] << "," << names[c] << "_" << i % 4 << "\n";
    }
  }

  gpipm::testing::TempFolder dir_{"gpipm_sort_command"};
};

TEST_F(SortCommand, EveryVerbHasHelp) {
  for (const std::string verb : {"evaluate", "report", "compare"})
    for (const std::string flag : {"--help", "-h"}) {
      const CommandRun r = sort(verb + " " + flag);
      EXPECT_EQ(r.code, 0) << verb << " " << flag << ": " << r.output;
      EXPECT_TRUE(has(r.output, "usage: gpipm sort " + verb)) << r.output;
      EXPECT_TRUE(has(r.output, "Defaults:")) << r.output;
    }
  EXPECT_EQ(sort("--operator tty --help").code, 0);
}

TEST_F(SortCommand, OutputFoldersAreRefusedBeforeTheTraining) {
  write_small_data();
  for (const std::string option : {"--png-dir", "-o"}) {
    const CommandRun r = sort("evaluate --dataset " + path("views.csv") + " --codebook " + path("codebook.txt") + " " +
                       option + " " + path("a_file/x"));
    EXPECT_EQ(r.code, 1) << option << ": " << r.output;
    EXPECT_TRUE(has(r.output, path("a_file/x"))) << option << ": " << r.output;
    EXPECT_FALSE(has(r.output, "training")) << option << " refused only after the training:\n" << r.output;
  }
}

TEST_F(SortCommand, EvaluateMakesItsFoldersAndSaysHowLongTheSvmTrained) {
  write_small_data();
  const CommandRun r = sort("evaluate --dataset " + path("views.csv") + " --codebook " + path("codebook.txt") +
                     " --worlds 1 --min-objects 1 --max-objects 1 --max-cycles 1 --policies svm --png-dir " +
                     path("pictures/new/") + " -o " + path("tables/sessions.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("pictures/new/evaluation.png"))) << r.output;
  EXPECT_TRUE(fs::exists(path("tables/sessions.csv"))) << r.output;
  EXPECT_TRUE(has(r.output, "training the SVM")) << r.output;
  EXPECT_TRUE(has(r.output, "SVM (grid search over C and gamma) trained in")) << r.output;
  EXPECT_FALSE(has(r.output, "//")) << "paths joined with a doubled slash:\n" << r.output;
}

// Open set: trained without a category, the worlds still hold it; the report says where known and unseen went.
TEST_F(SortCommand, EvaluateWithAnUnseenCategoryReportsWhereKnownAndUnseenObjectsWent) {
  write_small_data(3);
  const CommandRun r = sort("evaluate --dataset " + path("views.csv") + " --codebook " + path("codebook.txt") +
                            " --worlds 1 --min-objects 3 --max-objects 3 --max-cycles 3 --policies gp_ipm --unseen bottle");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "trained on 2 categories, unseen: bottle")) << r.output;
  EXPECT_TRUE(has(r.output, "novelty threshold")) << r.output;
  for (const std::string column : {"known right bin", "known set aside", "unseen set aside", "unseen wrong bin",
                                   "wrong bins in total"})
    EXPECT_TRUE(has(r.output, column)) << column << ":\n" << r.output;
  EXPECT_TRUE(has(r.output, "| gp_ipm_closed |")) << "no closed-set row:\n" << r.output;
}

TEST_F(SortCommand, AnUnseenCategoryTheDatasetLacksIsRefusedBeforeTheTraining) {
  write_small_data(3);
  for (const std::string unseen : {"plate", "box,can"}) {
    const CommandRun r = sort("evaluate --dataset " + path("views.csv") + " --codebook " + path("codebook.txt") +
                              " --worlds 1 --unseen " + unseen);
    EXPECT_NE(r.code, 0) << unseen << ": " << r.output;
    EXPECT_TRUE(has(r.output, "--unseen")) << unseen << ": " << r.output;
    EXPECT_TRUE(has(r.output, path("views.csv"))) << unseen << ": " << r.output;
    EXPECT_FALSE(has(r.output, "training the")) << unseen << " refused only after the training:\n" << r.output;
  }
  const CommandRun q = sort("evaluate --dataset " + path("views.csv") + " --codebook " + path("codebook.txt") +
                            " --unseen bottle --unknown-quantile 1.5");
  EXPECT_NE(q.code, 0) << q.output;
  EXPECT_TRUE(has(q.output, "--unknown-quantile")) << q.output;
}

// A recorded session of two sorts: one object into its category's bin, one set aside into the open set's "unknown";
// between them, done actions of the `between` kinds on track 2.
void write_open_set_session(const std::string& path, const std::vector<uint8_t>& between = {}) {
  gpipm::sim::World world = gpipm::sim::generate_world(3, 2, {{"cup", 1.0}, {"bowl", 1.0}});
  gpipm::bag::McapWriter writer(path);
  const uint16_t text = writer.add_schema("std_msgs/msg/String", "ros2msg", std::string("string data\n"));
  const uint16_t report = writer.add_schema("gpipm_interfaces/msg/CycleReport", "ros2msg", std::string(""));
  const uint16_t worlds = writer.add_channel(text, "/sim/world", "cdr");
  const uint16_t reports = writer.add_channel(report, "/sorting/report", "cdr");
  const auto world_message = [&](uint32_t seq) {
    std_msgs::msg::String m;
    m.data = gpipm::sim::world_to_yaml(world);
    writer.write_message(worlds, seq, 1000 + seq, 1000 + seq, gpipm::bag::encode_recorded(m));
  };
  world_message(0);
  std::vector<gpipm_interfaces::msg::SortingAction> actions(between.size() + 2);
  actions.front().kind = actions.back().kind = gpipm_interfaces::msg::SortingAction::SORT;
  actions.front().bin = world.objects[0].model.category;
  actions.back().bin = "unknown";
  for (std::size_t k = 0; k < between.size(); ++k) {
    actions[k + 1].kind = between[k];
    actions[k + 1].track_id = 2;
  }
  for (uint32_t k = 0; k < actions.size(); ++k) {
    gpipm_interfaces::msg::CycleReport r;
    r.cycle = k + 1;
    r.policy = "gp_ipm";
    r.action = actions[k];
    r.result.success = true;
    writer.write_message(reports, k, 2000 + k, 2000 + k, gpipm::bag::encode_recorded(r));
  }
  world.removed = {{world.objects[0], actions.front().bin}, {world.objects[1], actions.back().bin}};
  world.objects.clear();
  world_message(1);
  writer.close();
}

TEST_F(SortCommand, ReportCountsAnObjectSetAsideAsUnknownApartFromTheWrongBins) {
  write_open_set_session(path("open_set.mcap"));
  const CommandRun r = sort("report " + path("open_set.mcap"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "1 in the right bin, 0 in a wrong bin, 1 set aside as unknown")) << r.output;
  EXPECT_FALSE(has(r.output, "wrong:")) << r.output;
}

// A look again is read back as a look, not as an isolation; a kind none of the four is an error naming the file.
TEST_F(SortCommand, ReportTellsALookAgainFromAnIsolation) {
  namespace msg = gpipm_interfaces::msg;
  write_open_set_session(path("look.mcap"), {msg::SortingAction::LOOK_AGAIN, msg::SortingAction::ISOLATE});
  const CommandRun r = sort("report " + path("look.mcap") + " --png " + path("look.png"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "2 sorts, 1 isolations, 1 looks again")) << r.output;
  EXPECT_TRUE(fs::exists(path("look.png"))) << r.output;
  write_open_set_session(path("broken.mcap"), {7});
  const CommandRun broken = sort("report " + path("broken.mcap") + " --png " + path("broken.png"));
  EXPECT_NE(broken.code, 0) << broken.output;
  EXPECT_TRUE(has(broken.output, path("broken.mcap"))) << broken.output;
  EXPECT_FALSE(fs::exists(path("broken.png"))) << broken.output;
}

// Every verb's options through CLI11: a bad, fractional or missing value, or an unknown option, is a usage error
// (exit 2) naming the option, before any file is read; `--option=value` works too.
TEST_F(SortCommand, ABadOrMissingValueIsAUsageErrorNamingTheOption) {
  const std::pair<std::string, std::string> cases[] = {
      {"evaluate --dataset d.csv --codebook c.txt --worlds 2.5", "--worlds"},
      {"evaluate --dataset d.csv --codebook c.txt --threshold high", "--threshold"},
      {"evaluate --dataset d.csv --codebook c.txt --seed -3", "--seed"},
      {"evaluate --dataset d.csv --codebook c.txt --max-cycles", "--max-cycles"},
      {"evaluate --dataset d.csv --codebook c.txt --wrolds 3", "--wrolds"},
      {"report s.mcap --threshold", "--threshold"},
      {"report s.mcap --threshold=x", "--threshold"},
      {"compare a.mcap b.mcap --replay-topic", "--replay-topic"},
      {"--operator tty --domain 3.5", "--domain"},
      {"--operator tty --domain 300", "--domain"},
      {"--operator tty --action ''", "--action"},
      {"--operator tty --forward /arm", "--forward-result"},
  };
  for (const auto& [args, option] : cases) {
    const CommandRun r = sort(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.output;
    EXPECT_TRUE(has(r.output, option)) << args << ": " << r.output;
    EXPECT_FALSE(has(r.output, "training")) << args << ": " << r.output;
  }
}

// --png makes its folder, as every output option does.
TEST_F(SortCommand, ReportTakesOptionEqualsValueAndMakesThePngFolder) {
  write_open_set_session(path("open_set.mcap"));
  const CommandRun r = sort("report --report-topic=/sorting/report " + path("open_set.mcap") + " --png=" +
                            path("pictures/session.png"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("pictures/session.png"))) << r.output;
  const CommandRun two = sort("report " + path("open_set.mcap") + " " + path("other.mcap"));
  EXPECT_EQ(two.code, 2) << two.output;
  EXPECT_TRUE(has(two.output, path("other.mcap"))) << two.output;
}

}  // namespace

