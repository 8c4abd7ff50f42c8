#pragma once
// Private OMPL adapters of the risk-aware planner: the compound state space with time, risk spent
// and effort spent as components, the propagator that adds each step's continuous-time risk, the
// validity checker that enforces the chance constraint, the objective and the goal.

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "budget_clock.h"
#include "covnav/planner/appearance_map.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/planner/goal_distance.h"
#include "covnav/planner/plan_types.h"
#include "covnav/planner/planning_world.h"
#include "covnav/planner/robot_model.h"

namespace covnav::planner::detail {

/// Risk component value that marks a state as invalid (a static collision inside a step).
constexpr double kInvalidRisk = 2.0;
/// FullState::contingency when there is none (above any delta).
constexpr double kNoContingency = 10.0;

/// A planner state in plain numbers.
struct FullState {
  RobotState robot;
  double risk = 0.0;    ///< risk spent since the plan's start (Boole sum of interval bounds)
  double effort = 0.0;  ///< integral of the normalized squared controls, seconds
  RiskEvent last;       ///< the last checked interval's event (the shared-draw chain's memory)
  /// Commit mode: the risk up to the committed segment's end plus braking from there, set when a
  /// step ends there (kNoContingency before, or when braking touches the static map).
  double contingency = kNoContingency;
  /// A step left the map or touched a static obstacle (risk is then kInvalidRisk). Kept apart
  /// from the risk so that a rollout whose Boole sum exceeds kInvalidRisk is not taken for one
  /// that hit a wall; in an OMPL state it is read back from the risk (readState).
  bool blocked = false;
};

/// Everything one plan() call shares between the adapters.
struct Problem {
  const PlannerOptions* options = nullptr;
  const PlanningWorld* world = nullptr;
  const CrowdRisk* risk = nullptr;
  PlanGoal goal;
  double t_start = 0.0;
  double t_end = 0.0;  ///< the plan's horizon end
  /// PlannerOptions::commit_s > 0: the end of the committed segment (whole propagation steps
  /// after the start); the chance constraint binds up to it, plus braking from the state there.
  /// +infinity otherwise (the whole horizon is constrained).
  double t_commit = std::numeric_limits<double>::infinity();
  /// PlannerOptions::executed_delta > 0: the end of the executed part (whole propagation steps
  /// after the start), whose states must keep their risk within executed_delta; -infinity
  /// otherwise (no state is held to it).
  double t_executed = -std::numeric_limits<double>::infinity();
  const BudgetClock* clock = nullptr;  ///< the deadline's clock, started with plan()
  /// The cost-to-go around the static map; null: the straight-line distance.
  const GoalDistance* goal_distance = nullptr;
  /// Where people appeared (PlannerOptions::appearance weighs it); null: none known.
  const AppearanceMap* appearances = nullptr;
  mutable std::atomic<double> first_solution_ms{-1.0};

  /// The cost-to-go distance from p to the goal point, metres (geodesic with goal_distance).
  double toGoal(const Eigen::Vector2d& p_m) const {
    return goal_distance != nullptr ? goal_distance->metres(p_m) : (p_m - goal.position_m).norm();
  }

  /// Points at everything and sets the horizon: [start time, min(start + horizon, the
  /// predictions' end)].
  Problem(const PlannerOptions& opt, const PlanningWorld& w, const CrowdRisk& crowd,
          const PlanGoal& g, double start_s, const BudgetClock& c)
      : options(&opt),
        world(&w),
        risk(&crowd),
        goal(g),
        t_start(start_s),
        t_end(std::min(start_s + opt.horizon_s, crowd.horizonEnd())),
        clock(&c) {
    if (opt.commit_s > 0.0)
      t_commit = start_s +
                 opt.propagation_step_s * std::ceil(opt.commit_s / opt.propagation_step_s - 1e-9);
    if (opt.executed_delta > 0.0)
      t_executed = start_s + opt.propagation_step_s *
                                 std::ceil(opt.executed_s / opt.propagation_step_s - 1e-9);
  }
  /// Whether risk bounds past the committed segment are capped (commit mode): only the cost
  /// sees them, and a capped sum stays below the blocked marker kInvalidRisk.
  bool committing() const { return std::isfinite(t_commit); }
};

/// Builds the compound state space (unicycle: SE2 + v + t + (risk, effort, last event t, x, y,
/// radius); double integrator: R2 + R2 velocity + t + the same six) with bounds from the map and
/// the horizon, and the (x, y) default projection KPIECE1 needs.
ompl::base::StateSpacePtr makeStateSpace(const Problem& problem);
/// OMPL's seed and log level are process-wide; the seed only takes effect before OMPL's first
/// generator exists, so the first call's seed is applied, once per process.
void initOmplOnce(std::uint32_t seed);

/// The control space information of a problem: makeStateSpace's space, (a, omega) or (ax, ay)
/// controls within the robot's limits, the RiskPropagator and the ChanceConstraintChecker.
ompl::control::SpaceInformationPtr makeSpaceInformation(const Problem& problem);
/// The start state, GoalOrHorizon and RiskTimeObjective.
ompl::base::ProblemDefinitionPtr makeProblemDefinition(const ompl::control::SpaceInformationPtr& si,
                                                       const Problem& problem,
                                                       const FullState& start);
/// SST, RRT or KPIECE1 (by PlannerOptions::algorithm name) with covnav's settings.
ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::control::SpaceInformationPtr& si,
                                   const PlannerOptions& opt);
void readState(const RobotOptions& robot, const ompl::base::State* s, FullState* out);
void writeState(const RobotOptions& robot, const FullState& in, ompl::base::State* s);

/// The risk and static check of one propagation step: from `from` under `u` for duration_s.
/// Returns the state after the step with the interval's risk added (kInvalidRisk on a static
/// collision or on leaving the map) and, if not null, the interval's risk bound and estimate.
FullState stepState(const Problem& problem, const FullState& from, const RobotControl& u,
                    double duration_s, double* interval_risk = nullptr,
                    double* instant_estimate = nullptr);

/// Whether a state satisfies bounds, static clearance and the chance constraint (in commit mode:
/// risk within delta up to the committed segment's end, and past it a contingency within delta
/// from there: braking (FullState::contingency) or the plan's own rest (its whole risk)).
bool stateValid(const Problem& problem, const FullState& s);

/// The expected number of pedestrians who appear within reach of the robot while it moves from a
/// to b (AppearanceMap::rate at the midpoint, the reach at the faster end's speed, times the
/// time between them); 0 without a map or with PlannerOptions::appearance.weight_s == 0. A cost
/// only, never part of the promise.
double appearanceExposure(const Problem& problem, const RobotState& a, const RobotState& b);
/// The proximity integral of a motion from a to b (PlannerOptions::proximity): its duration
/// within the horizon times the sum over agents of exp(-gap / range) at its midpoint; 0 when the
/// weight is 0.
double proximityExposure(const Problem& problem, const RobotState& a, const RobotState& b);

/// Commit mode's contingency: the Boole sum of the bounds of braking at full deceleration from s
/// until the robot stands (or the horizon ends); +infinity when that touches the static map.
double brakingRiskFrom(const Problem& problem, const FullState& s);

class RiskPropagator final : public ompl::control::StatePropagator {
 public:
  RiskPropagator(const ompl::control::SpaceInformationPtr& si, const Problem& problem)
      : ompl::control::StatePropagator(si), problem_(problem) {}
  void propagate(const ompl::base::State* state, const ompl::control::Control* control,
                 double duration, ompl::base::State* result) const override;
  bool canPropagateBackward() const override { return false; }

 private:
  const Problem& problem_;
};

class ChanceConstraintChecker final : public ompl::base::StateValidityChecker {
 public:
  ChanceConstraintChecker(const ompl::base::SpaceInformationPtr& si, const Problem& problem)
      : ompl::base::StateValidityChecker(si), problem_(problem) {}
  bool isValid(const ompl::base::State* state) const override;

 private:
  const Problem& problem_;
};

/// motionCost(s1, s2) = w (risk2 - risk1) + (t2 - t1) + w_e (effort2 - effort1) + h(s2) - h(s1)
/// + w_a appearanceExposure(s1, s2),
/// h = Problem::toGoal / v_max (the shortest clear path's length, or the straight line): never
/// negative up to the grid's interpolation (clamped at 0), since the robot cannot gain more than
/// v_max (t2 - t1) on the goal.
class RiskTimeObjective final : public ompl::base::OptimizationObjective {
 public:
  RiskTimeObjective(const ompl::base::SpaceInformationPtr& si, const Problem& problem);
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;

 private:
  double potential(const FullState& s) const;
  const Problem& problem_;
};

/// Reached: within the goal tolerance, or at the horizon end.
class GoalOrHorizon final : public ompl::base::GoalSampleableRegion {
 public:
  GoalOrHorizon(const ompl::base::SpaceInformationPtr& si, const Problem& problem);
  bool isSatisfied(const ompl::base::State* st) const override;
  bool isSatisfied(const ompl::base::State* st, double* distance) const override;
  double distanceGoal(const ompl::base::State* st) const override;
  void sampleGoal(ompl::base::State* st) const override;
  unsigned int maxSampleCount() const override { return 1000000u; }

 private:
  const Problem& problem_;
  mutable ompl::RNG rng_;
};

}  // namespace covnav::planner::detail
