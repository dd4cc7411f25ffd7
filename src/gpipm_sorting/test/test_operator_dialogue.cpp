#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "gpipm_sorting/operator_dialogue.hpp"

using namespace gpipm::sorting;

namespace {

SortingActionView action(ActionKind kind) {
  SortingActionView a;
  a.action_id = 7;
  a.cycle = 3;
  a.kind = kind;
  a.track_id = 4;
  a.bin = "mug";
  a.x = 0.1213;
  a.y = -0.0496;
  a.z = 0.8;
  return a;
}

}  // namespace

TEST(DescribeAction, SortNamesCycleActionPositionTrackAndBin) {
  EXPECT_EQ(describe_action(action(ActionKind::sort)),
            "cycle 3, action 7: put the object at (0.12, -0.05) m (track 4) into the 'mug' bin");
}

TEST(DescribeAction, IsolateAsksToMoveTheObjectAway) {
  EXPECT_EQ(describe_action(action(ActionKind::isolate)),
            "cycle 3, action 7: move the object at (0.12, -0.05) m (track 4) away from the others");
}

TEST(DescribeAction, LookAgainAndNoneNeedNoMove) {
  EXPECT_EQ(describe_action(action(ActionKind::look_again)), "cycle 3, action 7: nothing to move, the camera looks again");
  EXPECT_EQ(describe_action(action(ActionKind::none)), "cycle 3, action 7: nothing to do");
}

TEST(DescribeAction, ACoordinateRoundingToZeroHasNoMinusSign) {
  SortingActionView a = action(ActionKind::isolate);
  a.x = -0.001;
  a.y = 0.3;
  EXPECT_NE(describe_action(a).find("(0.00, 0.30) m"), std::string::npos) << describe_action(a);
}

TEST(DescribeAction, NonFinitePositionIsShownNotHidden) {
  SortingActionView a = action(ActionKind::sort);
  a.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(describe_action(a).find("(nan, -0.05)"), std::string::npos) << describe_action(a);
}

TEST(DescribeAction, UnknownKindIsNamedWithItsNumber) {
  const auto a = action(static_cast<ActionKind>(9));
  EXPECT_FALSE(is_known(a.kind));
  EXPECT_EQ(describe_action(a), "cycle 3, action 7: unknown action kind 9");
  EXPECT_TRUE(is_known(ActionKind::sort));
  EXPECT_TRUE(is_known(ActionKind::none));
}

TEST(ParseAnswer, EnterYesAndDoneMeanDone) {
  for (const char* line : {"", "   ", "\r", "y", "Y", "yes", " YES ", "done", "Done\r", "\tdone\t"}) {
    const Answer a = parse_answer(line);
    EXPECT_EQ(a.kind, Answer::Kind::done) << "'" << line << "'";
    EXPECT_TRUE(result_success(a));
    EXPECT_EQ(result_message(a), "done by the operator");
  }
}

TEST(ParseAnswer, NoWithAReasonKeepsTheReasonAsTyped) {
  for (const char* line : {"n the bin is full", "N   the bin is full  ", "no the bin is full", "NO\tthe bin is full"}) {
    const Answer a = parse_answer(line);
    EXPECT_EQ(a.kind, Answer::Kind::refused) << line;
    EXPECT_EQ(a.reason, "the bin is full") << line;
    EXPECT_FALSE(result_success(a));
    EXPECT_EQ(result_message(a), "refused by the operator: the bin is full");
  }
  EXPECT_EQ(parse_answer("n Mug Is Stuck").reason, "Mug Is Stuck");
}

TEST(ParseAnswer, NoWithoutAReasonIsRefusedByTheOperator) {
  for (const char* line : {"n", "no", " No ", "N\r"}) {
    const Answer a = parse_answer(line);
    EXPECT_EQ(a.kind, Answer::Kind::refused) << line;
    EXPECT_EQ(a.reason, "refused by the operator");
    EXPECT_EQ(result_message(a), "refused by the operator");
  }
}

TEST(ParseAnswer, SkipIsARefusalSaidSo) {
  for (const char* line : {"s", "skip", " SKIP "}) {
    const Answer a = parse_answer(line);
    EXPECT_EQ(a.kind, Answer::Kind::skipped) << line;
    EXPECT_FALSE(result_success(a));
    EXPECT_EQ(result_message(a), "skipped by the operator");
  }
}

TEST(ParseAnswer, QuitStopsAndAnswersNoAction) {
  for (const char* line : {"q", "quit", "Q", " QUIT\r"}) EXPECT_EQ(parse_answer(line).kind, Answer::Kind::quit) << line;
  EXPECT_THROW(result_message(parse_answer("q")), std::invalid_argument);
  EXPECT_FALSE(result_success(parse_answer("q")));
}

TEST(ParseAnswer, AnythingElseIsUnrecognisedAndKeepsTheLine) {
  for (const char* line : {"ok", "yess", "y it is done", "nope", "skip it", "quit now", "d", "1"}) {
    const Answer a = parse_answer(line);
    EXPECT_EQ(a.kind, Answer::Kind::unrecognised) << line;
    EXPECT_FALSE(result_success(a));
  }
  EXPECT_EQ(parse_answer("  what now?  ").reason, "what now?");
  EXPECT_THROW(result_message(parse_answer("what")), std::invalid_argument);
}

TEST(Prompt, NamesEveryAnswerForBothModes) {
  for (bool arm : {false, true}) {
    const std::string p = answer_prompt(arm), h = answer_help(arm);
    for (const char* word : {"y", "n REASON", "s", "q"}) EXPECT_NE(p.find(word), std::string::npos) << p;
    EXPECT_EQ(p.find('\n'), std::string::npos);
    EXPECT_NE(h.find("reason"), std::string::npos) << h;
  }
  EXPECT_NE(answer_prompt(true).find("arm"), std::string::npos);
  EXPECT_EQ(answer_prompt(false).find("arm"), std::string::npos);
}

TEST(ParseAnswer, ACorrectionNamesTheCategoryAsTyped) {
  for (const char* line : {"n it is a cup", "no It is a cup", " N it's a cup ", "n its a cup", "l cup", "LABEL cup",
                           "label   cup\r"}) {
    const Answer a = parse_answer(line);
    EXPECT_EQ(a.kind, Answer::Kind::refused) << line;
    EXPECT_EQ(a.label, "cup") << line;
    EXPECT_FALSE(result_success(a));
    EXPECT_EQ(result_message(a), "refused by the operator: it is a cup") << line;
  }
  EXPECT_EQ(parse_answer("n it is an Apple").label, "Apple");
  EXPECT_EQ(parse_answer("n the bin is full").label, "");  // a reason, not a correction
  EXPECT_EQ(parse_answer("n").label, "");
  EXPECT_EQ(parse_answer("l").kind, Answer::Kind::unrecognised);  // a label needs a category
  EXPECT_EQ(parse_answer("label").kind, Answer::Kind::unrecognised);
}

TEST(ParseCorrection, ReadsBackWhatResultMessageWrites) {
  for (const char* line : {"n it is a cup", "l coffee mug", "n it's an apple"}) {
    const Answer a = parse_answer(line);
    EXPECT_EQ(parse_correction(result_message(a)), a.label) << line;
  }
  EXPECT_EQ(parse_correction("refused by the operator: it is a cup"), "cup");
  EXPECT_EQ(parse_correction("refused by the operator: the bin is full"), "");
  EXPECT_EQ(parse_correction("refused by the operator"), "");
  EXPECT_EQ(parse_correction("done by the operator"), "");
  EXPECT_EQ(parse_correction("refused: no object within 0.08 m"), "");
  EXPECT_EQ(parse_correction("refused by the operator: it is a "), "");
}

TEST(Prompt, SaysHowToNameTheCategory) {
  for (bool arm : {false, true}) {
    EXPECT_NE(answer_prompt(arm).find("l CAT"), std::string::npos) << answer_prompt(arm);
    EXPECT_NE(answer_help(arm).find("it is a CAT"), std::string::npos) << answer_help(arm);
  }
}
