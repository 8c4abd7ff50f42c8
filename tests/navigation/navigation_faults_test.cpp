// The navigation loop survives its input's and its parts' faults (docs/embedding.md, "Faults"):
// each fault class injected alone, the command checked against the robot's limits and the
// cycle's status against the fault.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/standing_predictor.h"
#include "covnav/core/cpu_clock.h"
#include "covnav/core/error.h"
#include "covnav/navigation/navigation_loop.h"

namespace covnav::navigation {
namespace {

using test::StandingPredictor;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A walker at 1 m/s along +y from (x, 1), sampled every 0.4 s from t = 0 to t1.
core::AgentTrack walker(int id, double x, double t1) {
  core::AgentTrack a;
  a.id = id;
  for (double t = 0.0; t <= t1 + 1e-9; t += 0.4) a.append(t, {x, 1.0 + t});
  return a;
}

NavigationLoopOptions testOptions() {
  NavigationLoopOptions o;
  o.planner.iterations = 50;
  o.planner.refine = false;
  return o;
}

/// The robot at (1, 3) heading to the goal at 0.6 m/s, at time t.
planner::RobotState robotAt(double t) {
  planner::RobotState r;
  r.x_m = 1.0;
  r.y_m = 3.0;
  r.v_mps = r.vx_mps = 0.6;
  r.t_s = t;
  return r;
}

const planner::PlanGoal kGoal{{11.0, 3.0}, 0.3};

/// Every command and control of the cycle's plan over the period is finite and within the
/// robot's limits.
void expectWithinLimits(const NavigationLoop& loop, const NavigationCycle& c,
                        const planner::RobotState& state) {
  const auto& r = loop.options().planner.robot;
  for (double dt = 0.0; dt <= loop.options().period_s + 1e-9; dt += 0.05) {
    const double t = (std::isfinite(c.t_s) ? c.t_s : 0.0) + dt;
    const VelocityCommand cmd = loop.commandAt(c.plan, t);
    ASSERT_TRUE(std::isfinite(cmd.v_mps) && std::isfinite(cmd.omega_rps)) << "t " << t;
    EXPECT_GE(cmd.v_mps, 0.0);
    EXPECT_LE(cmd.v_mps, r.max_speed_mps + 1e-9);
    EXPECT_LE(std::abs(cmd.omega_rps), r.max_yaw_rate_rps + 1e-9);
    const planner::RobotControl u = loop.controlAt(c.plan, t, state);
    ASSERT_TRUE(std::isfinite(u.u0) && std::isfinite(u.u1)) << "t " << t;
    EXPECT_LE(std::abs(u.u0), r.max_accel_mps2 + 1e-9);
    EXPECT_LE(std::abs(u.u1), r.max_yaw_rate_rps + 1e-9);
  }
}

class NavigationFaults : public ::testing::Test {
 protected:
  const planner::PlanningWorld world_{{0.0, 0.0}, {12.0, 6.0}, {}};
  const StandingPredictor predictor_{};
};

TEST_F(NavigationFaults, CleanInputHasNoFault) {
  NavigationLoop loop(world_, &predictor_, testOptions());
  const NavigationCycle c = loop.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), kGoal);
  EXPECT_TRUE(c.status.ok()) << c.status.names();
  EXPECT_EQ(c.status.names(), "ok");
  EXPECT_EQ(c.status.action, CycleAction::kPlanned);
  EXPECT_EQ(c.observation.agents.size(), 1u);
  expectWithinLimits(loop, c, robotAt(3.0));
}

TEST_F(NavigationFaults, DropsNonFiniteAndAbsurdSamplesAndKeepsTheAgent) {
  NavigationLoop loop(world_, &predictor_, testOptions());
  core::AgentTrack a = walker(1, 5.0, 3.0);
  a.p_world[3].x() = kNaN;
  a.t_s[5] = std::numeric_limits<double>::infinity();
  a.p_world[6].y() = 1e9;  // absurd
  core::AgentTrack gone;   // no valid sample: dropped with them
  gone.id = 2;
  gone.t_s = {2.8, 3.0};
  gone.p_world = {{kNaN, 1.0}, {2.0, kNaN}};
  const NavigationCycle c = loop.cycle({a, gone}, robotAt(3.0), kGoal);
  EXPECT_TRUE(c.status.has(CycleFault::kBadSample));
  EXPECT_EQ(c.status.names(), "bad_sample");
  EXPECT_EQ(c.status.bad_samples, 5);
  EXPECT_EQ(c.status.emptied_tracks, 1);
  ASSERT_EQ(c.observation.agents.size(), 1u);
  EXPECT_EQ(c.observation.agents[0].id, 1);
  EXPECT_EQ(c.predictions.size(), 1u);
  EXPECT_EQ(c.status.action, CycleAction::kPlanned);
  EXPECT_EQ(loop.faultCycles(CycleFault::kBadSample), 1u);
  expectWithinLimits(loop, c, robotAt(3.0));
}

TEST_F(NavigationFaults, DropsSamplesOutOfTimeOrderAndFromTheFuture) {
  NavigationLoop loop(world_, &predictor_, testOptions());
  core::AgentTrack a = walker(1, 5.0, 3.0);
  std::swap(a.t_s[2], a.t_s[3]);  // a timestamp that runs backwards
  a.t_s.push_back(a.t_s.back());  // and a repeated one
  a.p_world.push_back({5.0, 9.0});
  core::AgentTrack ahead = walker(2, 8.0, 4.0);  // a tracker clock 1 s ahead: 2 future samples
  const NavigationCycle c = loop.cycle({a, ahead}, robotAt(3.0), kGoal);
  EXPECT_TRUE(c.status.has(CycleFault::kOutOfOrder));
  EXPECT_TRUE(c.status.has(CycleFault::kFutureSample));
  EXPECT_EQ(c.status.names(), "out_of_order,future_sample");
  EXPECT_EQ(c.status.out_of_order_samples, 2);
  EXPECT_EQ(c.status.future_samples, 3);
  ASSERT_EQ(c.observation.agents.size(), 2u);
  for (const auto& obs : c.observation.agents) {
    EXPECT_LE(obs.t_s.back(), 3.0 + 1e-9);
    for (std::size_t i = 1; i < obs.size(); ++i) EXPECT_GT(obs.t_s[i], obs.t_s[i - 1]);
  }
  EXPECT_EQ(c.status.action, CycleAction::kPlanned);
  expectWithinLimits(loop, c, robotAt(3.0));
}

TEST_F(NavigationFaults, KeepsTheFirstTrackOfARepeatedId) {
  NavigationLoop loop(world_, &predictor_, testOptions());
  const NavigationCycle c = loop.cycle(
      {walker(7, 5.0, 3.0), walker(7, 9.0, 3.0), walker(7, 2.0, 3.0)}, robotAt(3.0), kGoal);
  EXPECT_EQ(c.status.names(), "duplicate_id");
  EXPECT_EQ(c.status.duplicate_tracks, 2);
  ASSERT_EQ(c.observation.agents.size(), 1u);
  EXPECT_DOUBLE_EQ(c.observation.agents[0].p_world.back().x(), 5.0);
  EXPECT_EQ(c.status.action, CycleAction::kPlanned);
  expectWithinLimits(loop, c, robotAt(3.0));
}

TEST_F(NavigationFaults, DropsAgentsFarOutsideTheMap) {
  NavigationLoopOptions o = testOptions();
  o.off_map_m = 5.0;
  NavigationLoop loop(world_, &predictor_, o);
  // 4 m outside the map is kept (people walk in from beyond its edge); 488 m is a stray.
  const NavigationCycle c =
      loop.cycle({walker(1, 16.0, 3.0), walker(2, 500.0, 3.0)}, robotAt(3.0), kGoal);
  EXPECT_EQ(c.status.names(), "off_map");
  EXPECT_EQ(c.status.off_map_tracks, 1);
  ASSERT_EQ(c.observation.agents.size(), 1u);
  EXPECT_EQ(c.observation.agents[0].id, 1);
  expectWithinLimits(loop, c, robotAt(3.0));
}

TEST_F(NavigationFaults, PlansAgainstTheMapWhenTheTrackerIsEmpty) {
  NavigationLoop loop(world_, &predictor_, testOptions());
  const NavigationCycle c = loop.cycle({}, robotAt(3.0), kGoal);
  EXPECT_EQ(c.status.names(), "no_tracks");
  EXPECT_TRUE(c.observation.agents.empty());
  EXPECT_EQ(c.status.action, CycleAction::kPlanned);
  EXPECT_TRUE(c.plan.safe());
  expectWithinLimits(loop, c, robotAt(3.0));
}

TEST_F(NavigationFaults, BrakesForARobotStateThatIsNotFinite) {
  for (const auto kind : {planner::RobotKind::kUnicycle, planner::RobotKind::kDoubleIntegrator}) {
    NavigationLoopOptions o = testOptions();
    o.planner.robot.kind = kind;
    NavigationLoop loop(world_, &predictor_, o);
    ASSERT_EQ(loop.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), kGoal).status.action,
              CycleAction::kPlanned);
    planner::RobotState bad = robotAt(3.4);
    bad.vx_mps = kNaN;
    bad.v_mps = kNaN;
    const NavigationCycle c = loop.cycle({walker(1, 5.0, 3.4)}, bad, kGoal);
    EXPECT_EQ(c.status.names(), "bad_robot_state");
    EXPECT_EQ(c.status.action, CycleAction::kBraking);
    EXPECT_NE(c.status.message.find("not finite"), std::string::npos) << c.status.message;
    EXPECT_TRUE(c.plan.trajectory.empty());
    const VelocityCommand cmd = loop.commandAt(c.plan, 3.5);
    EXPECT_EQ(cmd.v_mps, 0.0);
    EXPECT_EQ(cmd.omega_rps, 0.0);
    EXPECT_EQ(loop.commandAt(c.plan, kNaN).v_mps, 0.0);
    const planner::RobotControl u = loop.controlAt(c.plan, kNaN, bad);
    EXPECT_TRUE(std::isfinite(u.u0) && std::isfinite(u.u1));
    expectWithinLimits(loop, c, bad);
    // Back to a finite state: the loop plans again.
    EXPECT_EQ(loop.cycle({walker(1, 5.0, 3.8)}, robotAt(3.8), kGoal).status.action,
              CycleAction::kPlanned);
  }
}

TEST_F(NavigationFaults, BrakesWhenTheRobotsClockRunsBackwards) {
  NavigationLoop loop(world_, &predictor_, testOptions());
  ASSERT_TRUE(loop.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), kGoal).status.ok());
  const NavigationCycle c = loop.cycle({walker(1, 5.0, 3.0)}, robotAt(2.0), kGoal);
  EXPECT_EQ(c.status.names(), "bad_robot_state");
  EXPECT_EQ(c.status.action, CycleAction::kBraking);
  EXPECT_NE(c.status.message.find("before the last cycle"), std::string::npos);
  // Full braking from 0.6 m/s at 1 m/s^2: standing after 0.6 s, never faster than before.
  ASSERT_GE(c.plan.trajectory.size(), 2u);
  for (std::size_t i = 1; i < c.plan.trajectory.size(); ++i)
    EXPECT_LE(c.plan.trajectory[i].speed(), c.plan.trajectory[i - 1].speed() + 1e-12);
  EXPECT_NEAR(c.plan.trajectory.back().speed(), 0.0, 1e-9);
  EXPECT_TRUE(std::isnan(c.plan.risk_joint));  // the loop's braking carries no bound
  expectWithinLimits(loop, c, robotAt(2.0));
}

TEST_F(NavigationFaults, BrakesForAGoalThatIsNotFinite) {
  NavigationLoop loop(world_, &predictor_, testOptions());
  const planner::PlanGoal bad{{kNaN, 3.0}, 0.3};
  const NavigationCycle c = loop.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), bad);
  EXPECT_EQ(c.status.names(), "bad_goal");
  EXPECT_EQ(c.status.action, CycleAction::kBraking);
  EXPECT_EQ(c.predictions.size(), 1u);
  expectWithinLimits(loop, c, robotAt(3.0));
}

/// The standing predictor until `good_calls` calls have passed, then a fault of the given kind.
class FaultyPredictor final : public prediction::Predictor {
 public:
  enum class Fault { kThrows, kThrowsStd, kNonFiniteClock, kAbsurdMean, kMissingAgent, kShort };
  FaultyPredictor(Fault fault, int good_calls) : fault_(fault), good_calls_(good_calls) {}
  std::string name() const override { return "faulty"; }
  std::vector<core::PredictedTrajectory> predict(const prediction::Observation& o) const override {
    auto out = standing_.predict(o);
    if (calls_++ < good_calls_) return out;
    switch (fault_) {
      case Fault::kThrows:
        throw Error("the model file is gone");
      case Fault::kThrowsStd:
        throw std::bad_alloc();
      case Fault::kNonFiniteClock:
        out[0].t0_s = kNaN;
        break;
      case Fault::kAbsurdMean:
        out[0].steps[4] = core::GaussianMixture2(
            core::Gaussian2(Eigen::Vector2d(1e300, 0.0), Eigen::Matrix2d::Identity()));
        break;
      case Fault::kMissingAgent:
        out.pop_back();
        break;
      case Fault::kShort:
        out[0].steps.pop_back();
        break;
    }
    return out;
  }

 private:
  Fault fault_;
  int good_calls_;
  mutable int calls_ = 0;
  StandingPredictor standing_;
};

TEST_F(NavigationFaults, ContinuesTheLastPlanThenBrakesWhenThePredictorFails) {
  using F = FaultyPredictor::Fault;
  for (const F fault : {F::kThrows, F::kThrowsStd, F::kNonFiniteClock, F::kAbsurdMean,
                        F::kMissingAgent, F::kShort}) {
    SCOPED_TRACE(static_cast<int>(fault));
    const FaultyPredictor predictor(fault, 1);
    NavigationLoop loop(world_, &predictor, testOptions());  // continue_s 0.8
    auto tracks = [](double t) {
      return std::vector<core::AgentTrack>{walker(1, 5.0, t), walker(2, 9.0, t)};
    };
    const NavigationCycle first = loop.cycle(tracks(3.0), robotAt(3.0), kGoal);
    ASSERT_EQ(first.status.action, CycleAction::kPlanned);
    ASSERT_TRUE(first.plan.safe());
    // 0.4 and 0.8 s after the last valid plan: its continuation.
    for (const double t : {3.4, 3.8}) {
      const NavigationCycle c = loop.cycle(tracks(t), robotAt(t), kGoal);
      EXPECT_EQ(c.status.names(), "predictor_failed");
      EXPECT_FALSE(c.status.message.empty());
      EXPECT_EQ(c.status.action, CycleAction::kContinued);
      EXPECT_TRUE(c.predictions.empty());
      ASSERT_EQ(c.plan.trajectory.size(), first.plan.trajectory.size());
      EXPECT_EQ(c.plan.trajectory.front().t_s, first.plan.trajectory.front().t_s);
      EXPECT_EQ(loop.commandAt(c.plan, t).v_mps, loop.commandAt(first.plan, t).v_mps);
      expectWithinLimits(loop, c, robotAt(t));
    }
    // 1.2 s after it: braking.
    const NavigationCycle late = loop.cycle(tracks(4.2), robotAt(4.2), kGoal);
    EXPECT_EQ(late.status.names(), "predictor_failed");
    EXPECT_EQ(late.status.action, CycleAction::kBraking);
    expectWithinLimits(loop, late, robotAt(4.2));
    EXPECT_EQ(loop.faultCycles(CycleFault::kPredictorFailed), 3u);
  }
}

TEST_F(NavigationFaults, BrakesAtOnceWhenThePredictorFailsWithoutContinuation) {
  const FaultyPredictor predictor(FaultyPredictor::Fault::kThrows, 1);
  NavigationLoopOptions o = testOptions();
  o.continue_s = 0.0;
  NavigationLoop loop(world_, &predictor, o);
  ASSERT_EQ(loop.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), kGoal).status.action,
            CycleAction::kPlanned);
  const NavigationCycle c = loop.cycle({walker(1, 5.0, 3.4)}, robotAt(3.4), kGoal);
  EXPECT_EQ(c.status.names(), "predictor_failed");
  EXPECT_NE(c.status.message.find("the model file is gone"), std::string::npos);
  EXPECT_EQ(c.status.action, CycleAction::kBraking);
  expectWithinLimits(loop, c, robotAt(3.4));
}

// A continued plan is charged on from where the last charge stopped, not again from its start:
// the promise of a drive that continued its plan is the plan's executed steps, once each.
TEST_F(NavigationFaults, ChargesAContinuedPlanOnce) {
  const FaultyPredictor predictor(FaultyPredictor::Fault::kThrows, 1);
  NavigationLoop loop(world_, &predictor, testOptions());
  // People near the robot's way: the plan carries risk in its first steps.
  auto tracks = [](double t) {
    return std::vector<core::AgentTrack>{walker(1, 2.5, t), walker(2, 3.5, t)};
  };
  const NavigationCycle first = loop.cycle(tracks(3.0), robotAt(3.0), kGoal);
  ASSERT_TRUE(first.plan.safe());
  const NavigationCycle c = loop.cycle(tracks(3.4), robotAt(3.4), kGoal);
  ASSERT_EQ(c.status.action, CycleAction::kContinued);
  loop.settle(3.8);
  // Steps beginning at 3.0, 3.2, 3.4 and 3.6 s were executed (0.2 s propagation steps).
  double executed = 0.0;
  for (std::size_t k = 0; k < 4 && k < first.plan.risk_per_step.size(); ++k)
    executed += first.plan.risk_per_step[k];
  ASSERT_GT(executed, 0.0);
  EXPECT_NEAR(loop.promised(), executed, 1e-12 * executed);
}

/// The standing predictor, after spending `burn_ms` of the thread's CPU time.
class SlowPredictor final : public prediction::Predictor {
 public:
  explicit SlowPredictor(double burn_ms) : burn_ms_(burn_ms) {}
  std::string name() const override { return "slow"; }
  std::vector<core::PredictedTrajectory> predict(const prediction::Observation& o) const override {
    const double c0 = core::threadCpuMs();
    volatile double x = 0.0;
    while (core::threadCpuMs() - c0 < burn_ms_) x = x + 1.0;
    return standing_.predict(o);
  }

 private:
  double burn_ms_;
  StandingPredictor standing_;
};

TEST_F(NavigationFaults, DoesNotPlanWhenThePredictionSpentTheBudget) {
  const SlowPredictor predictor(20.0);
  NavigationLoopOptions o = testOptions();
  o.cycle_budget_ms = 10.0;
  NavigationLoop loop(world_, &predictor, o);
  const NavigationCycle c = loop.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), kGoal);
  EXPECT_EQ(c.status.names(), "overrun");
  EXPECT_GE(c.prediction_ms, 10.0);
  EXPECT_EQ(c.status.action, CycleAction::kBraking);  // no earlier plan to continue
  EXPECT_EQ(c.plan.iterations, 0u);
  expectWithinLimits(loop, c, robotAt(3.0));
}

TEST_F(NavigationFaults, UsesAndFlagsAPlanThatEndsPastTheBudget) {
  // The prediction burns 5 ms and fits a budget of 13 ms with room for the resampling around it
  // (also under the sanitizers); the plan after it, 1500 iterations, does not (some 50 ms).
  const SlowPredictor predictor(5.0);
  NavigationLoopOptions o = testOptions();
  o.planner.iterations = 1500;
  o.cycle_budget_ms = 13.0;
  NavigationLoop loop(world_, &predictor, o);
  const NavigationCycle c = loop.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), kGoal);
  ASSERT_LT(c.prediction_ms, 13.0);
  EXPECT_GT(c.prediction_ms + c.plan.timings.total_ms, 13.0)
      << "prediction " << c.prediction_ms << " ms, plan " << c.plan.timings.total_ms << " ms";
  EXPECT_EQ(c.status.names(), "overrun");
  EXPECT_EQ(c.status.action, CycleAction::kPlanned);
  EXPECT_GT(c.plan.iterations, 0u);
  expectWithinLimits(loop, c, robotAt(3.0));
}

// A robot that knows its tracker's noise widens every prediction by what two noisy samples 0.4 s
// apart carry into an extrapolation r steps ahead: sigma^2 (1 + (1 + r)^2 + r^2) / 2 per axis.
TEST_F(NavigationFaults, InflatesThePredictionsByTheTrackersNoise) {
  NavigationLoopOptions o = testOptions();
  NavigationLoop plain(world_, &predictor_, o);
  o.track_noise_m = 0.2;
  NavigationLoop inflated(world_, &predictor_, o);
  const auto a = plain.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), kGoal);
  const auto b = inflated.cycle({walker(1, 5.0, 3.0)}, robotAt(3.0), kGoal);
  ASSERT_EQ(a.predictions.size(), 1u);
  ASSERT_EQ(b.predictions.size(), 1u);
  for (std::size_t k = 0; k < a.predictions[0].steps.size(); ++k) {
    const double r = k + 1.0;
    const Eigen::Matrix2d d =
        b.predictions[0].steps[k].top().cov() - a.predictions[0].steps[k].top().cov();
    const double want = 0.5 * 0.04 * (1.0 + (1.0 + r) * (1.0 + r) + r * r);
    EXPECT_NEAR(d(0, 0), want, 1e-12);
    EXPECT_NEAR(d(1, 1), want, 1e-12);
    EXPECT_NEAR(d(0, 1), 0.0, 1e-15);
    EXPECT_EQ(b.predictions[0].steps[k].top().mean(), a.predictions[0].steps[k].top().mean());
  }
}

TEST(NavigationLoopOptions, RejectsBadFaultOptions) {
  NavigationLoopOptions o;
  EXPECT_EQ(o.validate(), "");
  o.off_map_m = -1.0;
  EXPECT_NE(o.validate().find("off-map"), std::string::npos);
  o = {};
  o.cycle_budget_ms = kNaN;
  EXPECT_NE(o.validate().find("cycle budget"), std::string::npos);
  o = {};
  o.continue_s = -0.1;
  EXPECT_NE(o.validate().find("continuation"), std::string::npos);
  o = {};
  o.track_noise_m = -0.1;
  EXPECT_NE(o.validate().find("inflate"), std::string::npos);
}

}  // namespace
}  // namespace covnav::navigation
