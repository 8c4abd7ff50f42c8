#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "covnav/planner/appearance_map.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/planner/robot_model.h"

/// The planner's vocabulary: where to go (PlanGoal), how to plan (PlannerOptions) and what a
/// plan is (PlanResult, PlanStatus, PlanTimings), apart from the planner that makes plans
/// (risk_aware_planner.h), so that its parts and its users can name them without it.
namespace covnav::planner {

/// Where the robot should go: a disc around a point.
struct PlanGoal {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double tolerance_m = 0.3;  ///< reached when the robot centre is this close
};

/// A cost on coming close to the predicted means of the people (PlannerOptions::proximity).
struct ProximityOptions {
  double weight_s = 0.0;  ///< seconds of cost per second spent at contact distance of one mean
  double range_m = 0.3;   ///< the decay length of the cost with the gap
};

/// Configuration of RiskAwarePlanner::plan(). Defaults are the documented product settings
/// (docs/planner.md).
struct PlannerOptions {
  RobotOptions robot;
  /// How predictions become risk (chance constraints, or the mean-plus-margin baseline) and the
  /// pedestrian radius and speed bound behind the continuous-time guarantee. Default: chance
  /// constraints with the shared-draw chain over time (plannerRiskDefaults(); since session 12,
  /// before it Boole's `any`: docs/planner.md, "Defaults").
  CrowdRiskOptions risk = plannerRiskDefaults();
  /// The promise: P(any collision with any pedestrian along the plan, over its horizon) <= delta,
  /// in (0, 1). Ignored (no probabilistic promise) by the margin risk model, which rejects any
  /// state whose inflated disc touches a predicted mean.
  double delta = 0.05;
  /// The plan covers [start, start + horizon_s], cut to where every prediction ends. 2.4 s since
  /// session 12 (4.8 s before; docs/planner.md, "Defaults").
  double horizon_s = 2.4;
  std::string algorithm = "sst";  ///< sst | rrt | kpiece
  /// Budget for search and refinement together, milliseconds (> 0), on the wall clock or, with
  /// cpu_time_budget, on the planning thread's CPU clock. Ignored when iterations > 0.
  double deadline_ms = 50.0;
  /// Measure deadline_ms (and every timing of the result) in the calling thread's CPU time: the
  /// time a dedicated core would have given, so that other processes on a shared machine (two
  /// closed-loop jobs on two cores, a benchmark beside a build) do not change the results.
  bool cpu_time_budget = false;
  /// When > 0, the search stops after this many planner iterations instead of at the deadline,
  /// and refinement after refine_iterations Ceres iterations: results are then deterministic
  /// given (seed, sequence of calls in the process).
  std::size_t iterations = 0;
  bool refine = true;                ///< run the Ceres refinement on the found trajectory
  double refine_fraction = 0.3;      ///< share of the deadline kept for refinement
  int refine_iterations = 30;        ///< Ceres iteration cap
  double propagation_step_s = 0.2;   ///< one checked interval of the chance constraint
  double integration_step_s = 0.05;  ///< RK4 sub-step inside a propagation step
  unsigned min_control_steps = 1;    ///< shortest control duration, in propagation steps
  unsigned max_control_steps = 10;   ///< longest control duration, in propagation steps
  /// w of the objective, seconds per unit of probability (10 since session 12, 100 before;
  /// docs/planner.md, "Defaults").
  double risk_weight = 10.0;
  double effort_weight = 0.1;  ///< weight of the normalized control effort
  double goal_bias = 0.1;      ///< share of samples drawn in the goal region
  /// Hysteresis of a receding-horizon loop, seconds of objective (>= 0): the previous plan's
  /// continuation (plan()'s `previous`) is ranked as if this much cheaper, so the robot switches
  /// to another plan only when that one is better by more than this.
  double commitment_s = 0.0;
  /// The local choices of a crossing as candidates (issue 32, step 2; what a sampling MPC
  /// enumerates): 15 more candidates that hold a constant (speed, yaw rate), speeds 0.4, 0.8,
  /// 1.2 m/s x yaw rates 0, +-0.6, +-1.2 rad/s, for the first arc_candidates_s seconds, then head
  /// for the goal as the other candidates do. 0 (default): none.
  double arc_candidates_s = 0.0;
  /// The cost-to-go of the objective and of the candidates: true (default) measures the distance
  /// to the goal along the shortest path that keeps the robot clear of the static map (a grid
  /// navigation function, built once per world and goal by each planner instance), and the
  /// candidates follow that path; false: the straight-line distance (the planner before session
  /// 11, which orbits goals that lie behind an obstacle).
  bool geodesic_cost_to_go = true;
  /// Risk bounded where the robot commits (issue 32): when > 0, the chance constraint binds the
  /// plan's first commit_s seconds (rounded up to whole propagation steps: the segment a
  /// receding-horizon loop executes before it plans again) plus braking at full deceleration
  /// from that segment's end until the horizon (the contingency), and risk_joint is that bound;
  /// the rest of the plan's risk enters only the cost (risk_weight). 0 (default): the whole
  /// horizon within delta.
  double commit_s = 0.0;
  /// The promise of what a receding-horizon loop executes (issue 32, step 3): when > 0, the
  /// plan's first executed_s seconds (rounded up to whole propagation steps: the part executed
  /// before the next plan) must stay within executed_delta, and the whole horizon within delta
  /// as always; executed_delta <= delta. The navigation loop with a per-drive budget holds this
  /// part to the cycle's allocation, which is what it charges, and the whole plan to a larger
  /// delta (NavigationLoopOptions::budget_plan_delta). 0 (default): off, the whole plan within
  /// delta only.
  double executed_delta = 0.0;
  double executed_s = 0.4;  ///< the executed part's span, s, in (0, horizon]
  /// People who may appear (issue 32, step 5): the cost of the expected number of appearances
  /// within reach, given an AppearanceMap to plan(); off by default (weight 0).
  AppearanceOptions appearance;
  /// Keeping clear of the predicted people (issue 32; what the sampling MPC's proximity cost
  /// does): the cost adds proximity.weight_s x the integral over the plan of the sum over agents
  /// of exp(-gap / range_m), gap the distance from the robot to the agent's predicted mean minus
  /// both radii (0 inside). Off by default (weight 0).
  ProximityOptions proximity;
  /// OMPL's random seed, process-wide: applied once, by the first plan() of the process
  /// (OMPL fixes it when its first generator is created). 0 leaves OMPL's own seed.
  std::uint32_t seed = 1;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The outcome of one plan() call.
enum class PlanStatus {
  kSolved,       ///< reaches the goal, or the horizon, with risk_joint <= delta
  kApproximate,  ///< within delta but ends short of both goal and horizon (best progress)
  kTimeout,      ///< the deadline passed before the search could start; braking returned
  /// No trajectory within delta, and braking is not within delta either: the manoeuvre of least
  /// risk bound among braking and short escapes in 12 directions is returned (risk_joint > delta).
  kInfeasible,
  kInvalidStart,  ///< the start is outside the map, in a static obstacle or not finite
  kFallback,      ///< no trajectory to goal or horizon found; braking (within delta) returned
};
/// "solved", "approximate", "timeout", "infeasible", "invalid_start", "fallback".
std::string planStatusName(PlanStatus status);

/// Timings of one plan() call, milliseconds, on the budget's clock (wall, or the thread's CPU
/// time with PlannerOptions::cpu_time_budget); wall_total_ms is always wall-clock.
struct PlanTimings {
  double setup_ms = 0.0;
  double search_ms = 0.0;
  double first_solution_ms = -1.0;  ///< from the start of plan(); -1 when none was found
  double refine_ms = 0.0;
  double total_ms = 0.0;
  double wall_total_ms = 0.0;
};

/// A planned trajectory and what it promises, in the style of collision::PlanRisk.
struct PlanResult {
  PlanStatus status = PlanStatus::kInfeasible;
  std::string message;
  double delta = 0.0;  ///< the bound the plan was made under
  /// States at every propagation step from the start (the first entry is the start state).
  std::vector<RobotState> trajectory;
  /// controls[i] is held from trajectory[i] to trajectory[i + 1].
  std::vector<RobotControl> controls;
  /// Continuous-time upper bound of the collision probability over the plan: the sum of
  /// risk_per_step, clamped to 1 (Boole over agents; over time the chain or Boole bound that
  /// risk_temporal names, see CrowdRisk). Also set for fallback and infeasible results. With
  /// PlannerOptions::commit_s > 0: the committed segment's steps plus braking from its end.
  double risk_joint = 0.0;
  /// What each propagation interval adds to the bound (with shared-draw: the chain term).
  std::vector<double> risk_per_step;
  std::string risk_model = "chance";  ///< CrowdRiskOptions::modelName()
  std::string risk_temporal = "any";  ///< CrowdRiskOptions::temporalName()
  /// The largest per-instant disc probability at the interval midpoints (no inflation): a lower
  /// estimate of the plan's collision probability, next to the upper bound risk_joint.
  double risk_estimate = 0.0;
  double cost_before_refinement = 0.0;  ///< the search's trajectory under the objective
  double cost_after = 0.0;              ///< the returned trajectory under the same objective
  bool refined = false;                 ///< the refined trajectory was kept
  /// The search's trajectory before refinement (equal to trajectory when not refined).
  std::vector<RobotState> trajectory_before_refinement;
  PlanTimings timings;
  std::size_t iterations = 0;  ///< planner iterations run
  /// True when status is solved or approximate: a trajectory within delta.
  bool safe() const { return status == PlanStatus::kSolved || status == PlanStatus::kApproximate; }
};

/// The plan result as JSON (the field names of PlanResult; status by planStatusName).
std::string planResultToJson(const PlanResult& result);

}  // namespace covnav::planner
