#include <gtest/gtest.h>

#include "gpipm_sorting/input_pause.hpp"

using gpipm::sorting::InputPause;
using Event = InputPause::Event;
using namespace std::chrono_literals;

TEST(InputPause, PausesOnALossSaysEveryChangeAndResumesAfterTheGrace) {
  InputPause p(120s, 1.5s);
  const auto t0 = InputPause::Clock::now();
  EXPECT_EQ(p.update("", t0, false), Event::none);
  EXPECT_EQ(p.update("/a", t0 + 1s, false), Event::paused);
  EXPECT_TRUE(p.paused());
  EXPECT_EQ(p.update("/a", t0 + 2s, false), Event::none);
  EXPECT_EQ(p.update("/a, /b", t0 + 3s, false), Event::paused);
  EXPECT_EQ(p.missing(), "/a, /b");
  EXPECT_EQ(p.update("", t0 + 4s, false), Event::back);
  EXPECT_EQ(p.update("", t0 + 5s, false), Event::none) << "within the grace";
  EXPECT_TRUE(p.paused());
  EXPECT_EQ(p.update("", t0 + 6s, false), Event::resumed);
  EXPECT_FALSE(p.paused());
  EXPECT_EQ(p.pause_length(), 5s);
}

TEST(InputPause, ALossThatComesBackDuringTheGraceWaitsTheGraceAgain) {
  InputPause p(120s, 1.5s);
  const auto t0 = InputPause::Clock::now();
  p.update("/a", t0, false);
  EXPECT_EQ(p.update("", t0 + 1s, false), Event::back);
  EXPECT_EQ(p.update("/a", t0 + 2s, false), Event::none) << "the same input missing: said already";
  EXPECT_EQ(p.update("", t0 + 3s, false), Event::back);
  EXPECT_EQ(p.update("", t0 + 4s, false), Event::none);
  EXPECT_EQ(p.update("", t0 + 5s, false), Event::resumed);
}

TEST(InputPause, GivesUpAfterMaxPauseAndStartsWithoutAGrace) {
  InputPause p(10s, 1.5s);
  const auto t0 = InputPause::Clock::now();
  EXPECT_EQ(p.update("/a", t0, true), Event::paused);
  EXPECT_EQ(p.update("", t0 + 1s, true), Event::resumed) << "before the first cycle nothing is in flight";
  p.update("/a", t0 + 2s, false);
  EXPECT_EQ(p.update("/a", t0 + 12s, false), Event::none);
  EXPECT_EQ(p.update("/a", t0 + 12500ms, false), Event::gave_up);
}
