#include "covnav/collision/plan_risk.h"

#include <gtest/gtest.h>

#include "covnav/collision/disc_probability.h"
#include "covnav/core/error.h"

using covnav::Error;
using covnav::core::Gaussian2;
using covnav::core::GaussianMixture2;
using covnav::core::PredictedTrajectory;
using namespace covnav::collision;

namespace {

/// A walker along +x at 1 m/s whose standard deviation grows 0.1 m per step.
PredictedTrajectory walker(int id, const Eigen::Vector2d& start, int steps = 12) {
  PredictedTrajectory t;
  t.agent_id = id;
  t.t0_s = 1.0;
  t.dt_s = 0.4;
  for (int k = 0; k < steps; ++k) {
    const double s = 0.1 * (k + 1);
    t.steps.emplace_back(Gaussian2(start + Eigen::Vector2d(0.4 * (k + 1), 0.0),
                                   s * s * Eigen::Matrix2d::Identity()));
  }
  return t;
}

}  // namespace

TEST(InterpolatePrediction, ExactOnTheGridLinearBetween) {
  const auto t = walker(1, {0.0, 0.0});
  const auto at2 = interpolatePrediction(t, t.timeOf(2));
  EXPECT_NEAR((at2.top().mean() - t.steps[2].top().mean()).norm(), 0.0, 1e-12);
  const auto mid = interpolatePrediction(t, 0.5 * (t.timeOf(2) + t.timeOf(3)));
  EXPECT_NEAR(mid.top().mean().x(), 1.4, 1e-12);
  const double var = 0.5 * (0.09 + 0.16);  // covariance is interpolated linearly
  EXPECT_NEAR(mid.top().cov()(0, 0), var, 1e-12);
  EXPECT_NEAR(mid.top().cov()(0, 1), 0.0, 1e-15);
}

TEST(InterpolatePrediction, BeforeTheFirstStepExtrapolatesTheMeanKeepsTheCovariance) {
  const auto t = walker(1, {0.0, 0.0});
  const auto at_t0 = interpolatePrediction(t, t.t0_s);
  EXPECT_NEAR(at_t0.top().mean().x(), 0.0, 1e-12);  // back along steps 0 -> 1
  EXPECT_NEAR(at_t0.top().cov()(0, 0), 0.01, 1e-15);
}

TEST(InterpolatePrediction, OutsideThePredictionThrows) {
  const auto t = walker(7, {0.0, 0.0});
  EXPECT_THROW(interpolatePrediction(t, t.t0_s - 0.1), Error);
  EXPECT_THROW(interpolatePrediction(t, t.timeOf(11) + 0.1), Error);
  EXPECT_THROW(interpolatePrediction(t, NAN), Error);
  PredictedTrajectory empty;
  EXPECT_THROW(interpolatePrediction(empty, 0.0), Error);
}

TEST(InterpolatePrediction, MixturesBlendComponentWise) {
  PredictedTrajectory t;
  t.t0_s = 0.0;
  t.dt_s = 0.4;
  const Eigen::Matrix2d i = 0.04 * Eigen::Matrix2d::Identity();
  t.steps.emplace_back(GaussianMixture2(std::vector<GaussianMixture2::Component>{
      {0.5, Gaussian2({0, 1}, i)}, {0.5, Gaussian2({0, -1}, i)}}));
  t.steps.emplace_back(GaussianMixture2(std::vector<GaussianMixture2::Component>{
      {0.3, Gaussian2({1, 2}, i)}, {0.7, Gaussian2({1, -2}, i)}}));
  const auto m = interpolatePrediction(t, 0.6);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m.components()[0].weight, 0.4, 1e-12);
  EXPECT_NEAR(m.components()[0].gaussian.mean().y(), 1.5, 1e-12);
  EXPECT_NEAR(m.components()[1].gaussian.mean().y(), -1.5, 1e-12);
}

TEST(PlanRisk, StepRiskIsTheSumOverAgentsAndJointTheSumOverSteps) {
  const std::vector<PredictedTrajectory> agents = {walker(1, {0.0, 0.5}), walker(2, {0.0, -0.8})};
  // The robot waits next to the walkers' path.
  const std::vector<TimedPosition> plan = {{1.0, {2.0, 0.0}}, {3.0, {2.0, 0.0}}};
  PlanRiskOptions options;
  options.time_resolution_s = 0.5;
  const auto exact = makeCollisionRisk();
  const PlanRisk r = evaluatePlanRisk(*exact, plan, agents, options);
  ASSERT_EQ(r.t_s.size(), 5u);  // 1.0, 1.5, ..., 3.0
  double joint = 0.0;
  for (std::size_t i = 0; i < r.t_s.size(); ++i) {
    double expected = 0.0;
    for (const auto& a : agents) {
      expected += discProbability(interpolatePrediction(a, r.t_s[i]), {2.0, 0.0}, 0.6);
    }
    EXPECT_NEAR(r.risk_per_step[i], std::min(expected, 1.0), 1e-14);
    joint += r.risk_per_step[i];
    EXPECT_LE(r.risk_per_step[i], r.risk_per_step[r.worst_step]);
  }
  EXPECT_NEAR(r.risk_joint, std::min(joint, 1.0), 1e-14);
  // The walkers reach x = 2 at t = 3 s: the risk peaks at the end.
  EXPECT_EQ(r.worst_step, 4u);
}

TEST(PlanRisk, FinerResolutionChecksMoreInstantsAndBoundsAreConservative) {
  const std::vector<PredictedTrajectory> agents = {walker(1, {0.0, 0.3})};
  const std::vector<TimedPosition> plan = {{1.0, {4.0, -1.0}}, {5.8, {1.0, 0.0}}};
  PlanRiskOptions coarse, fine;
  coarse.time_resolution_s = 0.4;
  fine.time_resolution_s = 0.1;
  CollisionRiskOptions hp_o;
  hp_o.method = "halfplane";
  const auto exact = makeCollisionRisk(), hp = makeCollisionRisk(hp_o);
  const auto rc = evaluatePlanRisk(*exact, plan, agents, coarse);
  const auto rf = evaluatePlanRisk(*exact, plan, agents, fine);
  EXPECT_EQ(rc.t_s.size(), 13u);
  EXPECT_EQ(rf.t_s.size(), 49u);
  EXPECT_GE(rf.risk_joint, rc.risk_joint);
  const auto rb = evaluatePlanRisk(*hp, plan, agents, coarse);
  for (std::size_t i = 0; i < rc.t_s.size(); ++i)
    EXPECT_GE(rb.risk_per_step[i], rc.risk_per_step[i]);
}

TEST(PlanRisk, InvalidPlansAndOptionsThrow) {
  const auto exact = makeCollisionRisk();
  const std::vector<PredictedTrajectory> agents = {walker(1, {0.0, 0.0})};
  EXPECT_THROW(evaluatePlanRisk(*exact, {}, agents), Error);
  EXPECT_THROW(evaluatePlanRisk(*exact, {{2.0, {0, 0}}, {1.5, {0, 0}}}, agents), Error);
  EXPECT_THROW(evaluatePlanRisk(*exact, {{1.0, {NAN, 0}}}, agents), Error);
  EXPECT_THROW(evaluatePlanRisk(*exact, {{1.0, {0, 0}}, {9.0, {0, 0}}}, agents),
               Error);  // past horizon
  PlanRiskOptions bad;
  bad.time_resolution_s = 0.0;
  EXPECT_FALSE(bad.validate().empty());
  EXPECT_THROW(evaluatePlanRisk(*exact, {{1.0, {0, 0}}}, agents, bad), Error);
}
