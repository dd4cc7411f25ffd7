// Class belief fusion: the normalised product of the views' probabilities, with a floor.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "gpipm_scene/class_belief.hpp"

using gpipm::scene::ClassBelief;

TEST(ClassBelief, TwoAgreeingViewsAreMoreConfidentThanOne) {
  ClassBelief belief;
  belief.fuse({0.6, 0.4}, 1e-3);
  EXPECT_NEAR(belief.confidence(), 0.6, 1e-12);
  belief.fuse({0.6, 0.4}, 1e-3);
  EXPECT_EQ(belief.views(), 2);
  EXPECT_EQ(belief.most_likely(), 0);
  EXPECT_NEAR(belief.probabilities()[0], 0.36 / (0.36 + 0.16), 1e-12);  // 0.692
  EXPECT_NEAR(belief.probabilities()[0] + belief.probabilities()[1], 1.0, 1e-12);
}

TEST(ClassBelief, FloorLetsLaterViewsOverturnAConfidentWrongOne) {
  ClassBelief belief;
  belief.fuse({1.0, 0.0, 0.0}, 1e-3);  // certain, and wrong
  belief.fuse({0.0, 1.0, 0.0}, 1e-3);
  EXPECT_NEAR(belief.probabilities()[0], belief.probabilities()[1], 1e-12);
  belief.fuse({0.2, 0.8, 0.0}, 1e-3);
  EXPECT_EQ(belief.most_likely(), 1);
  EXPECT_GT(belief.probabilities()[2], 0.0);  // never exactly zero
}

TEST(ClassBelief, ManyViewsDoNotUnderflow) {
  ClassBelief belief;
  for (int v = 0; v < 5000; ++v) belief.fuse({0.45, 0.55}, 1e-3);
  EXPECT_TRUE(std::isfinite(belief.probabilities()[0]));
  EXPECT_NEAR(belief.probabilities()[1], 1.0, 1e-12);
  EXPECT_EQ(belief.views(), 5000);
}

TEST(ClassBelief, RejectsAWrongSizeOrNonProbability) {
  ClassBelief belief;
  belief.fuse({0.5, 0.5}, 1e-3);
  try {
    belief.fuse({0.2, 0.3, 0.5}, 1e-3);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("3 class probabilities for a belief over 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(belief.fuse({NAN, 0.5}, 1e-3), std::invalid_argument);
  EXPECT_THROW(belief.fuse({1.5, -0.5}, 1e-3), std::invalid_argument);
  EXPECT_EQ(belief.views(), 1);  // the bad views changed nothing
}

TEST(ClassBelief, TheSameViewAgainReplacesItsEvidenceInsteadOfAddingToIt) {
  ClassBelief belief;
  for (int i = 0; i < 5; ++i) belief.fuse_view({0.6, 0.4}, 1e-3, 7);
  EXPECT_NEAR(belief.confidence(), 0.6, 1e-12);  // five looks from one place are one view's evidence
  EXPECT_EQ(belief.views(), 5);
  EXPECT_EQ(belief.distinct_views(), 1);
  belief.fuse_view({0.7, 0.3}, 1e-3, 7);  // the latest of that place counts
  EXPECT_NEAR(belief.confidence(), 0.7, 1e-12);
  belief.fuse_view({0.6, 0.4}, 1e-3, 8);  // another place is new evidence
  EXPECT_NEAR(belief.probabilities()[0], 0.42 / (0.42 + 0.12), 1e-12);
  EXPECT_EQ(belief.distinct_views(), 2);
  EXPECT_THROW(belief.fuse_view({0.5, 0.3, 0.2}, 1e-3, 9), std::invalid_argument);
}
