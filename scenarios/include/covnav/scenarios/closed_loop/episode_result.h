#pragma once

// The closed loop's vocabulary of outcomes: how an episode ended, its cycles, the robot's
// samples, what a replay shows and the episode's result. Written by ClosedLoopRunner (runner.h),
// read by the report, the replays and the episode files.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "covnav/core/predicted_trajectory.h"
#include "covnav/planner/robot_model.h"

namespace covnav::scenarios {

/// How one episode ended.
enum class EpisodeStatus {
  kSuccess,    ///< goal reached within the time limit, no collision
  kCollision,  ///< with a pedestrian (or, static_collision, a static obstacle): the episode ends
  kTimeout,    ///< the time limit passed first
  /// The robot's centre left the map bounds (braking can carry it over the edge, where the
  /// planner no longer plans): a failure, not a collision.
  kLeftMap,
  kError,  ///< the predictor or planner threw (message says what)
};
/// "success", "collision", "timeout", "left_map", "error".
std::string episodeStatusName(EpisodeStatus status);
EpisodeStatus parseEpisodeStatus(const std::string& name);

/// One cycle of an episode, for latency and promise statistics.
struct CycleRecord {
  double t_s = 0.0;
  std::string status;   ///< planner::planStatusName of the cycle's plan
  int pedestrians = 0;  ///< observed agents
  /// The bound over the executed part: the plan's steps that were executed, plus, for braking
  /// past the end of a plan that stopped short, CrowdRisk::intervalRisk of each control step.
  double risk_bound = 0.0;
  double risk_estimate = 0.0;    ///< the largest per-instant disc probability while executing
  double prediction_ms = 0.0;    ///< predict(), thread CPU time
  double planning_ms = 0.0;      ///< plan() total on the planner's budget clock
  double refine_ms = 0.0;        ///< of which refinement
  std::size_t iterations = 0;    ///< planner iterations run
  double plan_risk = 0.0;        ///< the whole plan's bound (PlanResult::risk_joint)
  double plan_duration_s = 0.0;  ///< how far the plan reaches
  /// With a risk budget per drive: the cycle's allocation (the plan's delta is this, or the
  /// floor once the budget is spent); the cycle is over its allocation when risk_bound exceeds
  /// it. NaN for a delta per plan.
  double allocation = std::numeric_limits<double>::quiet_NaN();
};

/// The robot's state at one instant of an episode (EpisodeResult::robot).
struct RobotSample {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0;
  double theta_rad = 0.0;  ///< heading (unicycle) or direction of travel (double integrator)
  double v_mps = 0.0;      ///< speed
};

/// What a replay shows (ClosedLoopOptions::record_trace).
struct EpisodeTrace {
  struct Step {
    double t_s = 0.0;
    planner::RobotState robot;
    std::vector<int> ids;                    ///< pedestrians present
    std::vector<Eigen::Vector2d> positions;  ///< their positions, same order
  };
  struct Cycle {
    double t_s = 0.0;
    std::string status;
    double risk_joint = 0.0;            ///< the whole plan's bound
    std::vector<Eigen::Vector2d> plan;  ///< planned positions
    std::vector<core::PredictedTrajectory> predictions;
  };
  std::vector<Step> steps;  ///< one per control step, from the start
  std::vector<Cycle> cycles;
};

/// The outcome of one closed-loop episode. Per-episode figures; the report aggregates them.
struct EpisodeResult {
  std::string scenario;
  bool recorded = false;  ///< the crowd is an ETH/UCY recording (pooled in the report)
  std::size_t episode = 0;
  /// The replace-a-pedestrian protocol: the recorded agent the robot replaced (removed from the
  /// crowd), -1 for none (Episode::replaces_agent).
  int replaces_agent = -1;
  /// The scenario file's identity (scenarioFileId(): a hash of its bytes), set by
  /// runEvaluation(); empty in episode files written before it was recorded. Two files of one
  /// `name` are told apart by it.
  std::string scenario_id;
  std::string predictor;
  std::string risk_model =
      "chance";  ///< planner::CrowdRiskOptions::modelName(); "none": a controller
  /// Who drove (ClosedLoopOptions::controller): "planner", or a controller's name.
  std::string controller = "planner";
  /// The bound every plan was made under; NaN where it means nothing (margin model, `none`).
  /// With a risk budget per drive (risk_model "... per-drive"): the budget.
  double delta = std::numeric_limits<double>::quiet_NaN();
  /// The drive's risk budget (ClosedLoopOptions::risk_budget); NaN for a delta per plan. The
  /// drive kept its promise when promised_risk <= risk_budget.
  double risk_budget = std::numeric_limits<double>::quiet_NaN();
  bool oracle = false;  ///< the predictor saw the future
  std::string motion = "replay";
  /// The tracker the loop saw the crowd through (TrackerOptions::describe()); "" for the perfect
  /// tracker (and in episode files written before it was recorded).
  std::string tracker;
  EpisodeStatus status = EpisodeStatus::kError;
  std::string message;
  double start_time_s = 0.0;
  double time_limit_s = 0.0;
  double straight_line_m = 0.0;
  bool success = false;
  double time_to_goal_s = std::numeric_limits<double>::quiet_NaN();  ///< successes only
  bool collision = false;                                            ///< with a pedestrian
  /// The robot was standing (speed <= stopped_speed_mps) when the pedestrian reached it.
  bool collision_robot_stopped = false;
  /// Seen too late to stop for: the first cycle that observed the pedestrian came less than one
  /// replanning period plus the robot's braking time (its speed then / max deceleration) before
  /// the contact, or none did. It appeared (its recording started) too close to the robot for
  /// any plan to stop in time. Counted apart.
  bool collision_unobserved = false;
  bool static_collision = false;
  int collision_agent = -1;
  double collision_time_s = std::numeric_limits<double>::quiet_NaN();
  /// Smallest centre distance minus both radii over every pedestrian and instant (continuous
  /// time); negative at a collision; +infinity when no pedestrian was ever present.
  double min_clearance_m = std::numeric_limits<double>::infinity();
  double duration_s = 0.0;  ///< simulated time until the episode ended
  /// Distance from the robot's centre to the goal when the episode ended (NaN in episode files
  /// written before it was recorded).
  double final_distance_m = std::numeric_limits<double>::quiet_NaN();
  double path_length_m = 0.0;  ///< driven distance
  /// RMS jerk: the second difference of the velocity vector at the control step (m/s^3).
  double jerk_rms_mps3 = 0.0;
  /// Whether the promise below means anything: the chance risk model with a predictor.
  bool has_promise = false;
  /// The promise: Boole's bound over the executed plan segments' risk bounds (each cycle's
  /// risk_per_step over the part it executed), clamped to 1; an upper bound on P(collision in
  /// the episode) when the predictions are right.
  double promised_risk = 0.0;
  /// The tight side: the largest per-instant disc probability over the executed part (a lower
  /// bound on the same probability when the predictions are right).
  double promised_risk_estimate = 0.0;
  int cycles = 0;
  /// Cycles whose plan was not within delta or not a plan to the goal or horizon: fallback
  /// (braking within delta), infeasible (the least-risk escape, over delta) and timeout together;
  /// each status apart is in cycle_log.
  int fallback_cycles = 0;
  /// Agent predictions revealed to an online-adaptive predictor in this episode (0 for others).
  int revealed_predictions = 0;
  std::vector<CycleRecord> cycle_log;
  /// The robot's state at the start and after every control step (the last entry where the
  /// episode ended). Empty in episode files written before it was recorded.
  std::vector<RobotSample> robot;
  EpisodeTrace trace;  ///< only with record_trace

  double fallbackFraction() const { return cycles > 0 ? double(fallback_cycles) / cycles : 0.0; }
};

}  // namespace covnav::scenarios
