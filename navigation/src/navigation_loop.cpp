#include "covnav/navigation/navigation_loop.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "covnav/core/cpu_clock.h"
#include "covnav/core/error.h"
#include "covnav/navigation/closest_approach.h"
#include "covnav/prediction/resampling.h"

namespace covnav::navigation {

using core::threadCpuMs;

std::string NavigationLoopOptions::validate() const {
  std::ostringstream os;
  const std::string p = planner.validate();
  if (!p.empty())
    os << p;
  else if (!(period_s > 0.0 && period_s <= 10.0))
    os << "the replanning period must be in (0, 10] s, got " << period_s;
  else if (!(prediction_dt_s > 0.0 && prediction_dt_s <= 10.0))
    os << "the prediction step must be in (0, 10] s, got " << prediction_dt_s;
  else if (history_steps < 1 || history_steps > 100)
    os << "history steps must be in [1, 100], got " << history_steps;
  else if (horizon_steps < 1 || horizon_steps > 1000)
    os << "horizon steps must be in [1, 1000], got " << horizon_steps;
  else if (!(presence_s > 0.0 && presence_s <= 60.0))
    os << "the presence window must be in (0, 60] s, got " << presence_s;
  else if (!(risk_budget == 0.0 || (risk_budget > 0.0 && risk_budget < 1.0)))
    os << "the risk budget per drive must be 0 (off) or in (0, 1), got " << risk_budget;
  else if (!(budget_pace > 0.0 && budget_pace <= 100.0))
    os << "the budget pace must be in (0, 100], got " << budget_pace;
  else if (!(budget_plan_delta >= 0.0 && budget_plan_delta < 1.0))
    os << "the budget's plan delta must be 0 (off) or in (0, 1), got " << budget_plan_delta;
  else if (const std::string c = validateController(controller); !c.empty())
    os << c;
  else if (risk_budget > 0.0 && controller.name != "planner")
    os << "a risk budget per drive needs the planner, not the controller " << controller.name;
  else if (risk_budget > 0.0 &&
           planner::makeRiskModel(planner.risk)->promise() != planner::RiskPromise::kPerPlan)
    os << "a risk budget per drive needs the chance risk model, got " << planner.risk.modelName();
  else if (!(off_map_m >= 0.0 && off_map_m <= kAbsurdM))
    os << "the off-map margin must be in [0, " << kAbsurdM << "] m, got " << off_map_m;
  else if (!(cycle_budget_ms >= 0.0 && cycle_budget_ms <= 1e6))
    os << "the cycle budget must be 0 (off) or in (0, 1e6] ms, got " << cycle_budget_ms;
  else if (!(continue_s >= 0.0 && continue_s <= 60.0))
    os << "the continuation window must be in [0, 60] s, got " << continue_s;
  else if (!(track_noise_m >= 0.0 && track_noise_m <= 10.0))
    os << "the tracker noise to inflate by must be in [0, 10] m, got " << track_noise_m;
  return os.str();
}

std::string cycleFaultName(CycleFault fault) {
  switch (fault) {
    case CycleFault::kBadSample:
      return "bad_sample";
    case CycleFault::kOutOfOrder:
      return "out_of_order";
    case CycleFault::kFutureSample:
      return "future_sample";
    case CycleFault::kDuplicateId:
      return "duplicate_id";
    case CycleFault::kOffMap:
      return "off_map";
    case CycleFault::kNoTracks:
      return "no_tracks";
    case CycleFault::kBadRobotState:
      return "bad_robot_state";
    case CycleFault::kBadGoal:
      return "bad_goal";
    case CycleFault::kPredictorFailed:
      return "predictor_failed";
    case CycleFault::kPlannerFailed:
      return "planner_failed";
    case CycleFault::kOverrun:
      return "overrun";
  }
  return "?";
}

std::string cycleActionName(CycleAction action) {
  switch (action) {
    case CycleAction::kPlanned:
      return "planned";
    case CycleAction::kContinued:
      return "continued";
    case CycleAction::kBraking:
      return "braking";
  }
  return "?";
}

std::string CycleStatus::names() const {
  std::string out;
  for (int i = 0; i < kCycleFaultCount; ++i) {
    const auto f = static_cast<CycleFault>(1u << i);
    if (!has(f)) continue;
    if (!out.empty()) out += ',';
    out += cycleFaultName(f);
  }
  return out.empty() ? "ok" : out;
}

NavigationLoop::NavigationLoop(const planner::PlanningWorld& world,
                               const prediction::Predictor* predictor,
                               NavigationLoopOptions options)
    : world_(world),
      predictor_(predictor),
      options_(std::move(options)),
      appearances_(world.lo(), world.hi()) {
  const std::string problem = options_.validate();
  if (!problem.empty()) throw Error("navigation loop: " + problem);
  needs_future_ = dynamic_cast<const prediction::OraclePredictor*>(predictor_) != nullptr;
  if (options_.risk_budget > 0.0) budget_.emplace(options_.risk_budget, options_.budget_pace);
  if (options_.controller.name != "planner")
    controller_ = makeController(options_.controller, options_.planner);
}

NavigationLoop::NavigationLoop(const planner::PlanningWorld& world,
                               prediction::OnlinePredictor* predictor,
                               NavigationLoopOptions options)
    : NavigationLoop(world, static_cast<const prediction::Predictor*>(predictor),
                     std::move(options)) {
  online_ = predictor;
}

namespace {

/// The agent's observed positions at the prediction's step times, up to the first step after
/// t_s or outside the track's samples (no extrapolation past the last one).
std::vector<Eigen::Vector2d> observedTruth(const core::PredictedTrajectory& p,
                                           const core::AgentTrack* track, double t_s) {
  std::vector<Eigen::Vector2d> truth;
  if (track == nullptr || track->empty()) return truth;
  for (std::size_t k = 0; k < p.steps.size(); ++k) {
    const double tk = p.timeOf(k);
    if (tk < track->t_s.front() - 1e-9 || tk > track->t_s.back() + 1e-9 || tk > t_s + 1e-9) break;
    truth.push_back(positionAt(track->t_s, track->p_world, tk));
  }
  return truth;
}

const core::AgentTrack* trackOf(const std::vector<core::AgentTrack>& tracks, int id) {
  const core::AgentTrack* track = nullptr;
  for (const auto& a : tracks)
    if (a.id == id) track = &a;
  return track;
}

}  // namespace

void NavigationLoop::revealMatured(const std::vector<core::AgentTrack>& tracks, double t_s) {
  while (!pending_.empty()) {
    const core::PredictedTrajectory& p = pending_.front().prediction;
    if (p.steps.empty() || p.timeOf(p.steps.size() - 1) > t_s + 1e-6) break;
    const core::AgentTrack* track = trackOf(tracks, p.agent_id);
    // Still tracked, but the newest sample is older than the last step (a cycle between two of
    // the tracker's frames): wait for the next cycle (the later predictions are later still).
    const double t_last = p.timeOf(p.steps.size() - 1);
    if (track != nullptr && !track->empty() && track->t_s.back() < t_last - 1e-9 &&
        track->t_s.back() >= t_s - options_.presence_s - 1e-9)
      break;
    const std::vector<Eigen::Vector2d> truth = observedTruth(p, track, t_s);
    const bool complete = truth.size() == p.steps.size();
    if (!truth.empty() && (complete || !options_.reveal_complete_only)) {
      online_->reveal(p, truth);
      ++revealed_;
    }
    pending_.pop_front();
  }
  if (!options_.reveal_each_step) return;
  // The observed steps of the predictions still held, each once.
  for (Pending& held : pending_) {
    const core::PredictedTrajectory& p = held.prediction;
    if (p.steps.empty() || p.timeOf(held.revealed_steps) > t_s + 1e-6) continue;
    const std::vector<Eigen::Vector2d> truth = observedTruth(p, trackOf(tracks, p.agent_id), t_s);
    if (truth.size() <= held.revealed_steps) continue;
    online_->revealSoFar(p, truth);
    held.revealed_steps = truth.size();
  }
}

void NavigationLoop::watch(const std::vector<core::AgentTrack>& tracks, double t_s) {
  if (have_first_cycle_) throw Error("navigation loop: watch() comes before the first cycle");
  if (!std::isfinite(t_s) || (watched_ > 0 && !(t_s > last_watch_s_ + 1e-9)))
    throw Error("navigation loop: watch() times must be finite and increasing");
  last_watch_s_ = t_s;
  ++watched_;
  if (online_ == nullptr) return;
  CycleStatus st;  // what the watch drops is not the drive's fault
  const std::vector<core::AgentTrack> valid = validTracks(tracks, t_s, &st);
  revealMatured(valid, t_s);
  prediction::GridOptions grid;
  grid.dt_s = options_.prediction_dt_s;
  grid.obs_len = options_.history_steps;
  grid.horizon_steps = options_.horizon_steps;
  const prediction::Observation obs =
      prediction::resampleObservation(presentTracks(valid, t_s, &st), t_s, grid);
  if (obs.agents.empty()) return;
  std::vector<core::PredictedTrajectory> predictions;
  try {
    predictions = predictor_->predict(obs);
  } catch (const std::exception&) {
    return;
  }
  if (predictionProblem(predictions, obs).empty()) holdForReveal(predictions, obs);
}

void NavigationLoop::holdForReveal(const std::vector<core::PredictedTrajectory>& predictions,
                                   const prediction::Observation& observation) {
  for (const auto& p : predictions) {
    if (options_.reveal_complete_only) {
      // A full history up to the tracker's newest sample: the resampled track holds
      // history_steps samples up to t0, or one fewer when the newest sample is older than t0 (a
      // cycle between two of the tracker's frames: the grid's last instant is not observed yet),
      // which is at most one grid step old.
      const core::AgentTrack* a = nullptr;
      for (const auto& o : observation.agents)
        if (o.id == p.agent_id) a = &o;
      if (a == nullptr || a->t_s.empty()) continue;
      const bool stale = a->t_s.back() < observation.t0_s - 1e-6;
      if (static_cast<int>(a->t_s.size()) < options_.history_steps - (stale ? 1 : 0) ||
          a->t_s.back() < observation.t0_s - observation.dt_s - 1e-6)
        continue;
    }
    pending_.push_back({p, 0});
  }
}

namespace {

/// A track unseen this long is forgotten: seen again, it is a new appearance.
constexpr double kForgetIdsS = 60.0;

/// Full braking from `robot` over the plan's propagation steps until it stands or the horizon
/// ends; no trajectory from a state that is not finite. The loop's own plan carries no bound.
planner::PlanResult brakingPlan(const planner::PlannerOptions& po, const planner::RobotState& robot,
                                const std::string& message) {
  planner::PlanResult plan;
  plan.status =
      robot.finite() ? planner::PlanStatus::kFallback : planner::PlanStatus::kInvalidStart;
  plan.message = "the navigation loop brakes: " + message;
  plan.delta = po.delta;
  plan.risk_joint = std::numeric_limits<double>::quiet_NaN();
  plan.risk_estimate = std::numeric_limits<double>::quiet_NaN();
  plan.risk_model = po.risk.modelName();
  plan.risk_temporal = po.risk.temporalName();
  if (robot.finite()) {
    planner::RobotState s = robot;
    plan.trajectory.push_back(s);
    const auto steps = static_cast<int>(std::ceil(po.horizon_s / po.propagation_step_s - 1e-9));
    for (int k = 0; k < steps && s.speed() > 1e-9; ++k) {
      const planner::RobotControl u = planner::brakingControl(po.robot, s);
      s = planner::propagate(po.robot, s, u, po.propagation_step_s, po.integration_step_s);
      plan.controls.push_back(u);
      plan.trajectory.push_back(s);
    }
  }
  plan.trajectory_before_refinement = plan.trajectory;
  return plan;
}

bool finitePoint(double t, const Eigen::Vector2d& p) {
  return std::isfinite(t) && p.allFinite() && p.cwiseAbs().maxCoeff() <= kAbsurdM;
}

}  // namespace

std::vector<core::AgentTrack> NavigationLoop::validTracks(
    const std::vector<core::AgentTrack>& tracks, double t, CycleStatus* st) const {
  std::vector<core::AgentTrack> out;
  out.reserve(tracks.size());
  std::set<int> ids;
  for (const auto& a : tracks) {
    if (!ids.insert(a.id).second) {
      ++st->duplicate_tracks;
      continue;
    }
    const std::size_t n = std::min(a.t_s.size(), a.p_world.size());
    st->bad_samples += static_cast<int>(std::max(a.t_s.size(), a.p_world.size()) - n);
    core::AgentTrack kept;
    kept.id = a.id;
    kept.t_s.reserve(n);
    kept.p_world.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double ti = a.t_s[i];
      if (!finitePoint(ti, a.p_world[i])) {
        ++st->bad_samples;
      } else if (ti > t + 1e-9) {
        ++st->future_samples;
      } else if (!kept.empty() && !(ti > kept.t_s.back() + 1e-9)) {
        ++st->out_of_order_samples;  // AgentTrack's own rule (append)
      } else {
        kept.t_s.push_back(ti);
        kept.p_world.push_back(a.p_world[i]);
      }
    }
    if (kept.empty()) {
      if (n > 0 || a.t_s.size() != a.p_world.size()) ++st->emptied_tracks;
      continue;
    }
    out.push_back(std::move(kept));
  }
  if (st->bad_samples > 0) st->add(CycleFault::kBadSample);
  if (st->out_of_order_samples > 0) st->add(CycleFault::kOutOfOrder);
  if (st->future_samples > 0) st->add(CycleFault::kFutureSample);
  if (st->duplicate_tracks > 0) st->add(CycleFault::kDuplicateId);
  if (tracks.empty()) st->add(CycleFault::kNoTracks);
  return out;
}

std::string NavigationLoop::predictionProblem(
    const std::vector<core::PredictedTrajectory>& predictions,
    const prediction::Observation& obs) const {
  std::ostringstream os;
  if (predictions.size() != obs.agents.size()) {
    os << predictions.size() << " predictions for " << obs.agents.size() << " observed agents";
    return os.str();
  }
  std::set<int> ids;
  for (const auto& a : obs.agents) ids.insert(a.id);
  for (const auto& p : predictions) {
    if (ids.erase(p.agent_id) != 1) {
      os << "a prediction for agent " << p.agent_id << ", not observed or predicted twice";
      return os.str();
    }
    if (p.steps.size() != static_cast<std::size_t>(obs.horizon_steps)) {
      os << "agent " << p.agent_id << ": " << p.steps.size() << " predicted steps, not "
         << obs.horizon_steps;
      return os.str();
    }
    if (!(std::isfinite(p.t0_s) && std::abs(p.t0_s - obs.t0_s) <= 1e-6 && std::isfinite(p.dt_s) &&
          std::abs(p.dt_s - obs.dt_s) <= 1e-9)) {
      os << "agent " << p.agent_id << ": the prediction's clock (t0 " << p.t0_s << " s, step "
         << p.dt_s << " s) is not the observation's";
      return os.str();
    }
    for (const auto& step : p.steps)
      for (const auto& c : step.components())
        if (!finitePoint(0.0, c.gaussian.mean()) || !c.gaussian.cov().allFinite()) {
          os << "agent " << p.agent_id << ": a predicted position is not finite";
          return os.str();
        }
  }
  return {};
}

void NavigationLoop::inflateForTrackNoise(
    std::vector<core::PredictedTrajectory>* predictions) const {
  const double s2 = options_.track_noise_m * options_.track_noise_m;
  for (auto& p : *predictions)
    for (std::size_t k = 0; k < p.steps.size(); ++k) {
      const double r = static_cast<double>(k + 1);
      const Eigen::Matrix2d add =
          0.5 * s2 * (1.0 + (1.0 + r) * (1.0 + r) + r * r) * Eigen::Matrix2d::Identity();
      std::vector<core::GaussianMixture2::Component> comps;
      for (const auto& c : p.steps[k].components())
        comps.push_back({c.weight, core::Gaussian2(c.gaussian.mean(), c.gaussian.cov() + add)});
      p.steps[k] = core::GaussianMixture2(std::move(comps));
    }
}

void NavigationLoop::withoutPlan(const planner::RobotState& robot, bool may_continue,
                                 NavigationCycle* out) {
  const double t = robot.t_s;
  const double age_s = last_plan_.trajectory.empty() ? 0.0 : t - last_plan_.trajectory.front().t_s;
  const bool can_continue = may_continue && have_last_plan_ && last_plan_.safe() &&
                            !last_plan_.trajectory.empty() && options_.continue_s > 0.0 &&
                            age_s >= -1e-9 && age_s <= options_.continue_s + 1e-9 &&
                            last_plan_.trajectory.back().t_s > t + 1e-9;
  if (can_continue) {
    out->status.action = CycleAction::kContinued;
    out->plan = last_plan_;
    out->plan.timings = planner::PlanTimings{};  // nothing planned this cycle
    out->plan.iterations = 0;
    out->allocation = last_allocation_;
    settled_ = false;  // charged on from charged_steps_
  } else {
    out->status.action = CycleAction::kBraking;
    out->plan =
        brakingPlan(options_.planner, robot,
                    out->status.message.empty() ? out->status.names() : out->status.message);
    last_plan_ = out->plan;
    last_allocation_ = budget_ ? 0.0 : out->allocation;
    have_last_plan_ = true;
    settled_ = false;
    charged_steps_ = 0;
  }
}

void NavigationLoop::adopt(NavigationCycle* out) {
  if (out->status.action == CycleAction::kPlanned) {
    last_plan_ = out->plan;
    last_allocation_ = out->allocation;
    have_last_plan_ = true;
    settled_ = false;
    charged_steps_ = 0;
  }
  for (int i = 0; i < kCycleFaultCount; ++i)
    if (out->status.has(static_cast<CycleFault>(1u << i))) ++fault_cycles_[i];
}

std::size_t NavigationLoop::faultCycles(CycleFault fault) const {
  for (int i = 0; i < kCycleFaultCount; ++i)
    if (static_cast<unsigned>(fault) == 1u << i) return fault_cycles_[i];
  return 0;
}

void NavigationLoop::brakeUnknownRobot(const planner::RobotState& robot, NavigationCycle* out) {
  CycleStatus& st = out->status;
  const double t = robot.t_s;
  // Nothing is known of where the robot is, or when: brake, and charge the plan it was
  // executing whole (how much of it ran is not known).
  st.add(CycleFault::kBadRobotState);
  std::ostringstream os;
  if (robot.finite())
    os << "the robot's time " << t << " s is before the last cycle's " << last_cycle_s_ << " s";
  else
    os << "the robot's state is not finite";
  st.message = os.str();
  settle(std::numeric_limits<double>::infinity());
  withoutPlan(robot, false, out);
  adopt(out);
}

std::vector<core::AgentTrack> NavigationLoop::presentTracks(
    const std::vector<core::AgentTrack>& valid, double t_s, CycleStatus* status) const {
  std::vector<core::AgentTrack> present;
  const Eigen::Vector2d lo = world_.lo().array() - options_.off_map_m;
  const Eigen::Vector2d hi = world_.hi().array() + options_.off_map_m;
  for (const auto& a : valid) {
    if (a.t_s.back() < t_s - options_.presence_s - 1e-9) continue;
    const Eigen::Vector2d& p = a.p_world.back();
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) {
      ++status->off_map_tracks;
      continue;
    }
    present.push_back(a);
  }
  if (status->off_map_tracks > 0) status->add(CycleFault::kOffMap);
  return present;
}

bool NavigationLoop::predictInto(double t_s, const FutureLookup& future, NavigationCycle* out) {
  CycleStatus& st = out->status;
  if (predictor_ == nullptr || out->observation.agents.empty()) return true;
  if (needs_future_ && !future)
    throw Error("navigation loop: the oracle predictor needs the future");
  const double c0 = threadCpuMs();
  try {
    if (needs_future_) {
      std::vector<core::AgentTrack> fut;
      fut.reserve(out->observation.agents.size());
      for (const auto& a : out->observation.agents) fut.push_back(future(a.id, t_s));
      out->predictions = static_cast<const prediction::OraclePredictor*>(predictor_)
                             ->predictWithFuture(out->observation, fut);
    } else {
      out->predictions = predictor_->predict(out->observation);
    }
    st.message = predictionProblem(out->predictions, out->observation);
  } catch (const std::exception& e) {
    st.message = std::string("the predictor threw: ") + e.what();
  }
  out->prediction_ms = threadCpuMs() - c0;
  if (!st.message.empty()) {
    st.add(CycleFault::kPredictorFailed);
    st.message = "prediction: " + st.message;
    out->predictions.clear();
    return false;
  }
  if (online_ != nullptr) holdForReveal(out->predictions, out->observation);
  if (options_.track_noise_m > 0.0) inflateForTrackNoise(&out->predictions);
  return true;
}

void NavigationLoop::planOrFallBack(const planner::RobotState& robot, const planner::PlanGoal& goal,
                                    bool can_plan, NavigationCycle* out) {
  CycleStatus& st = out->status;
  const double budget_ms = options_.cycle_budget_ms;
  if (can_plan && budget_ms > 0.0 && out->prediction_ms >= budget_ms) {
    st.add(CycleFault::kOverrun);
    std::ostringstream os;
    os << "the prediction took " << out->prediction_ms << " ms of the cycle's " << budget_ms
       << " ms";
    st.message = os.str();
    can_plan = false;
  }
  if (can_plan) {
    try {
      planWith(robot, goal, out);
    } catch (const std::exception& e) {
      st.add(CycleFault::kPlannerFailed);
      st.message =
          std::string(controller_ ? "the controller" : "the planner") + " threw: " + e.what();
      can_plan = false;
    }
  }
  if (!can_plan) {
    withoutPlan(robot, true, out);
  } else if (budget_ms > 0.0 && out->prediction_ms + out->plan.timings.total_ms > budget_ms) {
    st.add(CycleFault::kOverrun);
    std::ostringstream os;
    os << "the cycle took " << out->prediction_ms + out->plan.timings.total_ms << " ms of "
       << budget_ms << " ms; its plan is used";
    st.message = os.str();
  }
}

NavigationCycle NavigationLoop::cycle(const std::vector<core::AgentTrack>& tracks,
                                      const planner::RobotState& robot,
                                      const planner::PlanGoal& goal, const FutureLookup& future) {
  NavigationCycle out;
  const double t = robot.t_s;
  out.t_s = t;
  CycleStatus& st = out.status;
  if (!robot.finite() || (have_first_cycle_ && t < last_cycle_s_ - 1e-9)) {
    brakeUnknownRobot(robot, &out);
    return out;
  }
  const std::vector<core::AgentTrack> valid = validTracks(tracks, t, &st);
  if (online_ != nullptr) revealMatured(valid, t);
  // What the tracker holds now: the agents seen within the presence window, near the map.
  const std::vector<core::AgentTrack> present = presentTracks(valid, t, &st);
  prediction::GridOptions grid;
  grid.dt_s = options_.prediction_dt_s;
  grid.obs_len = options_.history_steps;
  grid.horizon_steps = options_.horizon_steps;
  out.observation = prediction::resampleObservation(present, t, grid);
  bool can_plan = predictInto(t, future, &out);
  learnAppearances(present, t);
  settle(t);
  if (!(goal.position_m.allFinite() && std::isfinite(goal.tolerance_m) && goal.tolerance_m > 0.0)) {
    st.add(CycleFault::kBadGoal);
    if (st.message.empty()) st.message = "the goal needs a finite position and a tolerance > 0";
    can_plan = false;
  }
  planOrFallBack(robot, goal, can_plan, &out);
  adopt(&out);
  return out;
}

void NavigationLoop::planWith(const planner::RobotState& robot, const planner::PlanGoal& goal,
                              NavigationCycle* out) {
  const planner::AppearanceMap* seen = appearances_.empty() ? nullptr : &appearances_;
  const planner::PlanResult* previous = have_last_plan_ ? &last_plan_ : nullptr;
  if (controller_) {
    // The robot's disc with the sub-step inflation of the static check, as the planner's.
    const auto& r = options_.planner.robot;
    const double clearance =
        r.radius_m + 0.5 * r.max_speed_mps * options_.planner.integration_step_s;
    if (!goal_distance_ || !goal_distance_->builtFor(world_, goal.position_m, clearance))
      goal_distance_ = std::make_unique<planner::GoalDistance>(world_, goal.position_m, clearance);
    const ControllerInput in{robot,
                             goal,
                             out->observation,
                             out->predictions,
                             world_,
                             *goal_distance_,
                             options_.period_s};
    const double c0 = threadCpuMs();
    out->plan = controller_->act(in);
    out->plan.timings.total_ms = threadCpuMs() - c0;
  } else if (budget_) {
    // The least time the drive can still take: the distance to the goal at top speed.
    const double least_s =
        std::max(0.0, (robot.position() - goal.position_m).norm() - goal.tolerance_m) /
        options_.planner.robot.max_speed_mps;
    out->allocation = budget_->allocation(options_.planner.horizon_s, least_s);
    planner::PlannerOptions po = options_.planner;
    po.delta = budget_->plannerDelta(out->allocation);
    if (options_.budget_plan_delta > 0.0) {
      // The executed part within what is charged; the whole plan within the plan delta.
      po.executed_delta = po.delta;
      po.executed_s = options_.period_s;
      po.delta = std::max(po.delta, options_.budget_plan_delta);
    }
    out->plan = planner_.plan(robot, goal, out->predictions, world_, po, previous, seen);
  } else {
    out->plan =
        planner_.plan(robot, goal, out->predictions, world_, options_.planner, previous, seen);
  }
}

double NavigationLoop::settle(double t_s, double extra_bound) {
  if (!(std::isfinite(extra_bound) && extra_bound >= 0.0))
    throw Error("navigation loop: an extra bound to settle must be finite and >= 0");
  if (!have_last_plan_ || settled_) return 0.0;
  settled_ = true;
  double bound = 0.0;
  const auto& plan = last_plan_;
  if (!plan.trajectory.empty()) {
    const double t0 = plan.trajectory.front().t_s;
    std::size_t k = charged_steps_;
    for (; k < plan.risk_per_step.size(); ++k) {
      // The first step always counts: a drive that ends at the cycle's first instant executed it.
      if (k > 0 && t0 + k * options_.planner.propagation_step_s >= t_s - 1e-9) break;
      bound += plan.risk_per_step[k];
    }
    charged_steps_ = k;
  }
  bound += extra_bound;
  promised_ += bound;
  if (budget_) budget_->charge(bound, last_allocation_);
  return bound;
}

void NavigationLoop::rememberAppearances(const std::vector<Eigen::Vector2d>& points_m,
                                         double watched_s) {
  if (!std::isfinite(watched_s) || watched_s < 0.0)
    throw Error(
        "navigation loop: the watched span of remembered appearances must be finite and "
        ">= 0 s");
  for (const auto& p : points_m)
    if (!p.allFinite())
      throw Error("navigation loop: a remembered appearance has a non-finite position");
  appearances_.add(points_m);
  remembered_s_ += watched_s;
  appearances_.setWatchedSpan(remembered_s_ + (last_cycle_s_ - first_cycle_s_));
}

void NavigationLoop::learnAppearances(const std::vector<core::AgentTrack>& present, double t) {
  // A track the loop has not seen before, in a cycle after the first: it began since the last
  // cycle (the tracker held no sample of it then), at its first sample. The tracks of the first
  // cycle began before the loop looked (rememberAppearances tells what was known of them).
  std::vector<Eigen::Vector2d> births;
  for (const auto& a : present) {
    const auto [it, born] = known_ids_.try_emplace(a.id, t);
    it->second = t;
    if (born && have_first_cycle_ && !a.empty()) births.push_back(a.p_world.front());
  }
  for (auto it = known_ids_.begin(); it != known_ids_.end();)
    it = it->second < t - kForgetIdsS ? known_ids_.erase(it) : std::next(it);
  appearances_.add(births);
  if (!have_first_cycle_) {
    first_cycle_s_ = t;
    have_first_cycle_ = true;
  }
  last_cycle_s_ = t;
  appearances_.setWatchedSpan(remembered_s_ + (last_cycle_s_ - first_cycle_s_));
}

planner::RobotControl NavigationLoop::controlAt(const planner::PlanResult& plan, double t,
                                                const planner::RobotState& state) const {
  const auto& robot = options_.planner.robot;
  if (plan.trajectory.empty() || plan.controls.empty() || !std::isfinite(t))
    return planner::brakingControl(robot, state);
  const double t0 = plan.trajectory.front().t_s;
  const double step = options_.planner.propagation_step_s;
  const double u = (t - t0) / step;
  if (u < -1e-9) return planner::brakingControl(robot, state);
  const auto k = static_cast<std::size_t>(std::max(0.0, std::floor(u + 1e-9)));
  if (k >= plan.controls.size()) return planner::brakingControl(robot, state);
  return plan.controls[k];
}

VelocityCommand NavigationLoop::commandAt(const planner::PlanResult& plan, double t) const {
  VelocityCommand c;
  if (plan.trajectory.empty() || !std::isfinite(t)) return c;
  const auto& traj = plan.trajectory;
  std::size_t k = 0;
  while (k + 1 < traj.size() && traj[k + 1].t_s <= t) ++k;
  c.v_mps = traj[k].speed();
  if (k + 1 < traj.size()) {
    const double dt = traj[k + 1].t_s - traj[k].t_s;
    double dth = traj[k + 1].theta_rad - traj[k].theta_rad;
    dth = std::atan2(std::sin(dth), std::cos(dth));
    if (dt > 0.0) c.omega_rps = dth / dt;
  }
  return c;
}

}  // namespace covnav::navigation
