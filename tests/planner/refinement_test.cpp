// The refinement's Ceres cost: autodiff Jacobians against numerical differences.
#include <ceres/ceres.h>
#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>

#include "covnav/planner/risk_aware_planner.h"
#include "covnav/scenarios/synthetic_crowd.h"
#include "refinement.h"

namespace covnav::planner {
namespace {

TEST(Refinement, CostJacobiansMatchNumericalDifferences) {
  scenarios::SyntheticCrowdOptions so;
  so.pedestrians = 6;
  so.seed = 4;
  const auto scene = scenarios::makeSyntheticCrowd(so);
  const PlanningWorld world(scene.lo_m, scene.hi_m, {core::CircleObstacle{{4.0, 1.0}, 0.5}});
  PlannerOptions options;
  CrowdRiskOptions ro = options.risk;
  const CrowdRisk crowd(scene.predictions, ro);
  detail::RefineRequest request;
  request.options = &options;
  request.world = &world;
  request.risk = &crowd;
  request.goal = {scene.goal_m, 0.3};
  request.start.v_mps = 0.6;
  for (int k = 0; k < 8; ++k) request.controls.push_back({0.3 - 0.1 * k, 0.2 * (k % 3) - 0.2});
  std::unique_ptr<ceres::CostFunction> cost(detail::makeRefinementCost(request));
  std::vector<double> params;
  for (const auto& u : request.controls) {
    params.push_back(u.u0);
    params.push_back(u.u1);
  }
  std::vector<double*> blocks;
  for (std::size_t k = 0; k < request.controls.size(); ++k) blocks.push_back(&params[2 * k]);
  ceres::NumericDiffOptions numeric;
  numeric.relative_step_size = 1e-7;
  const std::vector<const ceres::Manifold*>* no_manifolds = nullptr;
  ceres::GradientChecker checker(cost.get(), no_manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  checker.Probe(blocks.data(), 1e-5, &results);
  // Mixed tolerance: entries of 1e-12 (far pedestrians' risk terms) are below the numerical
  // differences' own precision, so a relative test alone would flag them.
  ASSERT_EQ(results.jacobians.size(), blocks.size());
  double worst = 0.0;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const auto& user = results.jacobians[b];
    const auto& num = results.numeric_jacobians[b];
    for (int i = 0; i < user.rows(); ++i)
      for (int j = 0; j < user.cols(); ++j)
        worst = std::max(worst, std::abs(user(i, j) - num(i, j)) / (1e-6 + std::abs(num(i, j))));
  }
  EXPECT_LT(worst, 1e-4) << results.error_log;
  EXPECT_GT(cost->num_residuals(), 8 * 2);
}

TEST(Planner, DistinctInstancesPlanConcurrently) {
  scenarios::SyntheticCrowdOptions so;
  so.pedestrians = 8;
  so.seed = 9;
  const auto scene = scenarios::makeSyntheticCrowd(so);
  const PlanningWorld world(scene.lo_m, scene.hi_m, scene.obstacles);
  PlannerOptions o;
  o.iterations = 800;
  PlanResult a, b;
  std::thread ta([&] {
    a = RiskAwarePlanner().plan(RobotState{}, {scene.goal_m, 0.3}, scene.predictions, world, o);
  });
  std::thread tb([&] {
    b = RiskAwarePlanner().plan(RobotState{}, {scene.goal_m, 0.3}, scene.predictions, world, o);
  });
  ta.join();
  tb.join();
  for (const PlanResult* r : {&a, &b}) {
    ASSERT_TRUE(r->safe()) << r->message;
    EXPECT_LE(r->risk_joint, o.delta);
  }
}

}  // namespace
}  // namespace covnav::planner
