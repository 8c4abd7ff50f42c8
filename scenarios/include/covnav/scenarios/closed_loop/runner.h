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
#include "covnav/scenarios/closed_loop/episode_result.h"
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
  double budget_plan_delta =
      navigation::RiskBudget::kDefaultPlanDelta;  ///< NavigationLoopOptions::budget_plan_delta
  /// Who drives: the planner (default) or a controller (navigation::makeController), with the
  /// same robot and loop. A controller's episodes make no promise.
  navigation::ControllerSettings controller;
  double replan_period_s = 0.4;  ///< one cycle: observe, predict, plan
  double control_step_s = 0.1;   ///< the plan's control is applied and checked at this step
  /// > 0: before each drive an online-adaptive predictor watches the recording's last watch_s
  /// seconds before the drive's start, one step per replanning period (NavigationLoop::watch:
  /// the recorded tracks, without the tracker model), and learns from the outcomes observed by
  /// then; the rows are named "... watch <watch_s>s" (any predictor's: one that does not learn
  /// is unchanged by it). 0 (default): it starts from its prior.
  /// In [0, 600].
  double watch_s = 0.0;
  /// An online-adaptive predictor also learns each step of its earlier predictions as soon as
  /// the step's time has passed (navigation::NavigationLoopOptions::reveal_each_step), not only
  /// whole predictions 4.8 s later; the rows are named "... each-step" (any predictor's).
  bool reveal_each_step = false;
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
