// One promise per drive: the budget's allocation rule (navigation::RiskBudget) and the loop that
// spends it (NavigationLoop with NavigationLoopOptions::risk_budget).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/standing_predictor.h"
#include "covnav/core/error.h"
#include "covnav/navigation/navigation_loop.h"
#include "covnav/navigation/risk_budget.h"

namespace covnav::navigation {
namespace {

TEST(RiskBudget, SpreadsTheBudgetOverTheLeastTimeTheDriveCanStillTake) {
  RiskBudget b(0.05, 1.0);
  EXPECT_DOUBLE_EQ(b.allocation(2.4, 24.0), 0.05 * 0.1);
  EXPECT_DOUBLE_EQ(b.allocation(2.4, 1.0), 0.05);  // the last plan may use all that is left
  EXPECT_DOUBLE_EQ(b.allocation(2.4, std::numeric_limits<double>::infinity()), 0.0);
  RiskBudget fast(0.05, 2.0);
  EXPECT_DOUBLE_EQ(fast.allocation(2.4, 24.0), 0.05 * 0.2);
  // The default: all that is left, for any drive shorter than 100 horizons.
  RiskBudget all(0.05);
  EXPECT_DOUBLE_EQ(all.pace(), RiskBudget::kDefaultPace);
  EXPECT_DOUBLE_EQ(all.allocation(2.4, 24.0), 0.05);
  EXPECT_DOUBLE_EQ(all.allocation(2.4, 480.0), 0.05 * 0.5);
  b.charge(0.01, 0.02);
  EXPECT_DOUBLE_EQ(b.left(), 0.04);
  EXPECT_DOUBLE_EQ(b.allocation(2.4, 4.8), 0.02);
}

// The property the allocation is built for: whatever the drive (horizons, remaining times,
// charges at most their allocations), the charges never sum to more than the budget, and no
// allocation exceeds what is left.
TEST(RiskBudget, NeverPromisesMoreThanTheBudgetWhenEveryCycleKeepsItsAllocation) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int drive = 0; drive < 2000; ++drive) {
    const double budget = 0.001 + 0.5 * u(rng);
    RiskBudget b(budget, 0.25 + 4.0 * u(rng));
    double remaining = 60.0 * u(rng);
    const int cycles = 1 + static_cast<int>(200 * u(rng));
    double sum = 0.0;
    for (int k = 0; k < cycles; ++k) {
      const double horizon = 0.4 + 4.4 * u(rng);
      const double a = b.allocation(horizon, remaining);
      ASSERT_GE(a, 0.0);
      ASSERT_LE(a, b.left() + 1e-15);
      ASSERT_GE(b.plannerDelta(a), a);
      // Some cycles spend all of their allocation, others part of it or nothing.
      const double r = u(rng);
      const double spend = r < 0.3 ? a : (r < 0.5 ? 0.0 : a * u(rng));
      b.charge(spend, a);
      sum += spend;
      remaining = std::max(0.0, remaining - 0.4 * u(rng) * 2.0);
    }
    EXPECT_EQ(b.overCycles(), 0u);
    EXPECT_LE(sum, budget * (1.0 + 1e-9));
    EXPECT_NEAR(b.spentWithin(), sum, 1e-12);
    EXPECT_GE(b.left(), 0.0);
  }
}

TEST(RiskBudget, AChargeOverItsAllocationIsRecordedApartAndTheBrokenDrivePlansAtDPerPlan) {
  RiskBudget b(0.05);
  const double a = b.allocation(2.4, 10.0);
  EXPECT_FALSE(b.broken());
  b.charge(0.2, a);  // an escape over delta
  EXPECT_TRUE(b.broken());
  EXPECT_EQ(b.overCycles(), 1u);
  EXPECT_DOUBLE_EQ(b.spentOver(), 0.2);
  EXPECT_DOUBLE_EQ(b.spentWithin(), 0.0);
  EXPECT_DOUBLE_EQ(b.left(), 0.0);
  EXPECT_DOUBLE_EQ(b.allocation(2.4, 10.0), 0.0);
  // The promise is broken: the rest of the drive plans at D per plan, not at the floor.
  EXPECT_DOUBLE_EQ(b.plannerDelta(0.0), 0.05);
  b.charge(0.0, 0.0);  // nothing spent is within any allocation
  EXPECT_EQ(b.overCycles(), 1u);
  EXPECT_EQ(b.cycles(), 2u);
}

TEST(RiskBudget, ADriveThatSpentItsBudgetWithinItsAllocationsPlansAtTheFloor) {
  RiskBudget b(0.05);
  b.charge(0.05, b.allocation(2.4, 1.0));  // the last plan spent all that was left, within it
  EXPECT_FALSE(b.broken());
  EXPECT_EQ(b.overCycles(), 0u);
  EXPECT_DOUBLE_EQ(b.left(), 0.0);
  EXPECT_DOUBLE_EQ(b.plannerDelta(b.allocation(2.4, 1.0)), RiskBudget::floorShare() * 0.05);
}

TEST(RiskBudget, RejectsWhatIsNotABudget) {
  EXPECT_THROW(RiskBudget(0.0), Error);
  EXPECT_THROW(RiskBudget(1.0), Error);
  EXPECT_THROW(RiskBudget(std::nan("")), Error);
  EXPECT_THROW(RiskBudget(0.05, 0.0), Error);
  EXPECT_THROW(RiskBudget(0.05, std::nan("")), Error);
  RiskBudget b(0.05);
  EXPECT_THROW(b.allocation(0.0, 1.0), Error);
  EXPECT_THROW(b.allocation(2.4, -1.0), Error);
  EXPECT_THROW(b.allocation(2.4, std::nan("")), Error);
  EXPECT_THROW(b.charge(-1e-3, 0.01), Error);
  EXPECT_THROW(b.charge(std::nan(""), 0.01), Error);
  EXPECT_EQ(b.cycles(), 0u);
}

using test::StandingPredictor;

core::AgentTrack standingTrack(int id, double t1, const Eigen::Vector2d& p) {
  core::AgentTrack a;
  a.id = id;
  for (double t = 0.0; t <= t1 + 1e-9; t += 0.4) a.append(t, p);
  return a;
}

// The loop spends the budget: each plan is made under its cycle's allocation, what was executed
// is charged once, and the drive's promise (the charges summed) stays within the budget while no
// cycle exceeds its allocation.
// With a plan delta the whole plan is held to it (or to the allocation, if larger) and its
// executed part to the allocation itself, so no cycle within its plan's delta charges more than
// its allocation.
void driveWithABudget(double budget_plan_delta, const std::vector<Eigen::Vector2d>& others = {}) {
  SCOPED_TRACE(budget_plan_delta);
  const planner::PlanningWorld world({0.0, 0.0}, {12.0, 6.0}, {});
  const StandingPredictor predictor;
  NavigationLoopOptions o;
  o.planner.iterations = 200;
  o.planner.refine = false;
  o.risk_budget = 0.05;
  o.budget_plan_delta = budget_plan_delta;
  NavigationLoop loop(world, &predictor, o);
  ASSERT_NE(loop.budget(), nullptr);
  planner::RobotState robot;
  robot.x_m = 1.0;
  robot.y_m = 3.0;
  const planner::PlanGoal goal{{11.0, 3.0}, 0.3};
  double charged = 0.0, last_allocation = 0.0;
  for (int k = 0; k < 12; ++k) {
    robot.t_s = 3.0 + 0.4 * k;
    // People standing near the line the robot drives: every plan carries some risk.
    std::vector<core::AgentTrack> tracks = {standingTrack(1, robot.t_s, {5.0, 3.9}),
                                            standingTrack(2, robot.t_s, {8.0, 2.0})};
    for (std::size_t j = 0; j < others.size(); ++j)
      tracks.push_back(standingTrack(static_cast<int>(3 + j), robot.t_s, others[j]));
    const double left_before = loop.budget()->left();
    charged = loop.promised();
    const NavigationCycle c = loop.cycle(tracks, robot, goal);
    ASSERT_TRUE(std::isfinite(c.allocation));
    EXPECT_LE(c.allocation, left_before + 1e-15);
    const double executed_delta = loop.budget()->plannerDelta(c.allocation);
    EXPECT_DOUBLE_EQ(c.plan.delta, std::max(executed_delta, budget_plan_delta));
    if (c.plan.safe()) {
      EXPECT_LE(c.plan.risk_joint, c.plan.delta * (1.0 + 1e-9));
      // The executed part: the steps of the first 0.4 s (one step for a plan that ends sooner).
      double executed = 0.0;
      for (std::size_t s = 0; s < std::min<std::size_t>(2, c.plan.risk_per_step.size()); ++s)
        executed += c.plan.risk_per_step[s];
      EXPECT_LE(executed, executed_delta * (1.0 + 1e-9));
    }
    const bool broken_before = loop.budget()->broken();
    last_allocation = c.allocation;
    // Drive the plan for one period (its state 0.4 s on) and settle what was executed.
    const std::size_t i = std::min<std::size_t>(c.plan.trajectory.size() - 1, 2);
    robot = c.plan.trajectory[i];
    const double spent = loop.settle(robot.t_s);
    EXPECT_GE(spent, 0.0);
    // A plan within its delta charges at most its allocation (unless it was made at the floor,
    // or after the drive broke its promise).
    if (c.plan.safe() && !broken_before && c.allocation >= RiskBudget::floorShare() * o.risk_budget)
      EXPECT_LE(spent, c.allocation * (1.0 + 1e-9));
    EXPECT_EQ(loop.settle(robot.t_s), 0.0);  // once only
    EXPECT_NEAR(loop.promised(), charged + spent, 1e-15);
  }
  if (others.empty()) EXPECT_GT(last_allocation, 0.0);  // the open scene leaves some budget
  EXPECT_GT(loop.promised(), 0.0);
  EXPECT_EQ(loop.budget()->cycles(), 12u);
  EXPECT_NEAR(loop.budget()->spent(), loop.promised(), 1e-15);
  if (loop.budget()->overCycles() == 0) {
    EXPECT_LE(loop.promised(), 0.05 * (1.0 + 1e-9));
  }
  EXPECT_THROW(loop.settle(robot.t_s, -1.0), Error);
}

TEST(NavigationLoop, SpendsARiskBudgetPerDriveOverItsCycles) { driveWithABudget(0.0); }

TEST(NavigationLoop, APlanDeltaLoosensTheWholePlanButNotWhatIsCharged) {
  // Someone close to the robot's way: passing them, the executed part is what binds.
  driveWithABudget(0.3, {{3.5, 3.5}});
  NavigationLoopOptions o;
  o.budget_plan_delta = -0.1;
  EXPECT_NE(o.validate().find("plan delta"), std::string::npos);
  o.budget_plan_delta = 1.0;
  EXPECT_NE(o.validate().find("plan delta"), std::string::npos);
  o.budget_plan_delta = 0.0;
  EXPECT_EQ(o.validate(), "");
  o.budget_plan_delta = 0.5;
  EXPECT_EQ(o.validate(), "");
}

TEST(NavigationLoop, ARiskBudgetNeedsTheChanceModelAndABudgetBelowOne) {
  const planner::PlanningWorld world({0.0, 0.0}, {10.0, 10.0}, {});
  NavigationLoopOptions o;
  o.risk_budget = 1.0;
  EXPECT_NE(o.validate().find("risk budget"), std::string::npos);
  o.risk_budget = 0.05;
  o.planner.risk.parseModel("margin:0.3");
  EXPECT_NE(o.validate().find("chance"), std::string::npos);
  EXPECT_THROW(NavigationLoop(world, static_cast<const prediction::Predictor*>(nullptr), o), Error);
  o.planner.risk.parseModel("chance");
  o.budget_pace = 0.0;
  EXPECT_NE(o.validate().find("pace"), std::string::npos);
  o.budget_pace = 1.0;
  EXPECT_EQ(o.validate(), "");
}

}  // namespace
}  // namespace covnav::navigation
