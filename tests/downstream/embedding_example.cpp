// The example of docs/embedding.md, built against an installed covnav (find_package(covnav),
// covnav::navigation and covnav::prediction) by tests/downstream/install_test.sh: a robot's
// navigation loop at a fixed rate, tracks in, predictions, a risk-bounded plan, a velocity command
// out, with the latency budget checked every cycle. A simulated tracker (three pedestrians walking
// straight) and a simulated base (the robot model integrated) stand in for the robot's own.
#include <covnav/navigation/navigation_loop.h>
#include <covnav/planner/planning_world.h>
#include <covnav/planner/risk_aware_planner.h>
#include <covnav/prediction/predictor_registry.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace {

using namespace covnav;

/// The simulated tracker: straight walkers, every sample at 0.1 s up to `now`.
struct Walker {
  int id;
  Eigen::Vector2d p0_m, v_mps;
  Eigen::Vector2d at(double t_s) const { return p0_m + v_mps * t_s; }
};
std::vector<core::AgentTrack> tracksUpTo(const std::vector<Walker>& walkers, double now_s) {
  std::vector<core::AgentTrack> out;
  for (const auto& w : walkers) {
    core::AgentTrack t;
    t.id = w.id;
    for (double s = std::max(0.0, now_s - 4.0); s <= now_s + 1e-9; s += 0.1) t.append(s, w.at(s));
    out.push_back(t);
  }
  return out;
}

}  // namespace

int main() {
  const std::vector<Walker> walkers = {
      {1, {9.0, 6.0}, {0.0, -0.8}}, {2, {-2.0, 2.5}, {0.8, 0.0}}, {3, {5.0, -2.5}, {0.0, 0.0}}};
  // ---- docs/embedding.md: once, at start-up ----
  const planner::PlanningWorld world({0.0, -4.0}, {12.0, 4.0},
                                     {core::CircleObstacle{{8.0, -2.0}, 0.8}});
  const auto predictor = prediction::makePredictor("recommended", "", "all5");
  navigation::NavigationLoopOptions options;
  options.planner.delta = 0.05;            // P(any collision over each plan's 4.8 s) <= 0.05
  options.planner.deadline_ms = 60.0;      // the search's share of the cycle,
  options.planner.cpu_time_budget = true;  // on the planning thread's CPU clock
  navigation::NavigationLoop loop(world, predictor.get(), options);
  const planner::PlanGoal goal{{11.0, 0.0}, 0.3};
  const double budget_ms = 150.0;  // what one cycle (prediction + plan) may take

  planner::RobotState robot;  // odometry: x, y, theta, v, t_s = now
  robot.x_m = 1.0;
  robot.t_s = 4.0;
  int cycles = 0, over_budget = 0, unsafe = 0, faults = 0;
  double worst_ms = 0.0, closest_m = 1e9;
  bool arrived = false;
  while (!arrived && cycles < 60) {
    // ---- every cycle (0.4 s) ----
    std::vector<core::AgentTrack> tracks = tracksUpTo(walkers, robot.t_s);
    // A tracker's glitch: the loop drops the sample, names the fault and drives on.
    const bool glitch = cycles == 5 && !tracks.empty();
    if (glitch) tracks.front().p_world.back().x() = std::nan("");
    const navigation::NavigationCycle c = loop.cycle(tracks, robot, goal);
    ++cycles;
    if (!c.status.ok()) ++faults;  // a robot logs c.status.names() and c.status.message
    if (glitch && !c.status.has(navigation::CycleFault::kBadSample)) {
      std::cerr << "embedding: FAILED: a NaN sample was not named (" << c.status.names() << ")\n";
      return 1;
    }
    const double cycle_ms = c.prediction_ms + c.plan.timings.total_ms;
    worst_ms = std::max(worst_ms, cycle_ms);
    if (cycle_ms > budget_ms) ++over_budget;  // a robot would log it, and brake if it persists
    if (!c.plan.safe()) ++unsafe;             // fallback / infeasible: a braking trajectory
    // ---- between cycles: the control rate (10 Hz) ----
    for (int k = 0; k < 4 && !arrived; ++k) {
      const navigation::VelocityCommand cmd = loop.commandAt(c.plan, robot.t_s);  // to the base
      if (cmd.v_mps > options.planner.robot.max_speed_mps + 1e-9) {
        std::cerr << "embedding: FAILED: command above the speed limit\n";
        return 1;
      }
      const planner::RobotControl u = loop.controlAt(c.plan, robot.t_s, robot);
      robot = planner::propagate(options.planner.robot, robot, u, 0.1);  // the simulated base
      for (const auto& w : walkers)
        closest_m = std::min(closest_m, (robot.position() - w.at(robot.t_s)).norm() - 0.6);
      arrived = (robot.position() - goal.position_m).norm() <= goal.tolerance_m;
    }
  }
  std::cout << "embedding: " << (arrived ? "arrived" : "did not arrive") << " after " << cycles
            << " cycles (" << unsafe << " braking), closest clearance " << closest_m
            << " m, worst cycle " << worst_ms << " ms CPU (" << over_budget << " over the "
            << budget_ms << " ms budget), " << faults << " cycle(s) with a fault survived\n";
  if (!arrived) return 1;
  if (closest_m <= 0.0) {
    std::cerr << "embedding: FAILED: the robot touched a pedestrian\n";
    return 1;
  }
  return 0;
}
