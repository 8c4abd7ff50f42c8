// The short soak of the navigation loop (the long one: build/bin/bench_soak, docs/results.md).
#include <gtest/gtest.h>

#include "covnav/scenarios/soak.h"

namespace covnav::scenarios {
namespace {

// 400 cycles with every fault class injected at random (5 % each): nothing escapes, every
// command is within the robot's limits, and a cycle with one fault names it.
TEST(Soak, SurvivesEveryFaultClassInjectedAtRandom) {
  SoakOptions o;
  o.cycles = 400;
  o.fault_rate = 0.05;
  o.overrun_ms = 30.0;
  o.cycle_budget_ms = 25.0;
  const SoakReport r = runSoak(o);
  SCOPED_TRACE(r.text());
  EXPECT_EQ(r.cycles, 400u);
  EXPECT_EQ(r.exceptions, 0u);
  EXPECT_EQ(r.commands_checked, 400u * 8u);
  EXPECT_EQ(r.commands_over_limits, 0u);
  for (int i = 0; i < kSoakFaultCount; ++i) {
    EXPECT_GE(r.injected[i], 3u) << soakFaultName(static_cast<SoakFault>(i));
    EXPECT_EQ(r.unnamed[i], 0u) << soakFaultName(static_cast<SoakFault>(i));
  }
  EXPECT_GT(r.clean_cycles, 100u);
  EXPECT_GT(r.braking_cycles, 0u);
  EXPECT_GT(r.continued_cycles, 0u);
  EXPECT_GT(r.drives, 1u);
  EXPECT_GT(r.latency_p99_ms, 0.0);
}

TEST(Soak, RejectsBadOptions) {
  SoakOptions o;
  o.fault_rate = 1.5;
  EXPECT_NE(o.validate(), "");
  o = {};
  o.overrun_ms = o.cycle_budget_ms;
  EXPECT_NE(o.validate(), "");
  EXPECT_EQ(SoakOptions{}.validate(), "");
}

}  // namespace
}  // namespace covnav::scenarios
