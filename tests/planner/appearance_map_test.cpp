// Where people appeared (planner::AppearanceMap) and what the planner makes of it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "covnav/core/error.h"
#include "covnav/planner/appearance_map.h"
#include "covnav/planner/risk_aware_planner.h"

namespace covnav::planner {
namespace {

TEST(AppearanceMap, RateCountsTheAppearancesNearAPointPerWatchedSecond) {
  AppearanceMap map({0.0, 0.0}, {10.0, 10.0}, 0.5);
  EXPECT_TRUE(map.empty());
  EXPECT_EQ(map.rate({5.0, 5.0}, 1.0), 0.0);
  map.add(std::vector<Eigen::Vector2d>(40, Eigen::Vector2d(2.1, 2.1)));  // a door
  map.add({{8.1, 8.1}, {-1.0, 3.0}});  // the second outside the bounds: not counted
  EXPECT_EQ(map.appearances(), 41u);
  EXPECT_TRUE(map.empty());  // no watched span yet
  map.setWatchedSpan(100.0);
  ASSERT_FALSE(map.empty());
  // The door's cell (centre 2.25, 2.25) lies within 1 m of (2, 2): 40 appearances in 100 s,
  // times pi / 4 (the disc's share of the square the table sums).
  EXPECT_NEAR(map.rate({2.0, 2.0}, 1.0), 0.25 * M_PI * 40.0 / 100.0, 1e-12);
  EXPECT_NEAR(map.rate({8.0, 8.0}, 0.4), 0.25 * M_PI * 1.0 / 100.0, 1e-12);
  EXPECT_EQ(map.rate({5.0, 5.0}, 1.0), 0.0);
  // Everything within a radius that covers the map, and the rate falls with the span.
  EXPECT_NEAR(map.rate({5.0, 5.0}, 20.0), 0.25 * M_PI * 41.0 / 100.0, 1e-12);
  map.setWatchedSpan(200.0);
  EXPECT_NEAR(map.rate({2.0, 2.0}, 1.0), 0.25 * M_PI * 40.0 / 200.0, 1e-12);
  EXPECT_THROW(AppearanceMap({0.0, 0.0}, {0.0, 1.0}), Error);
  EXPECT_THROW(AppearanceMap({0.0, 0.0}, {1.0, 1.0}, 0.0), Error);
}

// Against a brute-force count over random points: the table sums exactly the cells whose centres
// lie in the query square.
TEST(AppearanceMap, SummedAreaTableMatchesABruteForceCount) {
  const double cell = 0.5;
  AppearanceMap map({-3.0, -2.0}, {7.0, 4.0}, cell);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-3.0, 7.0), uy(-2.0, 4.0), ur(0.1, 3.0);
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 300; ++k) {
    points.emplace_back(ux(rng), uy(rng));
    map.add({points.back()});  // one by one: the table follows every add
  }
  map.setWatchedSpan(50.0);
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    const double r = ur(rng);
    double count = 0.0;
    for (const auto& a : points) {
      const Eigen::Vector2d centre(-3.0 + cell * (std::floor((a.x() + 3.0) / cell) + 0.5),
                                   -2.0 + cell * (std::floor((a.y() + 2.0) / cell) + 0.5));
      if (std::abs(centre.x() - p.x()) <= r && std::abs(centre.y() - p.y()) <= r) count += 1.0;
    }
    EXPECT_NEAR(map.rate(p, r), 0.25 * M_PI * count / 50.0, 1e-9) << p.transpose() << " " << r;
  }
}

// With a place where many people appeared on the straight way to the goal, the plan keeps away
// from it or slows there: its exposure (expected appearances within reach) is lower than the plan
// made without the map, measured on both plans by the same exposure.
TEST(AppearanceMap, ThePlannerKeepsAwayFromWherePeopleAppear) {
  const PlanningWorld world({-2.0, -5.0}, {12.0, 5.0}, {});
  AppearanceMap map(world.lo(), world.hi(), 0.5);
  map.add(std::vector<Eigen::Vector2d>(200, Eigen::Vector2d(5.0, 0.1)));
  map.setWatchedSpan(100.0);
  PlannerOptions o;
  o.iterations = 800;
  o.refine_iterations = 10;
  o.horizon_s = 4.8;
  RobotState start;
  start.v_mps = 1.0;
  const PlanGoal goal{{10.0, 0.0}, 0.3};
  auto exposure = [&](const PlanResult& r) {
    double e = 0.0;
    for (std::size_t k = 0; k + 1 < r.trajectory.size(); ++k) {
      const RobotState& a = r.trajectory[k];
      const RobotState& b = r.trajectory[k + 1];
      const double v = std::max(a.speed(), b.speed());
      const double reach = 0.6 + 1.3 * 0.4 + 0.5 * v * v / o.robot.max_accel_mps2;
      e += (b.t_s - a.t_s) * map.rate(0.5 * (a.position() + b.position()), reach);
    }
    return e;
  };
  restartRandomSeed(1);
  const PlanResult blind = RiskAwarePlanner().plan(start, goal, {}, world, o);
  o.appearance.weight_s = 10.0;
  restartRandomSeed(1);
  const PlanResult aware = RiskAwarePlanner().plan(start, goal, {}, world, o, nullptr, &map);
  ASSERT_TRUE(blind.safe()) << blind.message;
  ASSERT_TRUE(aware.safe()) << aware.message;
  EXPECT_GT(exposure(blind), 1.0);  // straight through, at speed
  EXPECT_LT(exposure(aware), 0.5 * exposure(blind)) << exposure(aware) << " " << exposure(blind);
  // It still heads for the goal (round the place, or slowly past it).
  EXPECT_GT(aware.trajectory.back().x_m, 2.0) << aware.trajectory.back().y_m;
  // The map is a cost, not part of the promise.
  EXPECT_EQ(aware.risk_joint, 0.0);
  o.appearance.weight_s = -1.0;
  EXPECT_NE(o.validate().find("appearance weight"), std::string::npos);
}

}  // namespace
}  // namespace covnav::planner
