#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "covnav/core/error.h"

#include "common/test_data.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/windows.h"

using covnav::prediction::buildWindows;
using covnav::prediction::parseTrajectoryText;
using covnav::test::Walker;
using covnav::test::walkersToText;

TEST(Windows, SlidingWindowsOverFullTracks) {
  // Two walkers present in 25 frames: 25 - 20 + 1 = 6 windows, each with two targets.
  const auto rec = parseTrajectoryText(
      walkersToText({{1, {0, 0}, {1, 0}, 0, 25}, {2, {0, 5}, {0, 1}, 0, 25}}), "two");
  const auto w = buildWindows(rec);
  ASSERT_EQ(w.size(), 6u);
  EXPECT_EQ(w[0].targets.size(), 2u);
  EXPECT_EQ(w[1].first_frame, 10);
  EXPECT_NEAR(w[0].observation.t0_s, 7 * 0.4, 1e-9);
  for (const auto& win : w) {
    for (const auto& a : win.observation.agents) {
      EXPECT_EQ(a.size(), 8u);
      EXPECT_LE(a.t_s.back(), win.observation.t0_s + 1e-9);
    }
    for (const auto& f : win.future) EXPECT_EQ(f.size(), 12u);
  }
}

TEST(Windows, NeedTwoFullLengthTargets) {
  // Walker 2 leaves after 15 frames: never a target, so no window has two targets.
  const auto rec = parseTrajectoryText(
      walkersToText({{1, {0, 0}, {1, 0}, 0, 25}, {2, {0, 5}, {0, 1}, 0, 15}}), "one");
  EXPECT_TRUE(buildWindows(rec).empty());
  covnav::prediction::WindowOptions opt;
  opt.min_targets = 1;
  EXPECT_EQ(buildWindows(rec, opt).size(), 6u);
}

TEST(Windows, PartialNeighboursKeptButNotTargets) {
  // Walker 3 appears at frame 50 (observed 3 times in the first window ending at frame 70).
  const auto rec = parseTrajectoryText(
      walkersToText(
          {{1, {0, 0}, {1, 0}, 0, 20}, {2, {0, 5}, {0, 1}, 0, 20}, {3, {5, 5}, {1, 1}, 50, 10}}),
      "partial");
  const auto w = buildWindows(rec);
  ASSERT_EQ(w.size(), 1u);
  ASSERT_EQ(w[0].observation.agents.size(), 3u);
  EXPECT_EQ(w[0].targets.size(), 2u);
  EXPECT_EQ(w[0].observation.agents[2].size(), 3u);
  EXPECT_EQ(w[0].future[2].size(), 7u);
}

TEST(Windows, NeverStraddleAGap) {
  // Frames 0..150 (16 frames), a gap, then 1000..1150: no 20-frame run exists.
  std::string text = walkersToText({{1, {0, 0}, {1, 0}, 0, 16},
                                    {2, {0, 5}, {0, 1}, 0, 16},
                                    {1, {0, 0}, {1, 0}, 1000, 16},
                                    {2, {0, 5}, {0, 1}, 1000, 16}});
  // Ids repeat across the gap (same people re-annotated), which is legal.
  const auto rec = parseTrajectoryText(text, "gap");
  EXPECT_EQ(rec.frames.size(), 32u);
  EXPECT_TRUE(buildWindows(rec).empty());
}

TEST(Windows, RejectsBadOptions) {
  const auto rec = parseTrajectoryText(walkersToText({{1, {0, 0}, {1, 0}, 0, 25}}), "x");
  covnav::prediction::WindowOptions opt;
  opt.obs_len = 0;
  EXPECT_THROW(buildWindows(rec, opt), covnav::Error);
}
