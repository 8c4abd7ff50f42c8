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
  else if (const std::string c = validateController(controller); !c.empty())
    os << c;
  else if (risk_budget > 0.0 && controller.name != "planner")
    os << "a risk budget per drive needs the planner, not the controller " << controller.name;
  else if (risk_budget > 0.0 && planner.risk.kind != planner::RiskModelKind::kChance)
    os << "a risk budget per drive needs the chance risk model, got " << planner.risk.modelName();
  return os.str();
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

void NavigationLoop::revealMatured(const std::vector<core::AgentTrack>& tracks, double t_s) {
  while (!pending_.empty()) {
    const core::PredictedTrajectory& p = pending_.front();
    if (p.steps.empty() || p.timeOf(p.steps.size() - 1) > t_s + 1e-6) break;
    const core::AgentTrack* track = nullptr;
    for (const auto& a : tracks)
      if (a.id == p.agent_id) track = &a;
    std::vector<Eigen::Vector2d> truth;
    if (track != nullptr && !track->empty()) {
      for (std::size_t k = 0; k < p.steps.size(); ++k) {
        const double tk = p.timeOf(k);
        // Observed samples only: no extrapolation past the last one (an agent lost early).
        if (tk < track->t_s.front() - 1e-9 || tk > track->t_s.back() + 1e-9 || tk > t_s + 1e-9)
          break;
        truth.push_back(positionAt(track->t_s, track->p_world, tk));
      }
    }
    if (!truth.empty()) {
      online_->reveal(p, truth);
      ++revealed_;
    }
    pending_.pop_front();
  }
}

NavigationCycle NavigationLoop::cycle(const std::vector<core::AgentTrack>& tracks,
                                      const planner::RobotState& robot,
                                      const planner::PlanGoal& goal, const FutureLookup& future) {
  NavigationCycle out;
  const double t = robot.t_s;
  out.t_s = t;
  if (online_ != nullptr) revealMatured(tracks, t);
  // What the tracker holds now: samples up to t of the agents seen within the presence window.
  std::vector<core::AgentTrack> present;
  for (const auto& a : tracks) {
    core::AgentTrack upto = a.until(t);
    if (upto.empty() || upto.t_s.back() < t - options_.presence_s - 1e-9) continue;
    present.push_back(std::move(upto));
  }
  prediction::GridOptions grid;
  grid.dt_s = options_.prediction_dt_s;
  grid.obs_len = options_.history_steps;
  grid.horizon_steps = options_.horizon_steps;
  out.observation = prediction::resampleObservation(present, t, grid);
  if (predictor_ != nullptr && !out.observation.agents.empty()) {
    const double c0 = threadCpuMs();
    if (needs_future_) {
      if (!future) throw Error("navigation loop: the oracle predictor needs the future");
      std::vector<core::AgentTrack> fut;
      fut.reserve(out.observation.agents.size());
      for (const auto& a : out.observation.agents) fut.push_back(future(a.id, t));
      out.predictions = static_cast<const prediction::OraclePredictor*>(predictor_)
                            ->predictWithFuture(out.observation, fut);
    } else {
      out.predictions = predictor_->predict(out.observation);
    }
    out.prediction_ms = threadCpuMs() - c0;
    if (online_ != nullptr)
      pending_.insert(pending_.end(), out.predictions.begin(), out.predictions.end());
  }
  learnAppearances(present, t);
  settle(t);
  const planner::AppearanceMap* seen = appearances_.empty() ? nullptr : &appearances_;
  const planner::PlanResult* previous = have_last_plan_ ? &last_plan_ : nullptr;
  if (controller_) {
    // The robot's disc with the sub-step inflation of the static check, as the planner's.
    const auto& r = options_.planner.robot;
    const double clearance =
        r.radius_m + 0.5 * r.max_speed_mps * options_.planner.integration_step_s;
    if (!goal_distance_ || !goal_distance_->builtFor(world_, goal.position_m, clearance))
      goal_distance_ = std::make_unique<planner::GoalDistance>(world_, goal.position_m, clearance);
    const ControllerInput in{
        robot, goal, out.observation, out.predictions, world_, *goal_distance_, options_.period_s};
    const double c0 = threadCpuMs();
    out.plan = controller_->act(in);
    out.plan.timings.total_ms = threadCpuMs() - c0;
  } else if (budget_) {
    // The least time the drive can still take: the distance to the goal at top speed.
    const double least_s =
        std::max(0.0, (robot.position() - goal.position_m).norm() - goal.tolerance_m) /
        options_.planner.robot.max_speed_mps;
    out.allocation = budget_->allocation(options_.planner.horizon_s, least_s);
    planner::PlannerOptions po = options_.planner;
    po.delta = budget_->plannerDelta(out.allocation);
    out.plan = planner_.plan(robot, goal, out.predictions, world_, po, previous, seen);
  } else {
    out.plan =
        planner_.plan(robot, goal, out.predictions, world_, options_.planner, previous, seen);
  }
  last_plan_ = out.plan;
  last_allocation_ = out.allocation;
  have_last_plan_ = true;
  settled_ = false;
  return out;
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
    for (std::size_t k = 0; k < plan.risk_per_step.size(); ++k) {
      // The first step always counts: a drive that ends at the cycle's first instant executed it.
      if (k > 0 && t0 + k * options_.planner.propagation_step_s >= t_s - 1e-9) break;
      bound += plan.risk_per_step[k];
    }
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
  for (const auto& a : present)
    if (known_ids_.insert(a.id).second && have_first_cycle_ && !a.empty())
      births.push_back(a.p_world.front());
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
  if (plan.trajectory.empty() || plan.controls.empty())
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
  if (plan.trajectory.empty()) return c;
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
