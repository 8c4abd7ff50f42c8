// The navigation loop's memory of where people appear (NavigationLoop::appearances).
#include <gtest/gtest.h>

#include <cmath>

#include "covnav/core/error.h"
#include "covnav/navigation/navigation_loop.h"

namespace covnav::navigation {
namespace {

core::AgentTrack standing(int id, double t0, double t1, const Eigen::Vector2d& p) {
  core::AgentTrack a;
  a.id = id;
  for (double t = t0; t <= t1 + 1e-9; t += 0.1) a.append(t, p);
  return a;
}

TEST(NavigationLoop, LearnsWherePeopleAppearAfterItsFirstCycle) {
  const planner::PlanningWorld world({0.0, 0.0}, {10.0, 10.0}, {});
  NavigationLoopOptions o;
  o.planner.iterations = 50;
  o.planner.refine = false;
  NavigationLoop loop(world, static_cast<const prediction::Predictor*>(nullptr), o);
  loop.rememberAppearances({{8.0, 8.0}}, 100.0);  // known before the drive
  planner::RobotState robot;
  robot.x_m = 0.5;
  robot.y_m = 0.5;
  robot.t_s = 1.0;
  const planner::PlanGoal goal{{9.0, 1.0}, 0.3};
  // Present at the first cycle: it began before the loop looked, not an appearance it saw.
  loop.cycle({standing(1, 0.0, 1.0, {2.0, 2.0})}, robot, goal);
  EXPECT_EQ(loop.appearances().appearances(), 1u);
  // A track that began since: an appearance at its first sample.
  robot.t_s = 1.4;
  loop.cycle({standing(1, 0.0, 1.4, {2.0, 2.0}), standing(2, 1.3, 1.4, {5.0, 5.0})}, robot, goal);
  EXPECT_EQ(loop.appearances().appearances(), 2u);
  EXPECT_NEAR(loop.appearances().watchedSpan(), 100.4, 1e-9);
  EXPECT_GT(loop.appearances().rate({5.0, 5.0}, 0.5), 0.0);
  EXPECT_EQ(loop.appearances().rate({2.0, 2.0}, 0.5), 0.0);
  EXPECT_GT(loop.appearances().rate({8.0, 8.0}, 0.5), 0.0);
  // Bad input is an error, not a silent zero.
  EXPECT_THROW(loop.rememberAppearances({}, std::nan("")), Error);
  EXPECT_THROW(loop.rememberAppearances({}, -1.0), Error);
  EXPECT_THROW(loop.rememberAppearances({{std::nan(""), 1.0}}, 1.0), Error);
  EXPECT_EQ(loop.appearances().appearances(), 2u);
  // Seen again: not a second appearance.
  robot.t_s = 1.8;
  loop.cycle({standing(1, 0.0, 1.8, {2.0, 2.0}), standing(2, 1.3, 1.8, {5.0, 5.0})}, robot, goal);
  EXPECT_EQ(loop.appearances().appearances(), 2u);
}

}  // namespace
}  // namespace covnav::navigation
