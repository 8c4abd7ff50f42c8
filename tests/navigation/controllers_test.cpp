// The controllers people run instead of the planner (docs/controllers.md): each one's defining
// behaviour on a synthetic scene, the tracking law, and the registry's checks.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "controllers/controller_spec.h"
#include "covnav/core/error.h"
#include "covnav/navigation/controller.h"
#include "covnav/navigation/navigation_loop.h"

namespace covnav::navigation {
namespace {

core::AgentTrack walking(int id, double t1, const Eigen::Vector2d& p1, const Eigen::Vector2d& v) {
  core::AgentTrack a;
  a.id = id;
  for (double t = t1 - 2.8; t <= t1 + 1e-9; t += 0.4) a.append(t, p1 + v * (t - t1));
  return a;
}

/// Drives a loop for `seconds`, one period of each cycle's output at a time, against
/// pedestrians that walk at constant velocity from where they are at t = 0; returns the closest
/// centre distance to any of them and leaves the robot's last state in *robot.
double drive(NavigationLoop& loop, planner::RobotState* robot, const planner::PlanGoal& goal,
             const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& people,
             double seconds) {
  double closest = 1e9;
  for (double t = 0.0; t < seconds - 1e-9; t += 0.4) {
    robot->t_s = t;
    std::vector<core::AgentTrack> tracks;
    for (std::size_t i = 0; i < people.size(); ++i)
      tracks.push_back(walking(static_cast<int>(i) + 1, t, people[i].first + people[i].second * t,
                               people[i].second));
    const NavigationCycle c = loop.cycle(tracks, *robot, goal);
    EXPECT_EQ(c.plan.status, planner::PlanStatus::kSolved) << c.plan.message;
    const std::size_t k = std::min<std::size_t>(2, c.plan.trajectory.size() - 1);
    for (std::size_t j = 0; j <= k; ++j)
      for (const auto& [p, v] : people)
        closest = std::min(
            closest, (c.plan.trajectory[j].position() - (p + v * c.plan.trajectory[j].t_s)).norm());
    *robot = c.plan.trajectory[k];
    if ((robot->position() - goal.position_m).norm() <= goal.tolerance_m) break;
  }
  return closest;
}

NavigationLoopOptions withController(const std::string& name) {
  NavigationLoopOptions o;
  o.controller.name = name;
  return o;
}

TEST(Controllers, EachDrivesToTheGoalInAnEmptyWorld) {
  const planner::PlanningWorld world({0.0, 0.0}, {12.0, 8.0}, {});
  for (const auto& info : controllerInfos()) {
    if (info.name == "planner") continue;
    NavigationLoop loop(world, static_cast<const prediction::Predictor*>(nullptr),
                        withController(info.name));
    planner::RobotState robot;
    robot.x_m = 1.0;
    robot.y_m = 1.0;
    robot.theta_rad = M_PI / 2;  // facing away from the goal's side: it has to turn
    const planner::PlanGoal goal{{10.0, 6.0}, 0.3};
    drive(loop, &robot, goal, {}, 25.0);
    EXPECT_LE((robot.position() - goal.position_m).norm(), 0.3) << info.name;
  }
}

TEST(Controllers, TheTrackingLawTurnsTowardTheCommandWithinTheLimits) {
  planner::PlannerOptions o;
  planner::RobotState s;                                             // at rest, facing +x
  const planner::PlanResult r = trackVelocity(o, s, {0.0, 1.0}, 3);  // a command to the left
  ASSERT_EQ(r.controls.size(), 3u);
  EXPECT_DOUBLE_EQ(r.controls[0].u1, o.robot.max_yaw_rate_rps);  // 90 degrees: the limit
  EXPECT_NEAR(r.controls[0].u0, 0.0, 1e-12);  // no speed while the error is 90 degrees
  for (const auto& u : r.controls) {
    EXPECT_LE(std::abs(u.u0), o.robot.max_accel_mps2 + 1e-12);
    EXPECT_LE(std::abs(u.u1), o.robot.max_yaw_rate_rps + 1e-12);
  }
  EXPECT_GT(r.trajectory.back().theta_rad, 0.8);
  EXPECT_GT(r.trajectory.back().v_mps, 0.0);  // speeds up once the heading error is below 90
  // Aligned: straight on, speeding up at the acceleration limit.
  const planner::PlanResult ahead = trackVelocity(o, s, {1.2, 0.0}, 2);
  EXPECT_DOUBLE_EQ(ahead.controls[0].u1, 0.0);
  EXPECT_DOUBLE_EQ(ahead.controls[0].u0, o.robot.max_accel_mps2);
  EXPECT_EQ(ahead.trajectory.size(), 3u);
  EXPECT_TRUE(ahead.risk_per_step.empty());  // no promise
}

TEST(Controllers, TheMpcPicksTheRolloutOfLeastCost) {
  const planner::PlanningWorld world({0.0, 0.0}, {12.0, 8.0}, {});
  const planner::GoalDistance way(world, {10.0, 4.0}, 0.35);
  auto mpc = makeController({"mpc", {}}, planner::PlannerOptions());
  planner::RobotState robot;
  robot.x_m = 2.0;
  robot.y_m = 4.0;
  robot.v_mps = robot.vx_mps = 1.0;
  const planner::PlanGoal goal{{10.0, 4.0}, 0.3};
  for (const bool blocked : {false, true}) {
    prediction::Observation obs;
    obs.t0_s = 0.0;
    if (blocked) obs.agents.push_back(walking(1, 0.0, {3.6, 4.0}, {0.0, 0.0}));  // on the line
    const std::vector<core::PredictedTrajectory> none;
    const ControllerInput in{robot, goal, obs, none, world, way, 0.4};
    const planner::PlanResult out = mpc->act(in);
    const auto costs = detail::lastMpcCosts(*mpc);
    ASSERT_EQ(costs.size(), 45u);
    std::size_t best = 0;
    for (std::size_t i = 1; i < costs.size(); ++i)
      if (costs[i].cost < costs[best].cost) best = i;
    EXPECT_DOUBLE_EQ(out.cost_after, costs[best].cost);
    EXPECT_DOUBLE_EQ(out.controls.front().u1, costs[best].yaw_rate_rps);
    EXPECT_EQ(out.controls.size(), 2u);  // one period of it
    if (!blocked) {
      // Open space: straight on at full speed.
      EXPECT_DOUBLE_EQ(costs[best].yaw_rate_rps, 0.0);
      EXPECT_DOUBLE_EQ(costs[best].speed_mps, 1.2);
    } else {
      // The straight rollouts meet the pedestrian: the cheapest turns away or stops.
      EXPECT_TRUE(costs[best].yaw_rate_rps != 0.0 || costs[best].speed_mps < 0.5)
          << costs[best].speed_mps << " " << costs[best].yaw_rate_rps;
    }
  }
}

/// The free length of the arc (v, w) from s over 1.6 s before it meets a disc of radius r around
/// any point, stepped at 1 ms (an independent check of the controller's own 50 ms steps).
double freeArc(const planner::RobotState& s, double v, double w,
               const std::vector<Eigen::Vector2d>& people, double r) {
  double x = s.x_m, y = s.y_m, th = s.theta_rad;
  for (int k = 1; k <= 1600; ++k) {
    th += w * 1e-3;
    x += v * 1e-3 * std::cos(th);
    y += v * 1e-3 * std::sin(th);
    for (const auto& p : people)
      if ((Eigen::Vector2d(x, y) - p).norm() < r) return v * 1e-3 * (k - 1);
  }
  return 1e9;
}

TEST(Controllers, TheDynamicWindowNeverPicksAnInadmissibleVelocity) {
  const planner::PlanningWorld world({-20.0, -20.0}, {20.0, 20.0}, {});
  const planner::GoalDistance way(world, {8.0, 0.0}, 0.35);
  auto dwa = makeController({"dwa", {}}, planner::PlannerOptions());
  const planner::RobotOptions limits;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int braking_choices = 0;
  for (int scene = 0; scene < 300; ++scene) {
    planner::RobotState robot;
    robot.v_mps = 1.2 * u(rng);
    robot.theta_rad = 0.6 * (u(rng) - 0.5);
    robot.vx_mps = robot.v_mps * std::cos(robot.theta_rad);
    robot.vy_mps = robot.v_mps * std::sin(robot.theta_rad);
    prediction::Observation obs;
    std::vector<Eigen::Vector2d> people;
    for (int i = 0; i < 1 + static_cast<int>(6 * u(rng)); ++i) {
      const Eigen::Vector2d p(0.7 + 4.0 * u(rng), 3.0 * (u(rng) - 0.5));
      if (p.norm() < 0.75) continue;  // not already in contact
      people.push_back(p);
      obs.agents.push_back(walking(i + 1, 0.0, p, {0.0, 0.0}));
    }
    const std::vector<core::PredictedTrajectory> none;
    const planner::PlanGoal goal{{8.0, 0.0}, 0.3};
    const ControllerInput in{robot, goal, obs, none, world, way, 0.4};
    dwa->act(in);
    const detail::DwaChoice c = detail::lastDwaChoice(*dwa);
    // Within the window: reachable within one period.
    EXPECT_LE(std::abs(c.speed_mps - robot.v_mps), limits.max_accel_mps2 * 0.4 + 1e-9);
    EXPECT_LE(std::abs(c.yaw_rate_rps), limits.max_yaw_rate_rps + 1e-12);
    if (!c.admissible) {
      ++braking_choices;
      continue;
    }
    // Admissible: it can stop before the inflated discs (0.3 + 0.3 + 0.1 m) on its arc; the
    // controller steps at 50 ms, so allow one step's travel.
    const double free_m = freeArc(robot, c.speed_mps, c.yaw_rate_rps, people, 0.7);
    EXPECT_LE(c.speed_mps, std::sqrt(2.0 * limits.max_accel_mps2 * (free_m + 0.05 * 1.2)) + 1e-9)
        << "scene " << scene;
  }
  EXPECT_LT(braking_choices, 150);  // most scenes leave an admissible velocity
}

TEST(Controllers, TheSocialForceRobotStopsShortOfAStandingPedestrianOnItsLine) {
  const planner::PlanningWorld world({0.0, 0.0}, {12.0, 8.0}, {});
  NavigationLoop loop(world, static_cast<const prediction::Predictor*>(nullptr),
                      withController("social_force"));
  planner::RobotState robot;
  robot.x_m = 1.0;
  robot.y_m = 4.0;
  const planner::PlanGoal goal{{10.0, 4.0}, 0.3};
  const Eigen::Vector2d person(5.0, 4.0);  // standing exactly on the line to the goal
  const double closest = drive(loop, &robot, goal, {{person, {0.0, 0.0}}}, 15.0);
  EXPECT_GT(closest, 0.6);  // never in contact (0.3 + 0.3 m)
  EXPECT_LT(robot.x_m, person.x());
  EXPECT_LT(robot.speed(), 0.05);  // it has stopped in front of the pedestrian
  EXPECT_LT(person.x() - robot.x_m, 1.5);
}

TEST(Controllers, TheRegistryRejectsUnknownNamesAndParameters) {
  EXPECT_EQ(validateController({"planner", {}}), "");
  EXPECT_NE(validateController({"planner", {{"x", 1.0}}}), "");
  EXPECT_NE(validateController({"pid", {}}).find("known: planner, orca"), std::string::npos);
  EXPECT_NE(validateController({"orca", {{"tau", 1.0}}}).find("time_horizon_s"), std::string::npos);
  EXPECT_NE(validateController({"orca", {{"time_horizon_s", -1.0}}}).find("must be in"),
            std::string::npos);
  EXPECT_EQ(validateController({"orca", {{"time_horizon_s", 4.0}}}), "");
  EXPECT_THROW(makeController({"planner", {}}, planner::PlannerOptions()), Error);
  EXPECT_THROW(makeController({"mpc", {{"speeds", 0.0}}}, planner::PlannerOptions()), Error);
  NavigationLoopOptions o = withController("orca");
  o.risk_budget = 0.05;
  EXPECT_NE(o.validate().find("needs the planner"), std::string::npos);
  EXPECT_EQ(controllerInfos().front().name, "planner");
  EXPECT_EQ(controllerInfos().size(), 5u);
}

}  // namespace
}  // namespace covnav::navigation
