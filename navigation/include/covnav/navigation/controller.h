#pragma once

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "covnav/core/predicted_trajectory.h"
#include "covnav/planner/goal_distance.h"
#include "covnav/planner/plan_types.h"
#include "covnav/planner/planning_world.h"
#include "covnav/prediction/observation.h"

namespace covnav::navigation {

/// What a controller sees in one cycle of the navigation loop: the same as the planner.
struct ControllerInput {
  const planner::RobotState& robot;
  const planner::PlanGoal& goal;
  /// The tracks the tracker holds now, on the predictor's grid (their last sample at t0 = now).
  const prediction::Observation& observation;
  /// The loop's predictor's output, one per observed agent (empty without a predictor).
  const std::vector<core::PredictedTrajectory>& predictions;
  const planner::PlanningWorld& world;
  /// The way to the goal around the static map (built once per goal by the loop).
  const planner::GoalDistance& goal_distance;
  double period_s = 0.4;  ///< how long the output is executed before the next cycle
};

/// A controller people run instead of the risk-aware planner (docs/controllers.md): each cycle it
/// turns what the robot sees into controls of the same unicycle with the same limits. Its output
/// is a planner::PlanResult (status solved, no risk bound: it makes no probabilistic promise)
/// whose controls are held per planner propagation step and cover at least one period; the loop
/// executes it as it executes a plan. Not thread-safe: one per loop.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  virtual planner::PlanResult act(const ControllerInput& input) = 0;
};

/// A controller's name and its named parameters (documented per controller in
/// docs/controllers.md; an unknown one is an error).
struct ControllerSettings {
  std::string name = "planner";  ///< "planner": the risk-aware planner, no Controller
  std::map<std::string, double> params;
};

/// What makeController() knows of a controller: its name, a line about it and its parameters.
struct ControllerInfo {
  struct Param {
    std::string name;
    double value, lo, hi;  ///< the default and the closed range
  };
  std::string name, about;
  std::vector<Param> params;
};
/// Every controller, "planner" first (no parameters: it is configured by PlannerOptions).
std::vector<ControllerInfo> controllerInfos();

/// The controller `settings` names, for a robot planned with `planner` (its robot limits,
/// propagation and integration steps). Throws covnav::Error for "planner" (no controller), an
/// unknown name (listing the known ones), an unknown parameter or one out of its range.
std::unique_ptr<Controller> makeController(const ControllerSettings& settings,
                                           const planner::PlannerOptions& planner);

/// Empty when `settings` name a known controller with known parameters in range (or the
/// planner, without parameters), else what is wrong.
std::string validateController(const ControllerSettings& settings);

/// The tracking law that turns a holonomic velocity command into the unicycle's controls (the
/// ORCA and social-force robots): per propagation step, the yaw rate turns toward the command's
/// direction within the step (clamped to the yaw-rate limit), the target speed is the command's
/// speed times the cosine of the heading error (0 beyond 90 degrees), reached within the step as
/// far as the acceleration limit allows. Returns the trajectory of `steps` propagation steps from
/// `start` (status solved, no risk), integrated as the loop integrates it.
planner::PlanResult trackVelocity(const planner::PlannerOptions& planner,
                                  const planner::RobotState& start,
                                  const Eigen::Vector2d& velocity_mps, int steps);

/// The result of holding `controls` from `start`, one per propagation step (status solved, no
/// risk): the form every controller returns.
planner::PlanResult controlledTrajectory(const planner::PlannerOptions& planner,
                                         const planner::RobotState& start,
                                         const std::vector<planner::RobotControl>& controls);

}  // namespace covnav::navigation
