#pragma once

#include <array>
#include <cstddef>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/core/predicted_trajectory.h"
#include "covnav/navigation/controller.h"
#include "covnav/navigation/risk_budget.h"
#include "covnav/planner/planning_world.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/prediction/observation.h"
#include "covnav/prediction/predictor.h"

namespace covnav::navigation {

/// Configuration of NavigationLoop. Seconds.
struct NavigationLoopOptions {
  planner::PlannerOptions planner;  ///< delta, risk model, robot, budget of every plan
  double period_s = 0.4;            ///< one cycle: observe, predict, plan; then execute this long
  double prediction_dt_s = 0.4;     ///< the predictor's grid step (the models' 0.4 s)
  int history_steps = 8;            ///< observed grid samples per agent (t0 - 2.8 s .. t0)
  int horizon_steps = 12;           ///< predicted steps (4.8 s)
  /// A track whose latest sample is older than this is not observed (the tracker has dropped
  /// it). It should be at least the tracker's own step: 0.4 s for the UCY files and hotel,
  /// 0.667 s for biwi_eth.
  double presence_s = 0.4;
  /// One promise per drive (RiskBudget): > 0 makes this the collision-risk budget of the whole
  /// drive, in (0, 1), allocated over the cycles; each plan is made under its allocation instead
  /// of planner.delta. 0: every plan under planner.delta (the per-plan promise). Needs the
  /// chance risk model.
  double risk_budget = 0.0;
  /// The allocation's pace (RiskBudget), in (0, 100]: 1 spreads the budget over the least time
  /// the drive can still take; the default, 100, lets each plan take all that is left.
  double budget_pace = RiskBudget::kDefaultPace;
  /// With a risk budget: each plan's part executed before the next cycle (period_s) is held to
  /// the cycle's allocation, which is what the loop charges, and the whole plan's horizon to
  /// max(allocation, budget_plan_delta): the promise per drive keeps its proof, while the plan's
  /// far future, which the next cycles replan, is held less tightly (issue 32, step 3;
  /// docs/planner.md). 0 or in (0, 1); 0: the whole plan within the allocation (the rule before
  /// session 19).
  double budget_plan_delta = RiskBudget::kDefaultPlanDelta;
  /// Who turns the predictions into controls: the risk-aware planner (default) or a controller
  /// people run instead (docs/controllers.md; makeController), with the same robot, limits and
  /// propagation step. A controller makes no probabilistic promise (a risk budget needs the
  /// planner).
  ControllerSettings controller;
  /// A track whose latest valid sample lies farther than this outside the map's bounds
  /// (PlanningWorld::lo, hi) is dropped (CycleFault::kOffMap): a tracker's stray or a frame error.
  double off_map_m = 50.0;
  /// > 0: what one cycle may take, ms: NavigationCycle::prediction_ms (thread CPU) plus the
  /// plan's timings.total_ms (the planner's budget clock: thread CPU with
  /// PlannerOptions::cpu_time_budget, else wall). A prediction that takes
  /// it all leaves nothing for the plan: the cycle does not plan (continues or brakes, as when
  /// the predictor fails); a plan that ends past it is used (it is the newest) and flagged.
  /// Either is CycleFault::kOverrun. 0: no budget.
  double cycle_budget_ms = 0.0;
  /// A cycle that cannot plan (the predictor or planner failed, or the budget was spent)
  /// continues the last valid plan (solved or approximate) when that plan began at most this
  /// long ago and still runs past now; otherwise it brakes. 0: always brake.
  double continue_s = 0.8;
  /// > 0: the tracker's position noise sigma per axis (m) that the predictions do not know of.
  /// Every predicted step's covariance is inflated by the error such noise carries into an
  /// extrapolation from two samples prediction_dt_s apart (half the variance a bias, half white):
  /// sigma^2 (1 + (1 + r)^2 + r^2) / 2 with r = (k + 1) for step k. 0: none.
  double track_noise_m = 0.0;
  /// An online-adaptive predictor learns from the outcomes of the predictions like those it
  /// was calibrated on: true (default) reveals only a prediction made from a full history
  /// (history_steps samples ending at t0, or ending one grid step before it when the cycle falls
  /// between two of the tracker's frames; until session 19 only the first, which a cycle
  /// between frames never met) whose every step was observed, as the evaluation's windows are;
  /// false reveals every matured prediction, with the steps its agent was seen for
  /// (session 16's loop: the updater also learned from agents just seen and agents lost early).
  bool reveal_complete_only = true;
  /// Also reveal each step of a held prediction as soon as its time has passed and the tracker
  /// has observed it (prediction::OnlinePredictor::revealSoFar), not only the whole prediction
  /// once its horizon has: the predictor learns from outcomes 0.4 s old instead of 4.8 s.
  /// With reveal_complete_only the held predictions are still those from full histories, but
  /// the steps of one whose agent is lost early have been learned already. false (default):
  /// whole predictions only.
  bool reveal_each_step = false;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// A fault one cycle survived (docs/embedding.md, "Faults"): CycleStatus::faults holds one bit
/// per fault that occurred.
enum class CycleFault : unsigned {
  kBadSample = 1u << 0,        ///< non-finite or absurd samples (|coordinate| > kAbsurdM), dropped
  kOutOfOrder = 1u << 1,       ///< samples not after their track's previous sample, dropped
  kFutureSample = 1u << 2,     ///< samples after the cycle's time (a clock ahead), dropped
  kDuplicateId = 1u << 3,      ///< tracks repeating an earlier track's id, dropped (the first kept)
  kOffMap = 1u << 4,           ///< tracks far outside the map (NavigationLoopOptions::off_map_m)
  kNoTracks = 1u << 5,         ///< the tracker gave no track at all (planned against the map)
  kBadRobotState = 1u << 6,    ///< the robot's state not finite, or its time ran backwards
  kBadGoal = 1u << 7,          ///< the goal not finite, or its tolerance not > 0
  kPredictorFailed = 1u << 8,  ///< predict() threw, or gave non-finite or wrong-sized output
  kPlannerFailed = 1u << 9,    ///< the planner or controller threw
  kOverrun = 1u << 10,         ///< the cycle's budget was spent (cycle_budget_ms)
};
/// The number of CycleFault values.
inline constexpr int kCycleFaultCount = 11;
/// A sample coordinate beyond this (metres) is absurd: dropped as a non-finite one.
inline constexpr double kAbsurdM = 1e6;
/// "bad_sample", "out_of_order", "future_sample", "duplicate_id", "off_map", "no_tracks",
/// "bad_robot_state", "bad_goal", "predictor_failed", "planner_failed", "overrun".
std::string cycleFaultName(CycleFault fault);

/// What a cycle's plan (and so its command) is.
enum class CycleAction {
  kPlanned,    ///< this cycle's plan from the planner or controller
  kContinued,  ///< the last valid plan, continued (this cycle could not plan)
  /// A braking trajectory from the robot's state, which carries no bound (risk_joint NaN); with
  /// a state that is not finite none (commandAt gives zero speed, controlAt full braking).
  kBraking,
};
/// "planned", "continued", "braking".
std::string cycleActionName(CycleAction action);

/// What one cycle survived and what it dropped, for a robot's log.
struct CycleStatus {
  unsigned faults = 0;  ///< CycleFault bits; 0: nothing went wrong
  CycleAction action = CycleAction::kPlanned;
  int bad_samples = 0;           ///< non-finite or absurd samples dropped
  int out_of_order_samples = 0;  ///< samples not after their track's previous kept one
  int future_samples = 0;        ///< samples after the cycle's time
  int duplicate_tracks = 0;      ///< tracks dropped for an id an earlier track had
  int off_map_tracks = 0;        ///< tracks dropped far outside the map
  int emptied_tracks = 0;        ///< tracks with no valid sample left (dropped with them)
  std::string message;           ///< what failed (the predictor's or planner's error), or empty
  bool has(CycleFault fault) const { return (faults & static_cast<unsigned>(fault)) != 0; }
  void add(CycleFault fault) { faults |= static_cast<unsigned>(fault); }
  bool ok() const { return faults == 0; }
  /// The faults' names joined by ',' in CycleFault order; "ok" for none.
  std::string names() const;
};

/// What one cycle of the navigation loop saw and decided.
struct NavigationCycle {
  double t_s = 0.0;                                    ///< the cycle's time (plan start, t0)
  prediction::Observation observation;                 ///< the tracks on the predictor's grid
  std::vector<core::PredictedTrajectory> predictions;  ///< one per observed agent (none: empty)
  planner::PlanResult plan;                            ///< from the robot's state at t_s
  double prediction_ms = 0.0;  ///< predict() on the calling thread's CPU clock
  /// With a risk budget: the cycle's allocation (RiskBudget::allocation; the plan's delta is
  /// RiskBudget::plannerDelta of it). NaN without one.
  double allocation = std::numeric_limits<double>::quiet_NaN();
  CycleStatus status;  ///< the faults survived and what the plan is
};

/// A velocity command for a base that takes (v, omega): the plan's state at a time.
struct VelocityCommand {
  double v_mps = 0.0;
  double omega_rps = 0.0;
};

/// The robot side of a navigation loop, what a robot runs at a fixed rate (docs/embedding.md):
/// tracks in, predictions, a risk-bounded plan, a command out. Each cycle() takes the tracks a
/// tracker holds at time t (samples at or before t only; new arrivals are simply new tracks), puts
/// them on the predictor's grid (prediction::resampleObservation), predicts, and plans from the
/// robot's state with planner::RiskAwarePlanner. Between cycles the robot executes the plan:
/// controlAt() gives its control at any time (braking past the plan's end), commandAt() the
/// matching velocity command. A fallback or infeasible plan is itself a braking trajectory.
///
/// Predictors are immutable (prediction::Predictor's contract) and nothing is learnt across
/// cycles, except by an online-adaptive predictor (prediction::OnlinePredictor, e.g.
/// `<base>_ogsm`, `<base>_aci`) given through the second constructor: at the start of every cycle
/// the loop reveals to it each earlier cycle's prediction whose whole horizon has passed, with the
/// truth the tracker has observed since (the agent's samples up to now, interpolated at the
/// prediction's step times; an agent lost early reveals the steps it was seen for, one never seen
/// again reveals nothing; with NavigationLoopOptions::reveal_complete_only, the default, only
/// predictions from a full history whose every step was observed are revealed; with
/// NavigationLoopOptions::reveal_each_step also each observed step of a held prediction once its
/// time has passed). Only observed samples are revealed, never a future one. Not
/// thread-safe: one loop per thread, and one online predictor per loop.
class NavigationLoop final {
 public:
  /// The future of agent `id` after time t (an oracle's input; only a simulator knows it).
  using FutureLookup = std::function<core::AgentTrack(int id, double t_s)>;

  /// `predictor` may be nullptr (plan against static obstacles only); it and `world` must outlive
  /// the loop. An oracle predictor needs a FutureLookup in every cycle(). Throws covnav::Error
  /// for invalid options.
  NavigationLoop(const planner::PlanningWorld& world, const prediction::Predictor* predictor,
                 NavigationLoopOptions options);
  /// As above with an online-adaptive predictor, which this loop feeds with revealed outcomes;
  /// nothing else may reveal to or reset it while the loop runs.
  NavigationLoop(const planner::PlanningWorld& world, prediction::OnlinePredictor* predictor,
                 NavigationLoopOptions options);
  NavigationLoop(const NavigationLoop&) = delete;
  NavigationLoop& operator=(const NavigationLoop&) = delete;

  /// The controller in use (nullptr: the planner).
  const Controller* controller() const { return controller_.get(); }

  /// One cycle at robot.t_s (an online predictor first learns from the matured predictions of
  /// earlier cycles). The last cycle's plan is the planner's warm start (its remainder is one
  /// candidate: RiskAwarePlanner::plan's `previous`). Every planning outcome is a PlanResult
  /// status, and every fault of the input or of the parts a result's CycleStatus
  /// (docs/embedding.md, "Faults"): bad samples, tracks out of time order, from the future,
  /// repeated or far off the map are dropped and counted; a robot state that is not finite or
  /// whose time runs backwards, or a bad goal, gets braking; a predictor or planner that throws
  /// (any std::exception) or a prediction that is not finite or not one trajectory of the
  /// horizon per observed agent gets the last valid plan's continuation or braking. Throws
  /// covnav::Error only for what is the caller's error: an oracle predictor without the future.
  NavigationCycle cycle(const std::vector<core::AgentTrack>& tracks,
                        const planner::RobotState& robot, const planner::PlanGoal& goal,
                        const FutureLookup& future = {});

  /// The promise accounting: charges what the robot executed of the last cycle's plan, the
  /// bounds of its propagation steps that began before t_s (its first step always: the cycle's
  /// start instant was executed), plus extra_bound (what the caller bounded of motion the plan
  /// does not cover, e.g. braking past its end). Returns the charge; 0 when there is no plan or
  /// it was already settled. The next cycle() settles an unsettled plan at its own time, so a
  /// robot needs to call this only at the end of a drive; a simulator that knows where execution
  /// stopped calls it after each period. Throws covnav::Error for a negative or non-finite
  /// extra_bound.
  double settle(double t_s, double extra_bound = 0.0);
  /// The drive's promise so far: every charge summed (not clamped).
  double promised() const { return promised_; }
  /// The drive's budget ledger; nullptr without NavigationLoopOptions::risk_budget.
  const RiskBudget* budget() const { return budget_ ? &*budget_ : nullptr; }

  /// The control at time t_s while executing `plan`: its control over the propagation step that
  /// contains t_s, full braking before its start or after its end.
  planner::RobotControl controlAt(const planner::PlanResult& plan, double t_s,
                                  const planner::RobotState& state) const;
  /// The velocity command of `plan` at t_s: its state's speed and the yaw rate of its control
  /// (a unicycle; for the double integrator the speed and the heading change rate).
  VelocityCommand commandAt(const planner::PlanResult& plan, double t_s) const;

  /// What the robot knew of where people appear in this place before the loop began (the first
  /// positions of tracks that began while it watched, over watched_s seconds): the planner's
  /// AppearanceMap, with PlannerOptions::appearance.weight_s > 0. The loop adds by itself every
  /// track that begins after its first cycle, and the time since that cycle to the span. Throws
  /// covnav::Error for a non-finite or negative watched_s or a non-finite point.
  void rememberAppearances(const std::vector<Eigen::Vector2d>& points_m, double watched_s);
  const planner::AppearanceMap& appearances() const { return appearances_; }

  /// Before the drive, what the robot watched of the place at t_s (the tracks as cycle() takes
  /// them): an online predictor predicts the agents present then, and each of those predictions
  /// is revealed to it, as a cycle's are, once its whole horizon has passed (during the watch or
  /// the drive). So a robot that watched the scene starts its drive calibrated to it, from
  /// outcomes it observed and nothing later. No plan, no promise, no fault counted; a predictor
  /// that fails a watch step is skipped for it. A no-op for a predictor that does not learn.
  /// Throws covnav::Error after the first cycle() or for a time that is not finite or not later
  /// than the last watch.
  void watch(const std::vector<core::AgentTrack>& tracks, double t_s);
  /// The watch steps so far.
  std::size_t watchedSteps() const { return watched_; }

  bool needsFuture() const { return needs_future_; }
  /// Predictions revealed to the online predictor so far (0 without one).
  std::size_t revealedPredictions() const { return revealed_; }
  /// The cycles so far that had `fault` (CycleStatus::has).
  std::size_t faultCycles(CycleFault fault) const;
  const NavigationLoopOptions& options() const { return options_; }

 private:
  const planner::PlanningWorld& world_;
  const prediction::Predictor* predictor_;
  NavigationLoopOptions options_;
  bool needs_future_ = false;
  planner::RiskAwarePlanner planner_;
  std::unique_ptr<Controller> controller_;                ///< null: the planner plans
  std::unique_ptr<planner::GoalDistance> goal_distance_;  ///< the controller's way to the goal
  planner::PlanResult last_plan_;  ///< the plan being executed (warm start of the next cycle)
  bool have_last_plan_ = false;
  bool settled_ = false;  ///< last_plan_'s execution has been charged
  /// last_plan_'s steps charged so far (a continued plan is charged on from there).
  std::size_t charged_steps_ = 0;
  std::array<std::size_t, kCycleFaultCount> fault_cycles_{};
  double last_allocation_ = std::numeric_limits<double>::quiet_NaN();
  double promised_ = 0.0;
  std::optional<RiskBudget> budget_;
  prediction::OnlinePredictor* online_ = nullptr;  ///< the same object as predictor_
  struct Pending {
    core::PredictedTrajectory prediction;
    std::size_t revealed_steps = 0;  ///< steps already revealed by revealSoFar()
  };
  std::deque<Pending> pending_;  ///< predictions awaiting their truth
  std::size_t revealed_ = 0;
  std::size_t watched_ = 0;  ///< watch() steps
  double last_watch_s_ = 0.0;

  void revealMatured(const std::vector<core::AgentTrack>& tracks, double t_s);
  /// Keeps this cycle's predictions until their horizon has passed (those reveal_complete_only
  /// admits: a full history ending at the observation's t0).
  void holdForReveal(const std::vector<core::PredictedTrajectory>& predictions,
                     const prediction::Observation& observation);
  /// The valid samples at or before t_s of the valid tracks, counting what was dropped.
  std::vector<core::AgentTrack> validTracks(const std::vector<core::AgentTrack>& tracks, double t_s,
                                            CycleStatus* status) const;
  /// Empty when `predictions` are one finite trajectory of the horizon per observed agent.
  std::string predictionProblem(const std::vector<core::PredictedTrajectory>& predictions,
                                const prediction::Observation& observation) const;
  /// cycle()'s steps. The cycle whose robot state is not finite or goes back in time: a fault,
  /// the last plan charged whole, braking.
  void brakeUnknownRobot(const planner::RobotState& robot, NavigationCycle* out);
  /// What the tracker holds at t_s: the valid tracks seen within the presence window, near the
  /// map (the others counted as off the map).
  std::vector<core::AgentTrack> presentTracks(const std::vector<core::AgentTrack>& valid,
                                              double t_s, CycleStatus* status) const;
  /// The predictor's predictions of out->observation into out->predictions (with their CPU
  /// time); false when it failed (a fault, no predictions); true without a predictor or agents.
  bool predictInto(double t_s, const FutureLookup& future, NavigationCycle* out);
  /// Plans when can_plan and the prediction left some of the cycle's budget, else (or when
  /// planning throws) continues or brakes; counts an overrun.
  void planOrFallBack(const planner::RobotState& robot, const planner::PlanGoal& goal,
                      bool can_plan, NavigationCycle* out);
  /// Plans (or runs the controller) for `out`'s predictions into out->plan; may throw.
  void planWith(const planner::RobotState& robot, const planner::PlanGoal& goal,
                NavigationCycle* out);
  /// Adds NavigationLoopOptions::track_noise_m's error to every predicted covariance.
  void inflateForTrackNoise(std::vector<core::PredictedTrajectory>* predictions) const;
  /// The cycle that could not plan: the last valid plan's continuation (when may_continue and
  /// it qualifies), or braking.
  void withoutPlan(const planner::RobotState& robot, bool may_continue, NavigationCycle* out);
  /// Makes `out` the plan being executed and counts its faults.
  void adopt(NavigationCycle* out);
  void learnAppearances(const std::vector<core::AgentTrack>& present, double t_s);

  planner::AppearanceMap appearances_;  ///< where people appeared (bounds of the world)
  /// The tracks the loop has seen, and when last; forgotten after 60 s unseen (a tracker
  /// that numbers its tracks on and on would make the set grow forever).
  std::map<int, double> known_ids_;
  bool have_first_cycle_ = false;
  double first_cycle_s_ = 0.0, last_cycle_s_ = 0.0, remembered_s_ = 0.0;
};

}  // namespace covnav::navigation
