#include "covnav/collision/risk_costs.h"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "covnav/collision/disc_cases.h"
#include "covnav/collision/disc_probability.h"
#include "covnav/collision/normal_tail.h"

using covnav::core::Gaussian2;
using namespace covnav::collision;

namespace {

/// Autodiff Jacobian of a 1x2 cost against central differences of its residual.
void expectJacobianMatchesNumeric(const ceres::CostFunction& cost, const Eigen::Vector2d& p,
                                  double tol) {
  double x[2] = {p.x(), p.y()};
  const double* params[1] = {x};
  double r, jac[2];
  double* jacs[1] = {jac};
  ASSERT_TRUE(cost.Evaluate(params, &r, jacs));
  for (int i = 0; i < 2; ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    double xp[2] = {x[0], x[1]}, xm[2] = {x[0], x[1]};
    xp[i] += h;
    xm[i] -= h;
    const double* pp[1] = {xp};
    const double* pm[1] = {xm};
    double rp, rm;
    ASSERT_TRUE(cost.Evaluate(pp, &rp, nullptr));
    ASSERT_TRUE(cost.Evaluate(pm, &rm, nullptr));
    const double numeric = (rp - rm) / (2 * h);
    EXPECT_NEAR(jac[i], numeric, tol * std::max(1.0, std::abs(numeric)))
        << "component " << i << " at " << p.transpose();
  }
}

/// 0.05 |x - 0|: a weak pull towards the origin.
struct GoalCost {
  template <typename T>
  bool operator()(const T* const x, T* r) const {
    r[0] = T(0.05) * x[0];
    r[1] = T(0.05) * x[1];
    return true;
  }
};

}  // namespace

TEST(RiskCosts, LogNormalTailIsAccurateAndContinuous) {
  for (double z = -6.0; z < 38.0; z += 0.37) {
    EXPECT_NEAR(logNormalUpperTail(z), std::log(normalUpperTail(z)), 1e-9 * std::max(1.0, z * z))
        << z;
  }
  // The branches meet at z = 12: the difference quotient across it is the slope -1 / M(12).
  const double h = 1e-6;
  EXPECT_NEAR((logNormalUpperTail(12.0 + h) - logNormalUpperTail(12.0 - h)) / (2 * h),
              -1.0 / millsRatio(12.0), 1e-4);
  EXPECT_TRUE(std::isfinite(logNormalUpperTail(1e3)));
}

TEST(RiskCosts, LogHalfPlaneBoundMatchesTheBound) {
  for (const auto& c : covnav::collision::typicalDiscCases(200, 51)) {
    const double bound = halfPlaneBound(c.g, c.p, c.radius);
    if (bound < 1e-300) continue;
    EXPECT_NEAR(logHalfPlaneBound(c.p.x(), c.p.y(), c.g.mean(), c.g.cov(), c.radius),
                std::log(bound), 1e-7);
  }
}

TEST(RiskCosts, MahalanobisBarrierJacobianMatchesNumeric) {
  std::mt19937_64 rng(52);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  const Gaussian2 ped({0.5, -0.2}, covnav::collision::rotatedCovariance(0.8, 0.3, 0.7));
  const std::unique_ptr<ceres::CostFunction> cost(MahalanobisBarrierCost::Create(ped, 0.6));
  for (int k = 0; k < 100; ++k) expectJacobianMatchesNumeric(*cost, {u(rng), u(rng)}, 1e-6);
}

TEST(RiskCosts, LogRiskJacobianMatchesNumeric) {
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  const Gaussian2 ped({0.0, 0.0}, covnav::collision::rotatedCovariance(0.5, 0.2, 1.2));
  const std::unique_ptr<ceres::CostFunction> cost(LogRiskCost::Create(ped, 0.6, 1e-3));
  for (int k = 0; k < 100; ++k) expectJacobianMatchesNumeric(*cost, {u(rng), u(rng)}, 1e-5);
}

TEST(RiskCosts, StaticClearanceJacobianMatchesNumeric) {
  const StaticWorld world({covnav::core::CircleObstacle{{0, 0}, 1.0},
                           covnav::core::BoxObstacle{{3, 0}, {0.5, 1.0}, 0.2}});
  const DistanceField field(world, {-4, -4}, {6, 4}, 0.1);
  const std::unique_ptr<ceres::CostFunction> cost(
      StaticClearanceCost::Create(&field, 0.3, 0.5, {1.0, 8.0}));
  std::mt19937_64 rng(54);
  std::uniform_real_distribution<double> ux(-3.5, 5.5), uy(-3.5, 3.5);
  for (int k = 0; k < 100; ++k) expectJacobianMatchesNumeric(*cost, {ux(rng), uy(rng)}, 1e-5);
}

TEST(RiskCosts, BarrierFallsWithDistanceAndSolvingMeetsTheRiskLimit) {
  const Gaussian2 ped({0.0, 0.0}, 0.09 * Eigen::Matrix2d::Identity());
  MahalanobisBarrierCost barrier(ped, 0.6);
  double near_r, far_r;
  const double near_p[2] = {0.5, 0.0}, far_p[2] = {3.0, 0.0};
  barrier(near_p, &near_r);
  barrier(far_p, &far_r);
  EXPECT_GT(near_r, far_r);
  EXPECT_LT(far_r, 1e-2);
  // A goal at the pedestrian pulls the robot in, the log-risk hinge keeps it out: the optimum
  // sits near the allowed bound of 1e-3.
  double x[2] = {2.0, 0.1};
  ceres::Problem problem;
  problem.AddResidualBlock(LogRiskCost::Create(ped, 0.6, 1e-3, {1.0, 20.0}), nullptr, x);
  problem.AddResidualBlock(new ceres::AutoDiffCostFunction<GoalCost, 2, 2>(new GoalCost), nullptr,
                           x);
  ceres::Solver::Options options;
  options.max_num_iterations = 200;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const double bound = halfPlaneBound(ped, {x[0], x[1]}, 0.6);
  EXPECT_LT(bound, 1e-2) << summary.BriefReport();
  EXPECT_GT(bound, 1e-4) << summary.BriefReport();
}

TEST(RiskCosts, InvalidParametersThrow) {
  const Gaussian2 ped({0.0, 0.0}, Eigen::Matrix2d::Identity());
  EXPECT_THROW(MahalanobisBarrierCost(ped, -1.0), covnav::Error);
  EXPECT_THROW(LogRiskCost(ped, 0.6, 1.5), covnav::Error);
  EXPECT_THROW(StaticClearanceCost(nullptr, 0.3, 0.5), covnav::Error);
  EXPECT_FALSE((HingeOptions{0.0, 1.0}).validate().empty());
}
