// A downstream program built against an installed covnav through find_package(covnav), using
// only the installed public API of covnav::prediction, covnav::collision and covnav::planner: the
// recommended predictor from the installed all5 models, one risk-aware plan through a small
// synthetic crowd, re-checked with the collision module, and a Ceres risk functor.
#include <ceres/ceres.h>
#include <covnav/collision/disc_probability.h>
#include <covnav/collision/risk_costs.h>
#include <covnav/planner/planning_world.h>
#include <covnav/planner/risk_aware_planner.h>
#include <covnav/prediction/folders.h>
#include <covnav/prediction/predictor_registry.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

namespace {

int fail(const char* what) {
  std::cerr << "downstream: FAILED: " << what << "\n";
  return 1;
}

/// A pedestrian walking from `from` at `velocity` (m/s), observed at 0.4 s for 8 steps up to t0.
covnav::core::AgentTrack walker(int id, Eigen::Vector2d from, Eigen::Vector2d velocity,
                                double t0_s) {
  covnav::core::AgentTrack t;
  t.id = id;
  for (int k = 7; k >= 0; --k) {
    const double t_s = t0_s - 0.4 * k;
    t.append(t_s, from + velocity * (t_s - (t0_s - 2.8)));
  }
  return t;
}

}  // namespace

int main() {
  using namespace covnav;
  // The deployment door finds the installed models (share/covnav/models) without being told.
  std::cout << "downstream: models folder " << prediction::resolveModelsDir() << "\n";
  const auto predictor = prediction::makePredictor("recommended", "", "all5");
  std::cout << "downstream: predictor " << predictor->name() << " (all5)\n";

  // A 12 m x 8 m room with a pillar; three pedestrians: one crossing the robot's line far ahead,
  // one walking beside it, one standing.
  prediction::Observation obs;
  obs.t0_s = 10.0;
  obs.agents = {walker(1, {9.0, 4.0}, {0.0, -0.8}, obs.t0_s),
                walker(2, {0.5, 2.5}, {0.8, 0.0}, obs.t0_s),
                walker(3, {5.0, -2.5}, {0.0, 0.0}, obs.t0_s)};
  const std::vector<core::PredictedTrajectory> predictions = predictor->predict(obs);
  if (predictions.size() != 3) return fail("expected one prediction per pedestrian");
  for (const auto& p : predictions)
    if (p.steps.size() != 12 || !(p.steps.front().top().cov().trace() > 0))
      return fail("a prediction without 12 steps of positive covariance");

  const planner::PlanningWorld world({0.0, -4.0}, {12.0, 4.0},
                                     {core::CircleObstacle{{8.0, -2.0}, 0.8}});
  planner::PlannerOptions options;
  options.delta = 0.05;
  options.iterations = 600;  // an iteration budget: the same plan on every machine
  options.refine_iterations = 10;
  planner::restartRandomSeed(1);
  planner::RobotState start;
  start.x_m = 1.0;
  start.t_s = obs.t0_s;
  const planner::PlanGoal goal{{11.0, 0.0}, 0.3};
  const planner::PlanResult plan =
      planner::RiskAwarePlanner().plan(start, goal, predictions, world, options);
  const planner::RobotState& end = plan.trajectory.back();
  const double to_goal = (end.position() - goal.position_m).norm();
  std::cout << "downstream: plan " << planner::planStatusName(plan.status) << ", "
            << plan.trajectory.size() << " states over " << end.t_s - start.t_s << " s to ("
            << end.x_m << ", " << end.y_m << "), risk bound " << plan.risk_joint << " (delta "
            << options.delta << "), lower estimate " << plan.risk_estimate << ", " << to_goal
            << " m from the goal at its end, " << plan.timings.total_ms << " ms\n";
  if (!plan.safe()) return fail("no plan within delta");
  if (!(plan.risk_joint <= options.delta)) return fail("the plan's bound exceeds delta");
  if (!(to_goal < (start.position() - goal.position_m).norm() - 0.5))
    return fail("the plan does not move toward the goal");

  // Independent check with covnav::collision: at each prediction step the plan passes, the exact
  // disc probability summed over the pedestrians is below the plan's bound.
  const double radius_m = options.risk.robot_radius_m + options.risk.pedestrian_radius_m;
  double worst = 0.0;
  int checked = 0;
  for (const auto& s : plan.trajectory)
    for (std::size_t k = 0; k < 12; ++k)
      if (std::abs(s.t_s - predictions.front().timeOf(k)) < 1e-6) {
        double p = 0.0;
        for (const auto& pred : predictions)
          p += collision::discProbability(pred.steps[k], s.position(), radius_m);
        worst = std::max(worst, p);
        ++checked;
      }
  std::cout << "downstream: largest exact disc probability at " << checked << " prediction steps "
            << worst << "\n";
  if (checked == 0) return fail("no plan state at a prediction step");
  if (!(worst <= plan.risk_joint + 1e-9)) return fail("the exact probability exceeds the bound");

  // A Ceres risk functor (its header needs Ceres, which covnav::collision carries): the hinge on
  // the log collision bound is positive next to the pedestrian and ~0 far from it.
  const core::Gaussian2 first = predictions.front().steps.front().top();
  std::unique_ptr<ceres::CostFunction> cost(collision::LogRiskCost::Create(first, 0.6, 0.01));
  auto residual = [&](double x, double y) {
    const double p[2] = {x, y};
    const double* params[] = {p};
    double r = 0.0;
    cost->Evaluate(params, &r, nullptr);
    return r;
  };
  const double near = residual(first.mean().x(), first.mean().y() + 0.1);
  const double far = residual(first.mean().x(), first.mean().y() + 10.0);
  std::cout << "downstream: risk residual near " << near << ", far " << far << "\n";
  if (!(near > 0.1 && far < 1e-3)) return fail("the risk functor");
  std::cout << "downstream: ok\n";
  return 0;
}
