#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "covnav/core/predicted_trajectory.h"
#include "covnav/core/scene.h"
#include "covnav/navigation/navigation_loop.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/scenarios/scenario.h"

namespace covnav::scenarios {

/// How the pedestrians of a closed-loop episode move.
enum class PedestrianMotion {
  /// As recorded (or simulated before the episode): they do not react to the robot, so one that
  /// walks into a standing robot collides (counted apart, EpisodeResult::collision_robot_stopped).
  kReplay,
  /// From their recorded state when the episode starts (or when they appear), moved by the Social
  /// Force Model (default parameters) toward their last recorded position at their mean
  /// recorded speed, avoiding each other, the static obstacles and the robot (an SFM agent).
  kReactive,
  /// The self-consistency check: each observed pedestrian moves, over each cycle, along one draw
  /// from the distribution the predictor gave that cycle, as the planner interpolates it
  /// (planner::CrowdRisk::distributionAt): x(t) = mu(t) + L(t) z with one standard-normal z per
  /// agent and cycle (the "one shared draw" correlation of `covnav bench risk-bound`) and one
  /// mixture component per agent and cycle, drawn by weight. Agents not yet observed move as
  /// recorded; an agent leaves when its recording ends. Needs a predictor (not `none`).
  kSampled,
};
/// "replay", "reactive", "sampled".
std::string pedestrianMotionName(PedestrianMotion motion);
/// Parses pedestrianMotionName(); throws covnav::Error naming the known values.
PedestrianMotion parsePedestrianMotion(const std::string& name);

/// Configuration of ClosedLoopRunner. Seconds, metres.
struct ClosedLoopOptions {
  std::string predictor = "cv";  ///< a registered predictor, `oracle` or `none`
  std::string model_set;         ///< "" = defaultModelSet(scenario) (the scene's split)
  std::string models_dir;        ///< "" = prediction::resolveModelsDir("")
  std::string data_root;         ///< the ETH/UCY folder (recorded crowds)
  /// Every plan's options (delta, risk model, budget, robot). For reproducible results use an
  /// iteration budget (planner.iterations > 0): a deadline makes results depend on the machine
  /// and its load. cpu_time_budget makes the latencies thread CPU time.
  planner::PlannerOptions planner;
  /// One promise per drive (navigation::NavigationLoopOptions::risk_budget): > 0, in (0, 1), is
  /// the risk budget of each drive, allocated over its cycles instead of planner.delta per plan.
  double risk_budget = 0.0;
  double budget_pace =
      navigation::RiskBudget::kDefaultPace;  ///< NavigationLoopOptions::budget_pace
  /// Who drives: the planner (default) or a controller (navigation::makeController), with the
  /// same robot and loop. A controller's episodes make no promise.
  navigation::ControllerSettings controller;
  double replan_period_s = 0.4;  ///< one cycle: observe, predict, plan
  double control_step_s = 0.1;   ///< the plan's control is applied and checked at this step
  /// Success: the goal reached within time_limit_factor x (straight-line distance / v_max).
  double time_limit_factor = kTimeLimitFactor;
  PedestrianMotion motion = PedestrianMotion::kReplay;
  /// The people tracker between the crowd and the loop (off: the replayed positions exactly).
  /// Collisions are counted against the true positions; the predictor sees the tracker's.
  TrackerOptions tracker;
  double oracle_sigma_m = 0.02;  ///< the `oracle`'s standard deviation
  /// A collision while the robot is at most this fast counts as a pedestrian walking into the
  /// (standing) robot.
  double stopped_speed_mps = 0.05;
  /// Per-episode seeds (OMPL's stream via planner::restartRandomSeed, the sampled crowd) are
  /// derived from this, the scenario name and the episode index.
  std::uint32_t seed = 1;
  bool record_trace = false;  ///< keep everything a replay needs (EpisodeResult::trace)
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The options a scenario file sets (predictor, model set, planner, robot, risk budget,
/// tracker).
ClosedLoopOptions closedLoopOptionsFor(const Scenario& scenario);

/// The risk model an episode records (EpisodeResult::risk_model): the model's name, the chance
/// model's temporal model when it is not `any` ("chance shared-draw"), and " per-drive" with a
/// risk budget; "none" for a controller (it has no risk model).
std::string recordedRiskModel(const ClosedLoopOptions& options);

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

/// Runs closed-loop episodes of one scenario with one predictor and one set of planner options.
///
/// Each episode: the robot starts at rest at the episode's start, at its start time on the
/// crowd's real clock (biwi_eth: 0.667 s per annotation, the others 0.4 s: docs/scenarios.md).
/// Every replan_period_s the navigation::NavigationLoop observes the tracks up to now (new arrivals
/// included, nothing after now), predicts on the 0.4 s grid and plans from the current state;
/// the robot then executes that plan's controls for one period, in control steps of
/// control_step_s (RK4 sub-steps of the planner's integration step, so the executed motion is the
/// planned one). After each control step the robot (linear between sub-steps) and every
/// pedestrian (linear between its samples) are checked in continuous time: the closest approach
/// of each pair of segments, collision when it is below the robot radius plus the pedestrian
/// radius. The episode ends at the first collision, at the goal (centre within the goal
/// tolerance), or at the time limit.
///
/// An online-adaptive predictor (prediction::OnlinePredictor) is reset at the start of every
/// episode and learns from the outcomes the loop reveals to it during that episode.
///
/// Deterministic in iteration-budget mode: each episode restarts OMPL's seed stream and its own
/// random generator from (seed, scenario, episode), so an episode gives the same result alone,
/// after other episodes, or in another shard. Not thread-safe (OMPL's seed stream is
/// process-wide): run parallel episodes in separate processes.
class ClosedLoopRunner final {
 public:
  /// Loads the crowd (recorded files from options.data_root), builds the static world and the
  /// predictor. Throws covnav::Error for invalid options, an unknown predictor, a missing model
  /// or data file, `oracle` on a non-replayed crowd, or `sampled` without a predictor.
  ClosedLoopRunner(Scenario scenario, ClosedLoopOptions options);
  ~ClosedLoopRunner();
  ClosedLoopRunner(const ClosedLoopRunner&) = delete;
  ClosedLoopRunner& operator=(const ClosedLoopRunner&) = delete;

  /// Runs episode `index` of the scenario. Throws covnav::Error for an index out of range;
  /// predictor and planner failures end the episode with status error.
  EpisodeResult run(std::size_t index) const;

  const Scenario& scenario() const { return scenario_; }
  const ClosedLoopOptions& options() const { return options_; }
  /// The crowd on its real clock, as loaded.
  const core::Scene& crowd() const { return crowd_; }

 private:
  Scenario scenario_;
  ClosedLoopOptions options_;
  core::Scene crowd_;
  std::unique_ptr<planner::PlanningWorld> world_;
  std::unique_ptr<prediction::Predictor> predictor_;
};

}  // namespace covnav::scenarios
