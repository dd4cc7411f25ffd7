// The scene model component's memory for the operator's corrections (operator_labels.hpp): the view and object
// a corrected track was last seen as, and the label that then stands for its belief.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "gpipm_sorting/operator_labels.hpp"

using gpipm::sorting::OperatorLabels;

TEST(OperatorLabels, ACorrectionFindsTheLastViewOfTheTrack) {
  OperatorLabels labels;
  labels.note_view(100, {7, 8}, {1, 2});
  labels.note_view(200, {3, 4, 5}, {2, 0, 1});  // object 4 had no track
  const auto seen = labels.correct(1, "cup", {"mug", "cup"});
  ASSERT_TRUE(seen.has_value());
  EXPECT_EQ(seen->stamp_ns, 200);
  EXPECT_EQ(seen->object_id, 5u);
  EXPECT_EQ(labels.told(1), 1);
  EXPECT_EQ(labels.told(2), -1);
}

TEST(OperatorLabels, AnUnseenTrackIsToldButHasNothingToLearn) {
  OperatorLabels labels;
  EXPECT_FALSE(labels.correct(9, "mug", {"mug", "cup"}).has_value());
  EXPECT_EQ(labels.told(9), 0);
}

TEST(OperatorLabels, ALabelThatIsNoClassIsRefusedNamingIt) {
  OperatorLabels labels;
  labels.note_view(100, {7}, {1});
  try {
    labels.correct(1, "teapot", {"mug", "cup"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("teapot"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mug"), std::string::npos) << e.what();
  }
  EXPECT_EQ(labels.told(1), -1);
  labels.clear();
  EXPECT_FALSE(labels.correct(1, "cup", {"mug", "cup"}).has_value());  // a new table: nothing seen
}
