#include <gtest/gtest.h>

#include "covnav/core/agent_track.h"
#include "covnav/core/error.h"

using covnav::core::AgentTrack;

TEST(AgentTrack, AppendRequiresIncreasingFiniteSamples) {
  AgentTrack t;
  t.id = 3;
  t.append(0.0, {0, 0});
  t.append(0.4, {1, 0});
  EXPECT_THROW(t.append(0.4, {2, 0}), covnav::Error);
  EXPECT_THROW(t.append(0.2, {2, 0}), covnav::Error);
  EXPECT_THROW(t.append(0.8, {NAN, 0}), covnav::Error);
  EXPECT_EQ(t.size(), 2u);
}

TEST(AgentTrack, UntilAndAfterSplitAtT0) {
  AgentTrack t;
  for (int k = 0; k < 5; ++k) t.append(0.4 * k, {double(k), 0});
  const auto past = t.until(0.8);
  const auto fut = t.after(0.8);
  ASSERT_EQ(past.size(), 3u);
  ASSERT_EQ(fut.size(), 2u);
  EXPECT_DOUBLE_EQ(past.p_world.back().x(), 2.0);
  EXPECT_DOUBLE_EQ(fut.p_world.front().x(), 3.0);
}
