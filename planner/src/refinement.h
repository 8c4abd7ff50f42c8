#pragma once
// Ceres refinement of a planned control sequence (private to the planner).

#include <ceres/cost_function.h>

#include <vector>

#include "budget_clock.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/planner/plan_types.h"
#include "covnav/planner/planning_world.h"
#include "covnav/planner/robot_model.h"

namespace covnav::planner::detail {

/// Settings of one refinement.
struct RefineRequest {
  const PlannerOptions* options = nullptr;
  const PlanningWorld* world = nullptr;
  const CrowdRisk* risk = nullptr;
  PlanGoal goal;
  RobotState start;
  std::vector<RobotControl> controls;  ///< one per propagation step, the initial guess
  double max_seconds = 0.0;            ///< time cap on `clock` (0: none, only the iteration cap)
  const BudgetClock* clock = nullptr;  ///< the plan's deadline clock (needed with max_seconds)
};

/// Optimizes the controls (single shooting: the positions are an RK4 rollout of the controls,
/// so the dynamics hold exactly up to the integrator) against
///   progress:   |p_N - goal| / v_max (the cost-to-go at the end),
///   effort:     the normalized squared controls, weighted as in the objective,
///   smoothness: the normalized control differences between steps,
///   limits:     speed hinges (actuation limits are parameter bounds),
///   clearance:  collision::StaticClearanceCost on every position,
///   pedestrians: collision::MahalanobisBarrierCost on every position against every component
///               of every agent near it (weighted by the component weight: K components cost K
///               residuals), with the covariance inflated by the collision radius.
/// Returns the optimized controls (the caller re-propagates and re-checks them exactly).
std::vector<RobotControl> refineControls(const RefineRequest& request, int* iterations = nullptr);

/// The refinement's cost function over the request's controls (one parameter block of size 2
/// per control), for tests: the caller owns it. `request` must outlive it.
ceres::CostFunction* makeRefinementCost(const RefineRequest& request);

}  // namespace covnav::planner::detail
