// The session picture: it spans its whole width however few the cycles, draws each action's kind and outcome in
// their own colours, tells a refused action apart from none, grows in height (not width) for a long session and
// names the file it cannot write; and the text it writes per cycle names the track, object, bin, outcome and why.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "gpipm_sorting/cycle_summary.hpp"
#include "gpipm_sorting/session_plot.hpp"

using namespace gpipm::sorting;

namespace {

CycleRecord cycle(Decision::Kind kind, bool executed) {
  CycleRecord c;
  c.decision.kind = kind;
  c.decision.track_id = 4;
  c.executed = executed;
  c.confidences = {0.95, 0.6, 0.3};
  return c;
}

// A session of `n` cycles going round sort (right bin), isolate, look again, a refused sort and none.
SessionResult session(int n) {
  SessionResult s;
  s.policy = "gp_ipm";
  s.world = "test";
  s.objects = 3;
  const Decision::Kind kinds[] = {Decision::Kind::sort, Decision::Kind::isolate, Decision::Kind::look,
                                  Decision::Kind::sort, Decision::Kind::none};
  for (int i = 0; i < n; ++i) {
    const Decision::Kind kind = kinds[i % 5];
    CycleRecord c = cycle(kind, i % 5 != 3 && kind != Decision::Kind::none);
    c.cycle = i + 1;
    c.bin = c.true_category = kind == Decision::Kind::sort ? "mug" : "";
    c.correct = c.executed && kind == Decision::Kind::sort;
    s.cycles.push_back(c);
  }
  return s;
}

std::filesystem::path temp_png(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("session_plot_" + name + std::to_string(::getpid()) + ".png");
}

cv::Mat draw(const SessionResult& s, const std::string& name, const std::vector<double>& acted = {}) {
  const auto path = temp_png(name);
  write_session_png(s, path.string(), 0.8, acted);
  cv::Mat img = cv::imread(path.string());
  std::filesystem::remove(path);
  return img;
}

// Pixels of exactly `colour` at or right of column `from_x`.
int pixels_of(const cv::Mat& img, const std::array<std::uint8_t, 3>& colour, int from_x = 0) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = from_x; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) == cv::Vec3b(colour[0], colour[1], colour[2]);
  return n;
}

}  // namespace

TEST(SessionPlot, AShortSessionSpansTheWholeWidth) {
  const cv::Mat img = draw(session(3), "short");
  ASSERT_FALSE(img.empty());
  // The third of three cycles (a look) is drawn in the last quarter of the picture, not in its first half.
  EXPECT_GT(pixels_of(img, kind_colour(Decision::Kind::look), img.cols * 3 / 4), 100);
  EXPECT_GT(pixels_of(img, kind_colour(Decision::Kind::sort)), 100);
}

TEST(SessionPlot, EveryActionKindAndOutcomeHasItsOwnColourInThePicture) {
  const cv::Mat img = draw(session(5), "kinds");
  ASSERT_FALSE(img.empty());
  const Decision::Kind kinds[] = {Decision::Kind::sort, Decision::Kind::isolate, Decision::Kind::look,
                                  Decision::Kind::none};
  for (const auto a : kinds) {
    EXPECT_GT(pixels_of(img, kind_colour(a)), 100) << "kind " << static_cast<int>(a) << " not drawn";
    for (const auto b : kinds) {
      if (a != b) {
        EXPECT_NE(kind_colour(a), kind_colour(b));
      }
    }
  }
  for (const auto o : {CycleOutcome::right_bin, CycleOutcome::refused, CycleOutcome::done})
    EXPECT_GT(pixels_of(img, outcome_colour(o)), 100) << "outcome " << static_cast<int>(o) << " not drawn";
}

TEST(SessionPlot, ARefusedActionIsNotDrawnAsNone) {
  EXPECT_EQ(cycle_outcome(cycle(Decision::Kind::sort, false)), CycleOutcome::refused);
  EXPECT_EQ(cycle_outcome(cycle(Decision::Kind::none, false)), CycleOutcome::none);
  EXPECT_NE(outcome_colour(CycleOutcome::refused), outcome_colour(CycleOutcome::none));
  EXPECT_NE(outcome_colour(CycleOutcome::refused), outcome_colour(CycleOutcome::done));
}

TEST(SessionPlot, ALongSessionGrowsInHeightNotWidth) {
  const cv::Mat short_one = draw(session(3), "few"), long_one = draw(session(45), "many");
  ASSERT_FALSE(short_one.empty());
  ASSERT_FALSE(long_one.empty());
  EXPECT_EQ(long_one.cols, short_one.cols);
  EXPECT_GT(long_one.rows, short_one.rows + 400) << "one text row per cycle";
}

TEST(SessionPlot, TheTrackActedOnIsRingedInItsKindsColour) {
  const SessionResult s = session(1);  // a sort
  const int plain = pixels_of(draw(s, "plain"), kind_colour(Decision::Kind::sort));
  const int ringed = pixels_of(draw(s, "ringed", {0.95}), kind_colour(Decision::Kind::sort));
  EXPECT_GT(ringed, plain);
  EXPECT_EQ(pixels_of(draw(s, "unknown", {std::nan("")}), kind_colour(Decision::Kind::sort)), plain);
}

TEST(SessionPlot, BadInputNamesThePath) {
  const std::string unwritable = "/nonexistent_session_plot_dir/session.png";
  try {
    write_session_png(session(3), unwritable, 0.8);
    ADD_FAILURE() << "no error for " << unwritable;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
  const auto path = temp_png("mismatch");
  try {
    write_session_png(session(3), path.string(), 0.8, {0.5});
    ADD_FAILURE() << "one acted-on confidence for three cycles taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(CycleSummary, TheLineNamesTrackObjectBinOutcomeAndWhy) {
  CycleRecord c = cycle(Decision::Kind::sort, true);
  c.object_id = 7;
  c.true_category = "mug";
  c.bin = "bowl";
  c.decision.reason = "confidence 0.93 >= threshold 0.8";
  EXPECT_EQ(cycle_outcome(c), CycleOutcome::wrong_bin);
  const std::string line = cycle_line(c);
  for (const char* part : {"track 4", "object 7", "mug", "bowl", "wrong", "confidence 0.93"})
    EXPECT_NE(line.find(part), std::string::npos) << part << " missing in: " << line;
  c.executed = false;
  c.corrected_to = "mug";
  EXPECT_EQ(cycle_outcome(c), CycleOutcome::corrected);
  c.corrected_to.clear();
  c.outcome = "refused: nothing within 0.08 m";
  EXPECT_EQ(cycle_outcome(c), CycleOutcome::refused);
  EXPECT_NE(cycle_line(c).find("nothing within 0.08 m"), std::string::npos) << cycle_line(c);
}

TEST(CycleSummary, ASortIsJudgedOnlyWhenTheCategoryIsKnown) {
  CycleRecord c = cycle(Decision::Kind::sort, true);
  c.bin = "unknown";
  EXPECT_EQ(cycle_outcome(c), CycleOutcome::done) << "no category recorded: not judged wrong";
  c.true_category = "mug";
  EXPECT_EQ(cycle_outcome(c), CycleOutcome::set_aside);
  c.bin = c.true_category;
  c.correct = true;
  EXPECT_EQ(cycle_outcome(c), CycleOutcome::right_bin);
}

TEST(CycleSummary, ActionsAreCountedByKindRefusedOnesToo) {
  const ActionCounts n = count_actions(session(5));
  EXPECT_EQ(n.sorts, 2);
  EXPECT_EQ(n.isolations, 1);
  EXPECT_EQ(n.looks, 1);
  EXPECT_EQ(n.refused, 1);
  EXPECT_EQ(n.actions(), 4);
}
