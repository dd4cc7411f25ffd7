// `gpipm learn` as a newcomer runs it, as a real process: predictions for a file without labels, errors that
// name both files, and output folders that are made (or refused) before any training.
#include <gpipm/testing/command_run.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fs = std::filesystem;

namespace {

using gpipm::testing::CommandRun;

CommandRun learn(const std::string& args) { return gpipm::testing::run_command_line(std::string(GPIPM_LEARN_EXE) + " " + args); }

bool has(const std::string& text, const std::string& part) { return gpipm::testing::contains(text, part); }

class LearnCommand : public ::testing::Test {
 protected:
  // Two well separated classes of 3-d points; `labelled` false leaves the label column out.
  void write_data(const std::string& name, bool labelled, int features = 3) {
    std::ofstream csv(path(name));
    for (int f = 0; f < features; ++f) csv << "f" << f << (f + 1 < features || labelled ? "," : "");
    csv << (labelled ? "label\n" : "\n");
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.3);
    for (int i = 0; i < 24; ++i) {
      for (int f = 0; f < features; ++f) csv << (i % 2) * 3.0 + noise(rng) << (f + 1 < features || labelled ? "," : "");
      csv << (labelled ? (i % 2 ? "mug\n" : "can\n") : "\n");
    }
  }
  void SetUp() override {
    write_data("train.csv", true);
    write_data("new.csv", false);
    write_data("wide.csv", true, 5);
  }
  std::string path(const std::string& name) const { return dir_.path(name); }
  CommandRun train(const std::string& output) { return learn("train " + path("train.csv") + " --theta 0,0 --quiet -o " + output); }

  gpipm::testing::TempFolder dir_{"gpipm_learn_command"};
};

TEST_F(LearnCommand, PredictsUnlabelledDataWithLabelColumnNone) {
  ASSERT_EQ(train(path("m.gpm")).code, 0);
  // Without the option the last feature is taken as the label: the error names both files and the way out.
  const CommandRun guessed = learn("predict " + path("m.gpm") + " " + path("new.csv"));
  EXPECT_EQ(guessed.code, 1) << guessed.output;
  EXPECT_TRUE(has(guessed.output, path("new.csv")) && has(guessed.output, path("m.gpm"))) << guessed.output;
  EXPECT_TRUE(has(guessed.output, "last column") && has(guessed.output, "--label-column none")) << guessed.output;

  const CommandRun r = learn("predict " + path("m.gpm") + " " + path("new.csv") + " --label-column none -o " +
                      path("out/predictions.csv"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(has(r.output, "accuracy")) << "no labels, so no accuracy:\n" << r.output;
  std::ifstream predictions(path("out/predictions.csv"));
  int lines = 0;
  for (std::string line; std::getline(predictions, line);) ++lines;
  EXPECT_EQ(lines, 25);  // the header and one row per example
  // Training needs labels.
  EXPECT_EQ(learn("train " + path("train.csv") + " --label-column none -o " + path("x.gpm")).code, 2);
}

TEST_F(LearnCommand, FeatureCountMismatchNamesBothFiles) {
  ASSERT_EQ(train(path("m.gpm")).code, 0);
  for (const std::string verb : {"predict", "evaluate"}) {
    const CommandRun r = learn(verb + " " + path("m.gpm") + " " + path("wide.csv"));
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_TRUE(has(r.output, path("wide.csv")) && has(r.output, path("m.gpm"))) << verb << ": " << r.output;
    EXPECT_FALSE(has(r.output, "--label-column none")) << "5 against 3 is not a label taken as a feature";
  }
}

TEST_F(LearnCommand, OutputFoldersAreMadeOrRefusedBeforeTheWork) {
  const CommandRun made = train(path("new_dir/sub/m.gpm"));
  EXPECT_EQ(made.code, 0) << made.output;
  EXPECT_TRUE(fs::exists(path("new_dir/sub/m.gpm")));

  const CommandRun blocked = train(path("a_file/m.gpm"));
  EXPECT_EQ(blocked.code, 1) << blocked.output;
  EXPECT_TRUE(has(blocked.output, path("a_file/m.gpm"))) << blocked.output;
  EXPECT_FALSE(has(blocked.output, "training on")) << "refused only after reading and training:\n" << blocked.output;

  const CommandRun predict = learn("predict " + path("new_dir/sub/m.gpm") + " " + path("train.csv") + " -o " +
                            path("a_file/p.csv"));
  EXPECT_EQ(predict.code, 1) << predict.output;
  EXPECT_TRUE(has(predict.output, path("a_file/p.csv"))) << predict.output;

  const CommandRun plots = learn("evaluate " + path("train.csv") + " --folds 2 --theta 0,0 --quiet --plots " + path("plots/"));
  EXPECT_EQ(plots.code, 0) << plots.output;
  EXPECT_TRUE(fs::exists(path("plots/train_gp_confusion.png"))) << plots.output;
  EXPECT_FALSE(has(plots.output, "//")) << "paths joined with a doubled slash:\n" << plots.output;
  const CommandRun no_plots = learn("evaluate " + path("train.csv") + " --folds 2 --theta 0,0 --plots " + path("a_file/p"));
  EXPECT_EQ(no_plots.code, 1) << no_plots.output;
  EXPECT_TRUE(has(no_plots.output, path("a_file/p"))) << no_plots.output;
  EXPECT_FALSE(has(no_plots.output, " on 24 examples")) << "refused only after the cross-validation:\n" << no_plots.output;
}

// evaluate --domain: the table per setting and a plot each; errors that name the file or both files.
TEST_F(LearnCommand, EvaluatesPerDomain) {
  {  // train.csv with a group column: scenes s0..s3
    std::ifstream in(path("train.csv"));
    std::ofstream out(path("grouped.csv"));
    int row = -1;
    for (std::string line; std::getline(in, line); ++row) out << line << (row < 0 ? ",group" : ",s" + std::to_string(row % 4)) << "\n";
  }
  const std::string both = " --domain sim=" + path("train.csv") + " --domain real=" + path("grouped.csv");
  const CommandRun r = learn("evaluate" + both + " --theta 0,0 --quiet --plots " + path("domains"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const std::string setting : {"sim->real", "real->real", "mixed->real"}) EXPECT_TRUE(has(r.output, setting)) << r.output;
  EXPECT_TRUE(fs::exists(path("domains/sim_to_real_confusion.png")));
  EXPECT_TRUE(fs::exists(path("domains/mixed_to_real_confusion.png")));

  const CommandRun no_groups = learn("evaluate --domain sim=" + path("grouped.csv") + " --domain real=" + path("train.csv"));
  EXPECT_EQ(no_groups.code, 1) << no_groups.output;
  EXPECT_TRUE(has(no_groups.output, path("train.csv")) && has(no_groups.output, "group")) << no_groups.output;
  const CommandRun wide = learn("evaluate --domain sim=" + path("wide.csv") + " --domain real=" + path("grouped.csv"));
  EXPECT_EQ(wide.code, 1) << wide.output;
  EXPECT_TRUE(has(wide.output, path("wide.csv")) && has(wide.output, path("grouped.csv"))) << wide.output;
  EXPECT_EQ(learn("evaluate" + both + " --target nowhere").code, 2);
  EXPECT_EQ(learn("evaluate --domain " + path("grouped.csv")).code, 2);  // no NAME=
  EXPECT_EQ(learn("evaluate " + path("grouped.csv") + both).code, 2);    // DATA.csv and --domain
}

TEST_F(LearnCommand, EveryVerbHasHelp) {
  for (const std::string verb : {"train", "predict", "evaluate"})
    for (const std::string flag : {"--help", "-h"}) {
      const CommandRun r = learn(verb + " " + flag);
      EXPECT_EQ(r.code, 0) << verb << " " << flag;
      EXPECT_TRUE(has(r.output, "gpipm learn " + verb + " ")) << r.output;
    }
}

}  // namespace
