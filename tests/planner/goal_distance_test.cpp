// The planner's cost-to-go around the static map (GoalDistance) against shortest paths
// computed independently.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "covnav/planner/goal_distance.h"
#include "covnav/planner/planning_world.h"

namespace covnav::planner {
namespace {

TEST(GoalDistance, IsTheStraightLineInOpenSpace) {
  const PlanningWorld world({-5.0, -5.0}, {5.0, 5.0}, {});
  const Eigen::Vector2d goal(3.0, 1.0);
  const GoalDistance d(world, goal, 0.35);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector2d p(u(rng), u(rng));
    const double straight = (p - goal).norm();
    EXPECT_GE(d.metres(p), straight - 1e-12);
    // The 16-move grid is at most 2.7 % longer than the straight line, plus a cell's diagonal.
    EXPECT_LE(d.metres(p), 1.027 * straight + 0.15) << p.transpose();
    EXPECT_TRUE(d.reachable(p));
  }
}

// A wall from the map edge at y = -5 to y = 3 at x = 0 between p and the goal: the shortest clear
// path goes round the wall's end at (0, 3) with the clearance: |p - c| + |c - goal| with c the
// corner inflated by the clearance (an upper bound within a few cm of the exact tangent path).
TEST(GoalDistance, GoesRoundAWall) {
  const PlanningWorld world({-5.0, -5.0}, {5.0, 5.0},
                            {core::BoxObstacle{{0.0, -1.0}, {0.1, 4.0}, 0.0}});
  const Eigen::Vector2d goal(3.0, -2.0), p(-3.0, -2.0);
  const GoalDistance d(world, goal, 0.35);
  const Eigen::Vector2d corner(0.0, 3.0 + 0.45);
  const double around = (p - corner).norm() + (corner - goal).norm();
  EXPECT_GT(d.metres(p), (p - goal).norm() + 4.0);  // far longer than the straight line
  EXPECT_NEAR(d.metres(p), around, 0.03 * around);
  // The path heads up the wall's side, in clear sight of p.
  const Eigen::Vector2d ahead = d.lookahead(p, 2.0);
  EXPECT_GT(ahead.y(), p.y() + 0.5);
  EXPECT_LT(ahead.x(), -0.3);
  EXPECT_LE((ahead - p).norm(), 2.0 + 1e-9);
  // Near the goal, the goal itself.
  EXPECT_EQ(d.lookahead({2.5, -2.0}, 2.0), goal);
  // One metre of motion changes the cost-to-go by at most about a metre (what keeps the
  // objective's motion costs non-negative).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-4.5, 4.5), a(-M_PI, M_PI);
  for (int k = 0; k < 300; ++k) {
    const Eigen::Vector2d q(u(rng), u(rng));
    const double th = a(rng);
    const Eigen::Vector2d r = q + 0.2 * Eigen::Vector2d(std::cos(th), std::sin(th));
    if (!d.reachable(q) || !d.reachable(r) || world.field().value(q) < 0.45 ||
        world.field().value(r) < 0.45)
      continue;
    EXPECT_LE(std::abs(d.metres(q) - d.metres(r)), 0.2 + 0.1) << q.transpose();
  }
}

TEST(GoalDistance, AnEnclosedGoalFallsBackToTheStraightLine) {
  // A closed box around the goal: nothing outside reaches it.
  const PlanningWorld world({-5.0, -5.0}, {5.0, 5.0},
                            {core::BoxObstacle{{2.0, 0.0}, {0.1, 1.5}, 0.0},
                             core::BoxObstacle{{4.0, 0.0}, {0.1, 1.5}, 0.0},
                             core::BoxObstacle{{3.0, 1.4}, {1.1, 0.1}, 0.0},
                             core::BoxObstacle{{3.0, -1.4}, {1.1, 0.1}, 0.0}});
  const Eigen::Vector2d goal(3.0, 0.0);
  const GoalDistance d(world, goal, 0.35);
  const Eigen::Vector2d p(-3.0, 0.0);
  EXPECT_FALSE(d.reachable(p));
  EXPECT_DOUBLE_EQ(d.metres(p), (p - goal).norm());
  EXPECT_TRUE(d.builtFor(world, goal, 0.35));
  EXPECT_FALSE(d.builtFor(world, goal + Eigen::Vector2d(0.1, 0.0), 0.35));
}

}  // namespace
}  // namespace covnav::planner
