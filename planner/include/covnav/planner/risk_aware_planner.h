#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "covnav/core/predicted_trajectory.h"
#include "covnav/planner/appearance_map.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/planner/plan_types.h"
#include "covnav/planner/planning_world.h"
#include "covnav/planner/robot_model.h"

namespace covnav::planner {

class GoalDistance;

/// Risk-aware kinodynamic planner: a small library of goal-directed candidate rollouts (via
/// points beside the straight line times three speeds), then OMPL control-based search (SST by
/// default; Littlefield and Bekris, "Asymptotically optimal sampling-based kinodynamic planning",
/// IJRR 2016) over the state (x, y, heading or velocity, speed, time, risk spent, effort spent),
/// with the collision risk of every propagation step (CrowdRisk::intervalRisk, a continuous-time
/// upper bound) added to the state by the propagator, so that the validity checker rejects every
/// state whose risk spent exceeds delta: no path over delta survives in the tree, whatever the
/// planner prunes. A Ceres refinement of the controls then trades progress, effort and smoothness
/// against a Mahalanobis barrier to each pedestrian and the static clearance; its result is
/// re-propagated and re-checked exactly and kept only when valid and cheaper.
///
/// Promises over replans: each plan bounds the collision probability over its own horizon; a
/// robot that executes the first part of each of several plans runs at most the sum of the
/// executed parts' bounds (the closed loop reports that union).
///
/// Thread safety: one instance per thread; distinct instances may plan concurrently (they share
/// only OMPL's process-wide seed, set once).
class RiskAwarePlanner final {
 public:
  RiskAwarePlanner() = default;
  RiskAwarePlanner(const RiskAwarePlanner&) = delete;
  RiskAwarePlanner& operator=(const RiskAwarePlanner&) = delete;

  /// Plans from `start` (its t_s is the plan's start time on the predictions' clock). Throws
  /// covnav::Error only for invalid options or predictions; every planning outcome is a status.
  ///
  /// `previous`, when given, is the plan being executed (a receding-horizon loop's last one):
  /// its controls from start.t_s on, then braking to the horizon, are re-propagated from `start`
  /// under the new predictions and checked like every candidate, so a plan that still holds is
  /// never lost to a search that missed it, and, when nothing holds, its remainder is one of the
  /// least-risk manoeuvres. A plan whose time span does not contain start.t_s is ignored.
  ///
  /// `appearances`, when given, is where people appeared in this place so far: with
  /// PlannerOptions::appearance.weight_s > 0 the cost adds that weight times the expected number
  /// of appearances within reach along the plan (docs/planner.md, "People who appear").
  PlanResult plan(const RobotState& start, const PlanGoal& goal,
                  const std::vector<core::PredictedTrajectory>& predictions,
                  const PlanningWorld& world, const PlannerOptions& options,
                  const PlanResult* previous = nullptr,
                  const AppearanceMap* appearances = nullptr) const;

  /// The known algorithm names.
  static const std::vector<std::string>& algorithms();
  /// Empty when `name` is one of algorithms(), else "unknown planner 'NAME' (known: sst, rrt,
  /// kpiece)": the one message every option check gives.
  static std::string unknownAlgorithm(const std::string& name);

 private:
  /// The cost-to-go field of the last goal planned to (PlannerOptions::geodesic_cost_to_go).
  mutable std::shared_ptr<const GoalDistance> goal_distance_;
};

/// Restarts OMPL's process-wide stream of generator seeds at `seed` (0 is taken as 1), so that
/// the plan() calls that follow draw the same random numbers as after any other restart with
/// the same seed, whatever ran before in the process. In iteration-budget mode a sequence of
/// plans (a closed-loop episode) then replays identically, alone or after other episodes. Not
/// safe while another thread is inside plan().
void restartRandomSeed(std::uint32_t seed);

/// The objective the planner minimizes, evaluated on a trajectory: risk_weight * risk_joint +
/// duration + effort_weight * effort + (distance to goal at the end) / v_max, with the
/// straight-line distance (PlanResult's cost_before_refinement and cost_after use the plan's own
/// cost-to-go, geodesic by default: PlannerOptions::geodesic_cost_to_go).
double trajectoryCost(const std::vector<RobotState>& trajectory,
                      const std::vector<RobotControl>& controls, double risk_joint,
                      const PlanGoal& goal, const PlannerOptions& options);

/// What writeOmplBenchmarkLog runs.
struct OmplBenchmarkRequest {
  std::vector<std::string> algorithms = RiskAwarePlanner::algorithms();
  double time_limit_s = 0.05;  ///< per run
  int runs = 10;               ///< per algorithm
  std::string experiment = "covnav";
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// OMPL's own benchmark (ompl::tools::Benchmark) of the search alone on one problem: the same
/// state space, propagator, chance-constraint checker, objective and goal as plan(), without the
/// candidate rollouts, the refinement and the fallback. Writes the log format that Debian's
/// `ompl_benchmark_statistics` (package ompl-demos) turns into an SQLite database and plots.
/// Throws covnav::Error for bad options or an unwritable path.
void writeOmplBenchmarkLog(const RobotState& start, const PlanGoal& goal,
                           const std::vector<core::PredictedTrajectory>& predictions,
                           const PlanningWorld& world, const PlannerOptions& options,
                           const OmplBenchmarkRequest& request, const std::string& path);

}  // namespace covnav::planner
