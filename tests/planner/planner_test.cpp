// Tests of covnav::planner: dynamics, continuous-time risk, chance-constrained planning,
// refinement, fallback and determinism.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cmath>
#include <iostream>
#include <random>

#include "covnav/collision/disc_probability.h"
#include "covnav/collision/plan_risk.h"
#include "covnav/core/error.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/planner/robot_model.h"
#ifndef COVNAV_TEST_WITHOUT_SCENARIOS  // the sanitizer build has no covnav::scenarios
#include "covnav/scenarios/synthetic_crowd.h"
#endif

namespace covnav::planner {
namespace {

core::PredictedTrajectory constantVelocity(int id, const Eigen::Vector2d& p0,
                                           const Eigen::Vector2d& v, double sigma, double t0 = 0.0,
                                           int steps = 12) {
  core::PredictedTrajectory p;
  p.agent_id = id;
  p.t0_s = t0;
  p.dt_s = 0.4;
  for (int k = 1; k <= steps; ++k) {
    const double s = sigma * (1.0 + 0.2 * k);
    p.steps.emplace_back(core::Gaussian2(p0 + 0.4 * k * v, s * s * Eigen::Matrix2d::Identity()));
  }
  return p;
}

PlannerOptions budgetOptions(std::size_t iterations = 4000) {
  PlannerOptions o;
  o.iterations = iterations;
  o.delta = 0.05;
  return o;
}

TEST(RobotModel, UnicycleMatchesClosedFormForConstantControls) {
  RobotOptions robot;
  robot.max_speed_mps = 10.0;
  RobotState s;
  s.v_mps = 0.5;
  s.theta_rad = 0.3;
  const double a = 0.2, w = 0.7, T = 2.0;
  const RobotState r = propagate(robot, s, {a, w}, T, 0.01);
  // Closed form by fine quadrature of v(t) (cos, sin)(theta0 + w t), v = v0 + a t.
  double x = 0.0, y = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * T / n;
    x += (0.5 + a * t) * std::cos(0.3 + w * t) * T / n;
    y += (0.5 + a * t) * std::sin(0.3 + w * t) * T / n;
  }
  EXPECT_NEAR(r.x_m, x, 1e-7);
  EXPECT_NEAR(r.y_m, y, 1e-7);
  EXPECT_NEAR(r.v_mps, 0.5 + a * T, 1e-12);
  EXPECT_NEAR(r.theta_rad, std::remainder(0.3 + w * T, 2 * M_PI), 1e-12);
  EXPECT_NEAR(r.t_s, T, 1e-12);
}

TEST(RobotModel, SpeedSaturatesAndControlsClamp) {
  RobotOptions robot;
  RobotState s;
  const RobotState r = propagate(robot, s, {5.0, 0.0}, 3.0);  // clamped to 1 m/s^2
  EXPECT_NEAR(r.v_mps, robot.max_speed_mps, 1e-12);
  // Full acceleration to 1.2 m/s takes 1.2 s (0.72 m), then 1.8 s at 1.2 m/s.
  EXPECT_NEAR(r.x_m, 0.72 + 1.8 * 1.2, 1e-3);
  RobotOptions di = robot;
  di.kind = RobotKind::kDoubleIntegrator;
  const RobotState q = propagate(di, s, {1.0, 1.0}, 5.0);
  EXPECT_LE(q.speed(), di.max_speed_mps + 1e-12);
}

TEST(CrowdRisk, InterpolationMatchesCollisionModule) {
  const auto p = constantVelocity(3, {1.0, 2.0}, {0.5, -0.2}, 0.3, 1.0);
  CrowdRiskOptions o;
  const CrowdRisk crowd({p}, o);
  for (double t : {1.0, 1.1, 1.4, 1.5, 2.33, 5.8}) {
    const auto a = crowd.distributionAt(0, t);
    const auto b = collision::interpolatePrediction(p, t);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_NEAR((a.mean() - b.mean()).norm(), 0.0, 1e-12) << t;
    EXPECT_NEAR((a.top().cov() - b.top().cov()).norm(), 0.0, 1e-12) << t;
  }
  EXPECT_DOUBLE_EQ(crowd.horizonEnd(), 1.0 + 12 * 0.4);
}

TEST(CrowdRisk, InstantRiskIsExactDiscProbabilitySum) {
  const auto p1 = constantVelocity(1, {0.0, 0.0}, {1.0, 0.0}, 0.4);
  const auto p2 = constantVelocity(2, {1.0, 1.0}, {0.0, -1.0}, 0.3);
  CrowdRiskOptions o;
  o.screen_probability = 0.0;  // exact everywhere
  const CrowdRisk crowd({p1, p2}, o);
  const Eigen::Vector2d q(1.6, 0.9);
  const double expect =
      collision::discProbability(collision::interpolatePrediction(p1, 0.8), q, 0.6) +
      collision::discProbability(collision::interpolatePrediction(p2, 0.8), q, 0.6);
  EXPECT_NEAR(crowd.instantRisk(0.8, q), expect, 1e-12);
  // Screening by the half-plane bound only ever raises the value.
  CrowdRiskOptions screened;
  screened.screen_probability = 1e-4;
  const CrowdRisk crowd2({p1, p2}, screened);
  for (double x = -3.0; x <= 5.0; x += 0.25) {
    EXPECT_GE(crowd2.instantRisk(0.8, {x, 2.0}) + 1e-15, crowd.instantRisk(0.8, {x, 2.0}));
  }
}

TEST(CrowdRisk, ParsesMarginModel) {
  CrowdRiskOptions o;
  o.parseModel("margin:0.4");
  EXPECT_EQ(o.kind, RiskModelKind::kMargin);
  EXPECT_DOUBLE_EQ(o.margin_m, 0.4);
  EXPECT_EQ(o.modelName(), "margin:0.4");
  EXPECT_THROW(o.parseModel("margin:"), Error);
  EXPECT_THROW(o.parseModel("margin:-1"), Error);
  EXPECT_THROW(o.parseModel("margin:1x"), Error);
  EXPECT_THROW(o.parseModel("gauss"), Error);
  o.parseModel("chance");
  EXPECT_EQ(o.kind, RiskModelKind::kChance);
}

TEST(CrowdRisk, ParsesSetModel) {
  CrowdRiskOptions o;
  o.parseModel("set:0.02");
  EXPECT_EQ(o.kind, RiskModelKind::kSet);
  EXPECT_DOUBLE_EQ(o.set_alpha, 0.02);
  EXPECT_EQ(o.modelName(), "set:0.02");
  EXPECT_TRUE(o.validate().empty());
  for (const char* bad : {"set:", "set:0", "set:1", "set:-0.1", "set:0.1x", "set:nan"})
    EXPECT_THROW(o.parseModel(bad), Error) << bad;
  o.parseTemporal("shared-draw");  // the set model adds up instants by Boole only
  EXPECT_NE(o.validate().find("'any' only"), std::string::npos);
}

// The set model's test "does the robot disc meet the ellipse {d^2 <= -2 ln alpha}" against a
// dense sampling of the ellipse and its inside, for random shapes, orientations and points; and
// its bound: alpha per agent and grid instant.
TEST(CrowdRisk, SetModelAvoidsTheEllipseExactlyAndBoundsByAlphaPerInstant) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double alpha = 0.01, c = std::sqrt(-2.0 * std::log(alpha));
  int met = 0, missed = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double s1 = 0.05 + 0.6 * u(rng), s2 = 0.05 + 0.6 * u(rng), th = M_PI * u(rng);
    Eigen::Matrix2d rot;
    rot << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
    const Eigen::Matrix2d cov =
        rot * Eigen::Vector2d(s1 * s1, s2 * s2).asDiagonal() * rot.transpose();
    core::PredictedTrajectory p;
    p.agent_id = 1;
    p.t0_s = 0.0;
    p.dt_s = 0.4;
    for (int k = 1; k <= 12; ++k) p.steps.emplace_back(core::Gaussian2({1.0, -0.5}, cov));
    CrowdRiskOptions o;
    o.parseModel("set:0.01");
    o.robot_radius_m = 0.3;
    o.pedestrian_radius_m = 0.2;
    const CrowdRisk crowd({p}, o);
    const Eigen::Vector2d q(1.0 + 6.0 * (u(rng) - 0.5), -0.5 + 6.0 * (u(rng) - 0.5));
    // Distance from q to the filled ellipse by sampling its boundary (the inside is nearer only
    // when q is inside).
    const Eigen::Vector2d local = rot.transpose() * (q - Eigen::Vector2d(1.0, -0.5));
    const double a = c * s1, b = c * s2;
    double dist = std::numeric_limits<double>::infinity();
    if ((local.x() / a) * (local.x() / a) + (local.y() / b) * (local.y() / b) <= 1.0) dist = 0.0;
    for (int i = 0; i < 8000 && dist > 0.0; ++i) {
      const double phi = 2.0 * M_PI * i / 8000.0;
      dist = std::min(dist, (local - Eigen::Vector2d(a * std::cos(phi), b * std::sin(phi))).norm());
    }
    if (std::abs(dist - 0.5) < 2e-3) continue;  // too close to call by sampling
    const double r = crowd.instantRisk(2.0, q);
    EXPECT_EQ(r, dist <= 0.5 ? 1.0 : 0.0) << "trial " << trial << " dist " << dist;
    (dist <= 0.5 ? met : missed) += 1;
    // The interval bound uses the nearest grid instant (2.0) with the reach to the far end.
    if (dist > 0.5 + 2.0 * 0.25 + 1e-3) EXPECT_EQ(crowd.intervalRisk(1.9, 2.15, q, 0.0), 0.0);
    if (dist <= 0.5) EXPECT_EQ(crowd.intervalRisk(1.9, 2.15, q, 0.0), 1.0);
  }
  EXPECT_GT(met, 50);
  EXPECT_GT(missed, 50);
  // Two agents, checked over [0.3, 1.3]: grid instants 0.4, 0.8, 1.2 nearest -> 3 each.
  CrowdRiskOptions o;
  o.parseModel("set:0.01");
  const CrowdRisk two(
      {constantVelocity(1, {0, 0}, {1, 0}, 0.2), constantVelocity(2, {3, 0}, {-1, 0}, 0.2)}, o);
  EXPECT_NEAR(two.setBound(0.3, 1.3), 0.01 * 2 * 3, 1e-15);
  EXPECT_NEAR(two.setBound(0.0, 0.1), 0.01 * 2 * 1, 1e-15);  // the first instant, 0.4
  CrowdRiskOptions chance;
  EXPECT_EQ(CrowdRisk({constantVelocity(1, {0, 0}, {1, 0}, 0.2)}, chance).setBound(0.0, 4.8), 0.0);
}

// A fast pedestrian (1.9 m/s) crosses the robot's position between two checked instants: the
// instants alone see almost no risk, the continuous-time interval bound sees the collision.
TEST(CrowdRisk, IntervalBoundCatchesCollisionBetweenInstants) {
  // Pedestrian at (0, -0.95) at t = 0.4 moving +y at 1.9 m/s: at (0, 0) at t = 0.9, at
  // (0, +0.95) at t = 1.4. The robot stands at (0, 0). Checked instants 0.4 and 1.4 only.
  core::PredictedTrajectory p;
  p.agent_id = 1;
  p.t0_s = 0.0;
  p.dt_s = 0.4;
  for (int k = 1; k <= 12; ++k) {
    const double t = 0.4 * k;
    p.steps.emplace_back(
        core::Gaussian2({0.0, -0.95 + 1.9 * (t - 0.4)}, 0.01 * 0.01 * Eigen::Matrix2d::Identity()));
  }
  CrowdRiskOptions o;
  o.robot_radius_m = 0.3;
  o.pedestrian_radius_m = 0.2;
  const CrowdRisk crowd({p}, o);
  const Eigen::Vector2d robot(0.0, 0.0);
  // Pedestrian positions at both instants are 0.95 m away, outside R = 0.5.
  EXPECT_LT(crowd.instantRisk(0.4, robot), 1e-12);
  EXPECT_LT(crowd.instantRisk(1.4, robot), 1e-12);
  // The interval [0.4, 1.4]: a certain collision at t = 0.9 is covered.
  EXPECT_GT(crowd.intervalRisk(0.4, 1.4, robot, 0.0), 0.999);
}

#ifndef COVNAV_TEST_WITHOUT_SCENARIOS  // synthetic crowds: covnav::scenarios
// The shared-draw chain against Boole and Monte Carlo (scenarios::sampleCrowd, one shared draw
// per agent, continuous closest approach): a robot waiting 0.9 m beside a standing pedestrian
// and a robot driving past a walker.
TEST(CrowdRisk, AScaleMixtureAgentCostsTheWeightedSumOfItsMembersChains) {
  // A Gaussian scale mixture (what covnet_gsm predicts: one mean, covariance multipliers, weights
  // per step) is summed over its members in one quadrature per interval: its chain bound along a
  // robot path against the weighted sum of each member's own chain (each member a one-component
  // agent), for a robot that waits beside the agent and one that passes it.
  const double multipliers[] = {0.25, 1.0, 4.0, 16.0};
  const double weights[] = {0.3, 0.45, 0.2, 0.05};
  const core::PredictedTrajectory base = constantVelocity(1, {2.4, 1.6}, {0.0, -0.4}, 0.12);
  core::PredictedTrajectory mixture = base;
  std::vector<core::PredictedTrajectory> members(4, base);
  for (std::size_t k = 0; k < base.steps.size(); ++k) {
    const core::Gaussian2 g = base.steps[k].components().front().gaussian;
    std::vector<core::GaussianMixture2::Component> comps;
    for (int j = 0; j < 4; ++j) {
      // Weights that change with the step, as the calibration's per-step weights do.
      const double w = weights[j] * (1.0 + 0.1 * static_cast<double>(k) * (j == 3 ? 1.0 : 0.0));
      comps.push_back({w, core::Gaussian2(g.mean(), multipliers[j] * g.cov())});
      members[j].steps[k] =
          core::GaussianMixture2(core::Gaussian2(g.mean(), multipliers[j] * g.cov()));
    }
    double sum = 0.0;
    for (const auto& c : comps) sum += c.weight;
    for (auto& c : comps) c.weight /= sum;
    mixture.steps[k] = core::GaussianMixture2(std::move(comps));
  }
  for (const bool passing : {false, true}) {
    const Eigen::Vector2d from(0.0, 0.0), to = passing ? Eigen::Vector2d(4.8, 0.0) : from;
    auto chain = [&](const core::PredictedTrajectory& agent, std::vector<double>* per_step) {
      CrowdRiskOptions o;
      o.temporal = TemporalModel::kSharedDraw;
      const CrowdRisk crowd({agent}, o);
      RiskEvent last;
      double total = 0.0;
      for (int i = 0; i < 24; ++i) {
        const double t1 = 0.2 * i, t2 = t1 + 0.2;
        const double r = crowd.intervalRisk(
            chordInterval(t1, t2, from + (to - from) * (t1 / 4.8), from + (to - from) * (t2 / 4.8)),
            last, &last);
        if (per_step) per_step->push_back(r);
        total += r;
      }
      return total;
    };
    std::vector<double> mixed;
    const double whole = chain(mixture, &mixed);
    double separate = 0.0;
    std::vector<double> by_step(24, 0.0);
    for (int j = 0; j < 4; ++j) {
      std::vector<double> one;
      chain(members[j], &one);
      for (int i = 0; i < 24; ++i) {
        // The member's weight at the interval's midpoint step (weights are linear in time).
        const double tm = 0.2 * i + 0.1;
        const core::GaussianMixture2 at = collision::interpolatePrediction(mixture, tm);
        by_step[i] += at.components()[j].weight * one[i];
      }
    }
    for (int i = 0; i < 24; ++i) {
      separate += by_step[i];
      // Each side is computed to 1 % of itself (planner/src/crowd_risk.cpp) and carries its own
      // quadrature's error estimate.
      EXPECT_NEAR(mixed[i], by_step[i], 1e-2 * by_step[i] + 1e-12)
          << (passing ? "passing " : "waiting ") << i;
    }
    std::cout << "[chain] scale mixture, robot " << (passing ? "passing" : "waiting") << ": "
              << whole << " in one quadrature per interval, " << separate
              << " as the weighted sum of its members' chains\n";
    EXPECT_NEAR(whole, separate, 1e-2 * separate);
    EXPECT_GT(whole, 1e-4);
  }
}

TEST(CrowdRisk, SharedDrawChainHoldsUnderItsModelAndIsTighterThanBoole) {
  struct Case {
    const char* name;
    core::PredictedTrajectory ped;
    Eigen::Vector2d robot_from, robot_to;
  };
  std::vector<Case> cases = {
      {"waiting", constantVelocity(1, {1.2, 0.0}, {0.0, 0.0}, 0.08), {0.0, 0.0}, {0.0, 0.0}},
      {"passing", constantVelocity(2, {2.4, 2.2}, {0.0, -0.3}, 0.1), {0.0, 0.0}, {4.8, 0.0}}};
  for (const Case& c : cases) {
    double bound[2] = {0.0, 0.0};
    std::vector<double> t;
    std::vector<Eigen::Vector2d> p;
    const double dt = 0.2;
    for (int m = 0; m < 2; ++m) {
      CrowdRiskOptions o;
      o.temporal = m == 0 ? TemporalModel::kAny : TemporalModel::kSharedDraw;
      const CrowdRisk crowd({c.ped}, o);
      RiskEvent last;
      t.clear();
      p.clear();
      for (int i = 0; i < 24; ++i) {
        const double t1 = dt * i, t2 = t1 + dt;
        const Eigen::Vector2d a = c.robot_from + (c.robot_to - c.robot_from) * (t1 / 4.8);
        const Eigen::Vector2d b = c.robot_from + (c.robot_to - c.robot_from) * (t2 / 4.8);
        bound[m] += crowd.intervalRisk(chordInterval(t1, t2, a, b), last, &last);
        t.push_back(t1);
        p.push_back(a);
      }
      t.push_back(4.8);
      p.push_back(c.robot_to);
    }
    std::mt19937_64 rng(5);
    int hits = 0;
    const int n = 40000;
    for (int i = 0; i < n; ++i) {
      const auto crowd =
          scenarios::sampleCrowd({c.ped}, scenarios::TemporalCorrelation::kShared, rng);
      if (scenarios::sampledCollision(t, p, c.ped, crowd[0], 0.6)) ++hits;
    }
    const double mc = static_cast<double>(hits) / n;
    const double se = std::sqrt(mc * (1.0 - mc) / n) + 1.0 / n;
    std::cout << "[chain] " << c.name << ": Boole " << bound[0] << ", shared-draw chain "
              << bound[1] << ", Monte Carlo (shared draw) " << mc << "\n";
    EXPECT_GE(bound[1], mc - 3.0 * se) << c.name;  // sound under its model
    EXPECT_LE(bound[1], bound[0] + 1e-12) << c.name;
    EXPECT_LT(bound[1] * 3.0, bound[0]) << c.name;  // and far tighter than Boole here
  }
}
#endif  // COVNAV_TEST_WITHOUT_SCENARIOS

class PlannerScene : public ::testing::Test {
 protected:
  PlanningWorld openWorld(std::vector<core::Obstacle> obstacles = {}) {
    return PlanningWorld({-2.0, -5.0}, {12.0, 5.0}, std::move(obstacles));
  }
};

// A receding-horizon loop (plan, execute 0.4 s, plan again from there) towards a goal behind a
// wall: with the straight-line cost-to-go every 4.8 s plan ends as near the goal as the wall
// lets it, at the wall, and the robot never leaves that local minimum; with the cost-to-go
// around the static map (the default) it drives round the wall's end and arrives.
TEST_F(PlannerScene, ARecedingHorizonLoopReachesAGoalBehindAWall) {
  const PlanningWorld world = openWorld({core::BoxObstacle{{5.0, 0.0}, {0.2, 3.0}, 0.0}});
  const PlanGoal goal{{7.0, 0.0}, 0.3};
  auto drive = [&](bool geodesic, double* closest) {
    PlannerOptions o = budgetOptions(600);
    o.refine_iterations = 10;
    o.geodesic_cost_to_go = geodesic;
    RiskAwarePlanner planner;
    RobotState s;
    s.x_m = 2.0;
    PlanResult previous;
    *closest = 1e9;
    for (int cycle = 0; cycle < 50; ++cycle) {
      const PlanResult r = planner.plan(s, goal, {}, world, o, cycle > 0 ? &previous : nullptr);
      EXPECT_TRUE(r.safe()) << r.message;
      // Execute 0.4 s (two propagation steps) of the plan.
      const std::size_t k = std::min<std::size_t>(2, r.trajectory.size() - 1);
      for (std::size_t i = 0; i <= k; ++i) {
        *closest = std::min(*closest, (r.trajectory[i].position() - goal.position_m).norm());
        EXPECT_FALSE(world.world().inCollision(r.trajectory[i].position(), o.robot.radius_m));
      }
      if (*closest <= goal.tolerance_m) return cycle;
      s = r.trajectory[k];
      previous = r;
    }
    return -1;
  };
  double closest_straight = 0.0, closest_geodesic = 0.0;
  EXPECT_EQ(drive(false, &closest_straight), -1) << "the straight-line cost-to-go arrived";
  EXPECT_GT(closest_straight, 1.5);  // it stays at the wall, 2 m and more from the goal
  const int cycles = drive(true, &closest_geodesic);
  EXPECT_GT(cycles, 0) << "closest " << closest_geodesic;
  // Round the wall: about 4.7 m up and 4.7 m down at 1.2 m/s, with turns: under 14 s.
  EXPECT_LT(cycles, 35);
}

// No dithering (issue 32, step 2): a standing pedestrian on the straight way to the goal, the
// world unchanged from cycle to cycle, a receding-horizon loop with the warm start. Every plan
// that reaches the pedestrian's x passes on the side the robot finally passes on, and it arrives.
TEST_F(PlannerScene, AStaticSceneReplannedManyTimesKeepsItsPassingSide) {
  const PlanningWorld world = openWorld();
  const PlanGoal goal{{10.0, 0.0}, 0.3};
  const Eigen::Vector2d person(5.0, 0.0);
  PlannerOptions o = budgetOptions(600);
  o.refine_iterations = 10;
  RiskAwarePlanner planner;
  RobotState s;
  PlanResult previous;
  std::vector<int> planned_sides;
  int passed_side = 0, cycles = -1;
  restartRandomSeed(1);
  for (int cycle = 0; cycle < 60 && cycles < 0; ++cycle) {
    // The same standing pedestrian, predicted afresh from now.
    const std::vector<core::PredictedTrajectory> peds = {
        constantVelocity(1, person, {0.0, 0.0}, 0.1, s.t_s)};
    const PlanResult r = planner.plan(s, goal, peds, world, o, cycle > 0 ? &previous : nullptr);
    ASSERT_TRUE(r.safe()) << r.message;
    // The side this plan passes on: y where it crosses the pedestrian's x, if it gets there.
    for (std::size_t i = 0; i + 1 < r.trajectory.size() && s.x_m < person.x(); ++i) {
      const RobotState& a = r.trajectory[i];
      const RobotState& b = r.trajectory[i + 1];
      if (a.x_m < person.x() && b.x_m >= person.x()) {
        const double f = (person.x() - a.x_m) / (b.x_m - a.x_m);
        planned_sides.push_back(a.y_m + f * (b.y_m - a.y_m) > 0.0 ? 1 : -1);
        break;
      }
    }
    const std::size_t k = std::min<std::size_t>(2, r.trajectory.size() - 1);
    for (std::size_t i = 0; i + 1 <= k; ++i) {
      const RobotState& a = r.trajectory[i];
      const RobotState& b = r.trajectory[i + 1];
      if (a.x_m < person.x() && b.x_m >= person.x()) passed_side = a.y_m + b.y_m > 0.0 ? 1 : -1;
      if ((b.position() - goal.position_m).norm() <= goal.tolerance_m) cycles = cycle;
    }
    s = r.trajectory[k];
    previous = r;
  }
  EXPECT_GE(cycles, 0) << "did not arrive";
  ASSERT_NE(passed_side, 0) << "never passed the pedestrian";
  ASSERT_GE(planned_sides.size(), 5u);
  int switched = 0;
  for (int side : planned_sides) switched += side != passed_side;
  EXPECT_EQ(switched, 0) << switched << " of " << planned_sides.size()
                         << " plans passed on the other side";
}

// The proximity cost (PlannerOptions::proximity, off by default): with a weight the plan past a
// standing pedestrian on the way keeps farther from its predicted mean than without, and the
// plan's cost says so (the same scene, the same seed).
TEST_F(PlannerScene, AProximityCostKeepsThePlanFartherFromThePredictedPeople) {
  const PlanningWorld world = openWorld();
  const PlanGoal goal{{10.0, 0.0}, 0.3};
  const Eigen::Vector2d person(4.0, 0.0);
  const std::vector<core::PredictedTrajectory> peds = {
      constantVelocity(1, person, {0.0, 0.0}, 0.02, 0.0)};
  auto closest = [&](double weight) {
    PlannerOptions o = budgetOptions(600);
    o.horizon_s = 4.8;  // the plan reaches past the pedestrian
    o.proximity.weight_s = weight;
    restartRandomSeed(1);
    RiskAwarePlanner planner;
    const PlanResult r = planner.plan(RobotState{}, goal, peds, world, o);
    EXPECT_TRUE(r.safe()) << r.message;
    double d = 1e9;
    for (const auto& st : r.trajectory) d = std::min(d, (st.position() - person).norm());
    return d;
  };
  const double without = closest(0.0), with = closest(10.0);
  EXPECT_GT(with, without + 0.1) << without << " " << with;
  PlannerOptions bad;
  bad.proximity.range_m = 0.0;
  EXPECT_NE(bad.validate().find("proximity range"), std::string::npos);
  bad.proximity.range_m = 0.3;
  bad.proximity.weight_s = -1.0;
  EXPECT_NE(bad.validate().find("proximity weight"), std::string::npos);
}

// The arc candidates (PlannerOptions::arc_candidates_s, off by default) only add choices to the
// candidate library: with the tree's search cut to one iteration and no refinement (what is
// returned is the library's best), the plan with them never costs more than without, costs less
// in some seeded crowds, and stays within delta. (With the full search, which candidate comes
// first steers the tree, so single crowds may end either way.)
TEST_F(PlannerScene, ArcCandidatesAddChoices) {
  const PlanningWorld world = openWorld();
  const PlanGoal goal{{10.0, 0.0}, 0.3};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int cheaper = 0;
  for (int scene = 0; scene < 12; ++scene) {
    std::vector<core::PredictedTrajectory> peds;
    for (int i = 0; i < 4; ++i)
      peds.push_back(constantVelocity(i + 1, {2.0 + 6.0 * u(rng), 4.0 * (u(rng) - 0.5)},
                                      {0.8 * (u(rng) - 0.5), 1.2 * (u(rng) - 0.5)}, 0.2, 0.0));
    auto cost = [&](double arcs) {
      PlannerOptions o = budgetOptions(1);
      o.refine = false;
      o.arc_candidates_s = arcs;
      restartRandomSeed(1);
      RiskAwarePlanner planner;
      const PlanResult r = planner.plan(RobotState{}, goal, peds, world, o);
      EXPECT_TRUE(r.safe()) << r.message;
      EXPECT_LE(r.risk_joint, o.delta * (1.0 + 1e-9));
      return r.cost_after;
    };
    const double without = cost(0.0), with = cost(1.2);
    EXPECT_LE(with, without + 1e-9) << "crowd " << scene;
    cheaper += with < without - 1e-9;
  }
  EXPECT_GE(cheaper, 1);
  PlannerOptions bad;
  bad.arc_candidates_s = bad.horizon_s + 1.0;
  EXPECT_NE(bad.validate().find("arc candidates"), std::string::npos);
}

TEST_F(PlannerScene, PlansAroundStaticBlockInCorridor) {
  // Corridor y in [-2, 2] with a block across its middle leaving a gap at y > 0.8.
  std::vector<core::Obstacle> obs = {
      core::BoxObstacle{{5.0, -0.6}, {0.5, 1.4}, 0.0},
  };
  const PlanningWorld world({-1.0, -2.0}, {11.0, 2.0}, obs);
  RobotState start;
  start.x_m = 0.0;
  PlanGoal goal{{10.0, 0.0}, 0.4};
  PlannerOptions o = budgetOptions(20000);
  o.horizon_s = 20.0;
  const PlanResult r = RiskAwarePlanner().plan(start, goal, {}, world, o);
  ASSERT_EQ(r.status, PlanStatus::kSolved) << r.message;
  EXPECT_LE((r.trajectory.back().position() - goal.position_m).norm(), goal.tolerance_m + 1e-9);
  for (const auto& s : r.trajectory) {
    EXPECT_FALSE(world.world().inCollision(s.position(), o.robot.radius_m))
        << s.x_m << "," << s.y_m;
  }
}

#ifndef COVNAV_TEST_WITHOUT_SCENARIOS  // synthetic crowds: covnav::scenarios
TEST_F(PlannerScene, AvoidsPedestrianOnStraightLineWithinDelta) {
  // A pedestrian walks along the straight line towards the robot.
  const auto ped = constantVelocity(7, {5.0, 0.0}, {-0.6, 0.0}, 0.15);
  const PlanningWorld world = openWorld();
  RobotState start;
  PlanGoal goal{{10.0, 0.0}, 0.3};
  PlannerOptions o = budgetOptions(6000);
  const PlanResult r = RiskAwarePlanner().plan(start, goal, {ped}, world, o);
  ASSERT_TRUE(r.safe()) << r.message;
  EXPECT_LE(r.risk_joint, o.delta);
  // Independent check 1: the exact disc probability at many instants along the plan (no
  // inflation) stays below the bound.
  const double radius = o.robot.radius_m + o.risk.pedestrian_radius_m;
  double max_instant = 0.0;
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const auto& s = r.trajectory[i];
    max_instant = std::max(max_instant,
                           collision::discProbability(collision::interpolatePrediction(ped, s.t_s),
                                                      s.position(), radius));
  }
  EXPECT_LE(max_instant, r.risk_joint + 1e-12);
  // Independent check 2: Monte Carlo over sampled pedestrian trajectories (one shared draw per
  // agent), continuous closest approach.
  std::mt19937_64 rng(5);
  std::vector<double> t;
  std::vector<Eigen::Vector2d> p;
  for (const auto& s : r.trajectory) {
    t.push_back(s.t_s);
    p.push_back(s.position());
  }
  int hits = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto sample = scenarios::sampleCrowd({ped}, scenarios::TemporalCorrelation::kShared, rng);
    hits += scenarios::sampledCollision(t, p, ped, sample[0], radius) ? 1 : 0;
  }
  const double mc = static_cast<double>(hits) / n;
  EXPECT_LE(mc, r.risk_joint + 3.0 * std::sqrt(r.risk_joint / n) + 1e-9)
      << "MC " << mc << " bound " << r.risk_joint;
  // The plan goes somewhere: either reaches the goal or made progress.
  EXPECT_GT(r.trajectory.back().x_m, 2.0);
}
#endif  // COVNAV_TEST_WITHOUT_SCENARIOS

TEST_F(PlannerScene, ImpossibleCaseReturnsBrakingTrajectory) {
  // The robot is boxed in by certain pedestrians on every side within reach.
  std::vector<core::PredictedTrajectory> peds;
  int id = 0;
  for (double a = 0.0; a < 2 * M_PI; a += M_PI / 8) {
    peds.push_back(constantVelocity(++id, {0.9 * std::cos(a), 0.9 * std::sin(a)},
                                    {-0.2 * std::cos(a), -0.2 * std::sin(a)}, 0.05));
  }
  const PlanningWorld world = openWorld();
  RobotState start;
  start.v_mps = 1.0;
  PlanGoal goal{{10.0, 0.0}, 0.3};
  const PlanResult r = RiskAwarePlanner().plan(start, goal, peds, world, budgetOptions(500));
  EXPECT_TRUE(r.status == PlanStatus::kInfeasible || r.status == PlanStatus::kFallback)
      << planStatusName(r.status);
  ASSERT_GE(r.trajectory.size(), 2u);
  EXPECT_NEAR(r.trajectory.back().v_mps, 0.0, 1e-9);  // braked to a stop
  EXPECT_FALSE(r.message.empty());
}

TEST_F(PlannerScene, InfeasibleReturnsTheLeastRiskEscapeNotBlindBraking) {
  // Wide pedestrians converge from +x onto the robot, which faces -x: nothing stays within
  // delta, braking in place carries nearly certain contact, driving on (away) carries less.
  std::vector<core::PredictedTrajectory> peds;
  for (int i = 0; i < 5; ++i)
    peds.push_back(constantVelocity(i + 1, {5.2, -1.0 + 0.5 * i}, {-0.6, 0.0}, 0.2));
  const PlanningWorld world = openWorld();
  RobotState start;
  start.x_m = 4.0;
  start.theta_rad = M_PI;
  PlanGoal goal{{11.0, 0.0}, 0.3};
  const PlanResult r = RiskAwarePlanner().plan(start, goal, peds, world, budgetOptions(300));
  ASSERT_EQ(r.status, PlanStatus::kInfeasible) << r.message;
  EXPECT_NE(r.message.find("least-risk escape"), std::string::npos) << r.message;
  EXPECT_LT(r.trajectory.back().x_m, 4.0 - 0.5);      // it moved away from the crowd
  EXPECT_NEAR(r.trajectory.back().v_mps, 0.0, 1e-9);  // and ends standing
  for (const auto& st : r.trajectory)
    EXPECT_FALSE(world.world().inCollision(st.position(), 0.3)) << st.x_m << "," << st.y_m;
}

// Under a deadline that the candidate library alone uses up (300 pedestrians make every rollout
// dear), no escape rollout fits in the time left. The candidates already rolled out still
// compete as escapes: the robot drives away from the crowd that walks at it instead of braking
// where it stands (before session 20 it stood, and in the closed loop the crowd walked into it).
TEST_F(PlannerScene, ADeadlineSpentOnTheCandidatesStillEscapesByTheirLeastRisk) {
  std::vector<core::PredictedTrajectory> peds;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 10; ++j)
      peds.push_back(
          constantVelocity(10 * i + j + 1, {6.5 + 0.2 * i, -1.0 + 0.2 * j}, {-1.5, 0.0}, 0.3));
  const PlanningWorld world = openWorld();
  RobotState start;
  start.x_m = 4.0;
  start.theta_rad = M_PI;
  PlanGoal goal{{-1.5, 0.0}, 0.3};
  PlannerOptions o;
  o.delta = 1e-6;
  // On the planning thread's CPU clock, so that a loaded machine cannot spend the deadline on
  // the search's set-up (a timeout returns braking by design), and after a first plan that
  // builds the planner's cost-to-go field for this goal (set-up, several ms under the
  // sanitizers). The candidates alone take about four times the deadline here.
  o.deadline_ms = 20.0;
  o.cpu_time_budget = true;
  RiskAwarePlanner planner;
  planner.plan(start, goal, {}, world, budgetOptions(1));
  const PlanResult r = planner.plan(start, goal, peds, world, o);
  ASSERT_EQ(r.status, PlanStatus::kInfeasible)
      << r.message << " (set-up " << r.timings.setup_ms << " ms)";
  EXPECT_GT(r.timings.total_ms, o.deadline_ms) << "the candidates fitted in the deadline";
  EXPECT_NE(r.message.find("least-risk escape"), std::string::npos) << r.message;
  EXPECT_LT(r.trajectory.back().x_m, start.x_m - 1.0) << "it stood where the crowd walks";
}

TEST_F(PlannerScene, EveryPlanEndsWhereTheRobotCanStillStop) {
  // A wall across the way to the goal, the robot driving at it at full speed, a plan horizon of
  // 1 s: the fastest plan would end at speed right before the wall. Every returned plan must end
  // where full braking stops clear of it (checked here by an independent fine simulation).
  const std::vector<core::Obstacle> obs = {core::BoxObstacle{{6.0, 0.0}, {0.25, 4.5}, 0.0}};
  const PlanningWorld world = openWorld(obs);
  RobotOptions robot;
  for (double x0 : {2.6, 3.0, 3.4, 3.8}) {
    RobotState start;
    start.x_m = x0;
    start.v_mps = robot.max_speed_mps;
    start.vx_mps = start.v_mps;
    PlanGoal goal{{10.0, 0.0}, 0.3};
    PlannerOptions o = budgetOptions(600);
    o.horizon_s = 1.0;
    const PlanResult r = RiskAwarePlanner().plan(start, goal, {}, world, o);
    ASSERT_GE(r.trajectory.size(), 2u) << r.message;
    RobotState x = r.trajectory.back();
    bool clear = true;
    for (int k = 0; k < 400 && x.v_mps > 1e-9; ++k) {
      x = propagate(robot, x, brakingControl(robot, x), 0.005, 0.005);
      clear = clear && !world.world().inCollision(x.position(), robot.radius_m);
    }
    EXPECT_TRUE(clear) << "start x " << x0 << ": " << planStatusName(r.status) << ", plan ends at "
                       << r.trajectory.back().x_m << " m at " << r.trajectory.back().v_mps
                       << " m/s";
  }
}

TEST_F(PlannerScene, InvalidStartIsReported) {
  const PlanningWorld world = openWorld({core::CircleObstacle{{0.0, 0.0}, 1.0}});
  const PlanResult r = RiskAwarePlanner().plan(RobotState{}, PlanGoal{{10.0, 0.0}, 0.3}, {}, world,
                                               budgetOptions(10));
  EXPECT_EQ(r.status, PlanStatus::kInvalidStart);
  RobotState outside;
  outside.x_m = 50.0;
  EXPECT_EQ(RiskAwarePlanner().plan(outside, PlanGoal{}, {}, world, budgetOptions(10)).status,
            PlanStatus::kInvalidStart);
}

TEST_F(PlannerScene, RejectsBadOptionsAndStalePredictions) {
  const PlanningWorld world = openWorld();
  PlannerOptions o = budgetOptions(10);
  o.delta = 1.0;
  EXPECT_THROW(RiskAwarePlanner().plan(RobotState{}, PlanGoal{}, {}, world, o), Error);
  o = budgetOptions(10);
  o.algorithm = "prm";
  EXPECT_THROW(RiskAwarePlanner().plan(RobotState{}, PlanGoal{}, {}, world, o), Error);
  // A prediction that ended before the plan's start.
  RobotState late;
  late.t_s = 10.0;
  const auto old = constantVelocity(1, {5.0, 3.0}, {0.0, 0.0}, 0.2, 0.0);
  EXPECT_THROW(
      RiskAwarePlanner().plan(late, PlanGoal{{5.0, 0.0}, 0.3}, {old}, world, budgetOptions(10)),
      Error);
}

TEST_F(PlannerScene, OlderPredictionsUseTheirOwnClock) {
  // Predictions made at t0 = 0.0, the plan starts at 1.0: the horizon is cut to 4.8 s.
  const auto ped = constantVelocity(1, {6.0, 3.0}, {0.0, -0.5}, 0.2, 0.0);
  RobotState start;
  start.t_s = 1.0;
  const PlanResult r = RiskAwarePlanner().plan(start, PlanGoal{{10.0, 0.0}, 0.3}, {ped},
                                               openWorld(), budgetOptions(3000));
  ASSERT_TRUE(r.safe()) << r.message;
  EXPECT_LE(r.trajectory.back().t_s, 4.8 + 1e-9 + 1.0);
  EXPECT_GE(r.trajectory.front().t_s, 1.0);
}

#ifndef COVNAV_TEST_WITHOUT_SCENARIOS  // synthetic crowds: covnav::scenarios
// No solved plan exceeds delta, re-checked independently by collision::evaluatePlanRisk on the
// plan's states with the continuous-time inflation, over seeded synthetic crowds.
TEST_F(PlannerScene, NoSolvedPlanExceedsDeltaOverSeededScenes) {
  int solved = 0, refined_better = 0, refined_tried = 0;
  for (int seed = 1; seed <= 12; ++seed) {
    scenarios::SyntheticCrowdOptions so;
    so.pedestrians = 10;
    so.seed = seed;
    const auto scene = scenarios::makeSyntheticCrowd(so);
    const PlanningWorld world(scene.lo_m, scene.hi_m, scene.obstacles);
    RobotState start;
    start.x_m = scene.start_m.x();
    start.y_m = scene.start_m.y();
    PlannerOptions o = budgetOptions(3000);
    o.seed = 1;
    const PlanResult r =
        RiskAwarePlanner().plan(start, PlanGoal{scene.goal_m, 0.3}, scene.predictions, world, o);
    if (!r.safe()) continue;
    ++solved;
    EXPECT_LE(r.risk_joint, o.delta + 1e-12) << seed;
    // Re-check: every interval's inflated disc probability by the exact method.
    CrowdRiskOptions exact = o.risk;
    exact.screen_probability = 0.0;
    const CrowdRisk crowd(scene.predictions, exact);
    double total = 0.0;
    RiskEvent last;
    for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) {
      const auto& a = r.trajectory[i];
      const auto& b = r.trajectory[i + 1];
      const double t2 = std::min(b.t_s, crowd.horizonEnd());
      if (t2 <= a.t_s) continue;
      total +=
          crowd.intervalRisk(chordInterval(a.t_s, t2, a.position(), b.position()), last, &last);
    }
    // The planner's own midpoint and travel are at least as conservative as this chord check
    // up to the curvature of one 0.2 s step, so the totals agree closely.
    EXPECT_LE(total, o.delta * 1.05 + 1e-9) << seed;
    for (const auto& s : r.trajectory) {
      EXPECT_TRUE(world.inBounds(s.position()));
      EXPECT_LE(s.v_mps, o.robot.max_speed_mps + 1e-9);
    }
    for (const auto& u : r.controls) {
      EXPECT_LE(std::abs(u.u0), o.robot.max_accel_mps2 + 1e-12);
      EXPECT_LE(std::abs(u.u1), o.robot.max_yaw_rate_rps + 1e-12);
    }
    ++refined_tried;
    if (r.refined) ++refined_better;
    EXPECT_LE(r.cost_after, r.cost_before_refinement + 1e-9);
  }
  EXPECT_GE(solved, 9);
  RecordProperty("refined_fraction",
                 std::to_string(refined_better) + "/" + std::to_string(refined_tried));
  std::cout << "refinement lowered the cost in " << refined_better << " of " << refined_tried
            << " solved scenes\n";
  // Refinement lowers the cost in most cases.
  EXPECT_GE(refined_better * 2, refined_tried) << refined_better << " of " << refined_tried;
}

TEST_F(PlannerScene, DeterministicInIterationBudgetMode) {
  scenarios::SyntheticCrowdOptions so;
  so.pedestrians = 8;
  so.seed = 3;
  const auto scene = scenarios::makeSyntheticCrowd(so);
  const PlanningWorld world(scene.lo_m, scene.hi_m, scene.obstacles);
  RobotState start;
  PlannerOptions o = budgetOptions(1500);
  // Two fresh planners in sequence see different OMPL generator states (the seed is process
  // wide), so determinism is checked across processes by the CLI test; here two plans of the
  // same problem must both be valid and a re-propagation of the controls reproduces the states.
  const PlanResult a =
      RiskAwarePlanner().plan(start, PlanGoal{scene.goal_m, 0.3}, scene.predictions, world, o);
  ASSERT_TRUE(a.safe()) << a.message;
  RobotState s = a.trajectory.front();
  for (std::size_t i = 0; i < a.controls.size(); ++i) {
    s = propagate(o.robot, s, a.controls[i], o.propagation_step_s, o.integration_step_s);
    EXPECT_DOUBLE_EQ(s.x_m, a.trajectory[i + 1].x_m);
    EXPECT_DOUBLE_EQ(s.y_m, a.trajectory[i + 1].y_m);
  }
}
#endif  // COVNAV_TEST_WITHOUT_SCENARIOS

// A robot replans for hours: repeated plan() calls must not keep memory. OMPL 1.5.2's SST leaked
// every witness's state and control (about 150 kB per plan at 300 iterations, 2.5 MB over these
// 17 plans); the heap in use after 20 plans is the same as after 3, within 0.5 MB. About 5 s.
TEST_F(PlannerScene, RepeatedPlansKeepNoMemory) {
  const PlanningWorld world({-2.0, -5.0}, {12.0, 5.0}, {});
  const auto ped = constantVelocity(1, {5.0, 2.0}, {0.0, -0.8}, 0.2);
  for (const std::string& name : RiskAwarePlanner::algorithms()) {
    PlannerOptions o = budgetOptions(300);
    o.algorithm = name;
    o.refine = false;
    std::size_t after3 = 0;
    for (int i = 0; i < 20; ++i) {
      const PlanResult r =
          RiskAwarePlanner().plan(RobotState{}, PlanGoal{{10.0, 0.0}, 0.3}, {ped}, world, o);
      ASSERT_NE(r.status, PlanStatus::kInvalidStart) << name;
      if (i == 2) after3 = mallinfo2().uordblks;
    }
    const std::size_t after20 = mallinfo2().uordblks;
    EXPECT_LT(static_cast<double>(after20) - static_cast<double>(after3), 0.5e6)
        << name << ": " << after3 << " bytes in use after 3 plans, " << after20 << " after 20";
  }
}

// A closed loop replans at t = 5 s and later, in maps that need not contain the origin: the
// planner state's memory of the last interval (unset: time 0 at the origin) must not make such a
// start state invalid (it did: every closed-loop plan after the first second found nothing).
TEST_F(PlannerScene, PlansLateInTimeInAMapAwayFromTheOrigin) {
  const PlanningWorld world({20.0, 20.0}, {40.0, 30.0}, {});
  RobotState start;
  start.x_m = 22.0;
  start.y_m = 25.0;
  start.t_s = 6.0;
  for (const std::string& name : RiskAwarePlanner::algorithms()) {
    PlannerOptions o = budgetOptions(300);
    o.algorithm = name;
    o.refine = false;
    const auto ped = constantVelocity(1, {30.0, 27.0}, {0.0, -0.8}, 0.2, 6.0);
    const PlanResult r =
        RiskAwarePlanner().plan(start, PlanGoal{{35.0, 25.0}, 0.3}, {ped}, world, o);
    EXPECT_TRUE(r.safe()) << name << ": " << planStatusName(r.status) << ", " << r.message;
    EXPECT_GT(r.iterations, 0u) << name;
  }
}

TEST_F(PlannerScene, EachAlgorithmAndTheMarginModelPlan) {
  const auto ped = constantVelocity(1, {5.0, 2.0}, {0.0, -0.8}, 0.2);
  for (const std::string& name : RiskAwarePlanner::algorithms()) {
    PlannerOptions o = budgetOptions(5000);
    o.algorithm = name;
    const PlanResult r =
        RiskAwarePlanner().plan(RobotState{}, PlanGoal{{10.0, 0.0}, 0.3}, {ped}, openWorld(), o);
    EXPECT_TRUE(r.safe()) << name << ": " << r.message;
  }
  PlannerOptions m = budgetOptions(5000);
  m.risk.parseModel("margin:0.3");
  const PlanResult r =
      RiskAwarePlanner().plan(RobotState{}, PlanGoal{{10.0, 0.0}, 0.3}, {ped}, openWorld(), m);
  ASSERT_TRUE(r.safe()) << r.message;
  for (const auto& s : r.trajectory) {
    const auto mean = collision::interpolatePrediction(ped, std::min(s.t_s, ped.timeOf(11))).mean();
    EXPECT_GT((s.position() - mean).norm(), 0.6 + 0.3 - 1e-9);
  }
}

TEST(PlanJson, UsesTheResultFieldNames) {
  PlanResult r;
  r.status = PlanStatus::kFallback;
  r.trajectory = {RobotState{}};
  const std::string j = planResultToJson(r);
  for (const char* key : {"\"status\": \"fallback\"", "\"risk_joint\"", "\"risk_per_step\"",
                          "\"cost_before_refinement\"", "\"cost_after\"", "\"timings\""}) {
    EXPECT_NE(j.find(key), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace covnav::planner
