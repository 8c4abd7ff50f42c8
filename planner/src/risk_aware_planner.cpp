#include "covnav/planner/risk_aware_planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>

#include "budget_clock.h"
#include "covnav/core/error.h"
#include "ompl_adapters.h"
#include "refinement.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace covnav::planner {

namespace {

/// The objective of a trajectory whose end is to_go_m (metres) from the goal by the cost-to-go.
double costWithToGo(const std::vector<RobotState>& trajectory,
                    const std::vector<RobotControl>& controls, double risk_joint, double to_go_m,
                    const PlannerOptions& options, double exposure = 0.0);

/// A trajectory re-propagated step by step from its controls, with each step's risk.
struct Rollout {
  std::vector<detail::FullState> states;  // states[0] is the start
  std::vector<RobotControl> controls;
  std::vector<double> risk_per_step;
  double risk_estimate = 0.0;
  bool valid = true;      // every state within delta, in bounds, clear of obstacles
  bool reaches = false;   // the last state is in the goal region or at the horizon end
  bool static_ok = true;  // every step in bounds and clear of static obstacles (any risk)
};

/// Full braking over one propagation step of `step_s`; a double integrator slow enough to stop
/// within the step gets the deceleration that stops it exactly there.
RobotControl stepBrakingControl(const RobotOptions& robot, const RobotState& s, double step_s) {
  if (robot.kind == RobotKind::kDoubleIntegrator && s.speed() <= robot.max_accel_mps2 * step_s)
    return {-s.vx_mps / step_s, -s.vy_mps / step_s};
  return brakingControl(robot, s);
}

bool reachedGoalOrHorizon(const detail::Problem& problem, const detail::FullState& s) {
  return s.robot.t_s >= problem.t_end - 1e-9 ||
         (s.robot.position() - problem.goal.position_m).norm() <= problem.goal.tolerance_m;
}

bool staticOk(const detail::FullState& s) { return !s.blocked && s.robot.finite(); }

/// Passive safety against the static map: whether braking at full deceleration from `s` stops
/// the robot inside the bounds and clear of every static obstacle (checked at every integration
/// sub-step, the disc inflated by half a sub-step's largest travel, as the planner's steps are).
/// A plan that ends where this fails leaves the robot in an inevitable collision state: the next
/// cycle could not avoid the wall, whatever it found.
bool brakesClear(const detail::Problem& problem, const RobotState& s) {
  const PlannerOptions& opt = *problem.options;
  const RobotOptions& robot = opt.robot;
  const double step = opt.propagation_step_s;
  const double gap = 0.5 * robot.max_speed_mps * opt.integration_step_s;
  RobotState x = s;
  std::vector<RobotState> samples;
  const int n = static_cast<int>(std::ceil(s.speed() / (robot.max_accel_mps2 * step))) + 1;
  for (int k = 0; k < n && x.speed() > 1e-6; ++k) {
    const RobotControl u = stepBrakingControl(robot, x, step);
    x = propagate(robot, x, u, step, opt.integration_step_s, &samples);
    for (const RobotState& q : samples) {
      if (!problem.world->inBounds(q.position()) ||
          problem.world->world().inCollision(q.position(), robot.radius_m + gap))
        return false;
    }
  }
  return true;
}

/// Cuts a rollout after its last state from which braking is clear (brakesClear): what remains
/// ends where the robot can still stop. Returns false when not even the start qualifies beyond
/// the start itself (nothing of the rollout is usable).
bool cutToPassiveSafety(const detail::Problem& problem, Rollout* r) {
  std::size_t k = r->states.size();
  while (k > 1 && !brakesClear(problem, r->states[k - 1].robot)) --k;
  if (k == r->states.size()) return true;
  if (k <= 1) return false;
  r->states.resize(k);
  r->controls.resize(k - 1);
  r->risk_per_step.resize(k - 1);
  r->reaches = reachedGoalOrHorizon(problem, r->states.back());
  // risk_estimate stays the maximum over the longer rollout: an over-estimate, never under.
  return true;
}

/// Replays controls one propagation step each; stops early when the goal region or the horizon
/// is reached (the plan ends there).
Rollout rollout(const detail::Problem& problem, const RobotState& start,
                const std::vector<RobotControl>& controls) {
  Rollout out;
  detail::FullState s;
  s.robot = start;
  out.states.push_back(s);
  out.valid = detail::stateValid(problem, s);
  out.reaches = reachedGoalOrHorizon(problem, s);
  for (const RobotControl& u : controls) {
    if (out.reaches) break;
    double r = 0.0, est = 0.0;
    s = detail::stepState(problem, s, u, problem.options->propagation_step_s, &r, &est);
    out.states.push_back(s);
    out.controls.push_back(clampControl(problem.options->robot, u));
    out.risk_per_step.push_back(r);
    out.risk_estimate = std::max(out.risk_estimate, est);
    if (!detail::stateValid(problem, s)) out.valid = false;
    if (!staticOk(s)) out.static_ok = false;
    out.reaches = reachedGoalOrHorizon(problem, s);
  }
  return out;
}

/// Brakes at full deceleration, then stands still until the horizon end.
Rollout brakingRollout(const detail::Problem& problem, const RobotState& start) {
  const PlannerOptions& opt = *problem.options;
  const double step = opt.propagation_step_s;
  const int n = std::max(1, static_cast<int>(std::ceil((problem.t_end - start.t_s) / step - 1e-9)));
  std::vector<RobotControl> controls;
  RobotState s = start;
  for (int k = 0; k < n; ++k) {
    const RobotControl u = stepBrakingControl(opt.robot, s, step);
    controls.push_back(u);
    s = propagate(opt.robot, s, u, step, opt.integration_step_s);
  }
  // The braking trajectory ignores the goal: it runs to the horizon.
  Rollout out;
  detail::FullState fs;
  fs.robot = start;
  out.states.push_back(fs);
  out.valid = detail::stateValid(problem, fs);
  for (const RobotControl& u : controls) {
    double r = 0.0, est = 0.0;
    fs = detail::stepState(problem, fs, u, step, &r, &est);
    out.states.push_back(fs);
    out.controls.push_back(u);
    out.risk_per_step.push_back(r);
    out.risk_estimate = std::max(out.risk_estimate, est);
    if (!detail::stateValid(problem, fs)) out.valid = false;
    if (!staticOk(fs)) out.static_ok = false;
  }
  out.reaches = true;
  return out;
}

/// The Boole sum of a rollout's step bounds, not clamped (it ranks manoeuvres whose bound
/// exceeds 1).
double rolloutRiskSum(const Rollout& r) {
  double sum = 0.0;
  for (double x : r.risk_per_step) sum += x;
  return sum;
}

double rolloutRisk(const Rollout& r) { return std::min(1.0, rolloutRiskSum(r)); }

std::vector<RobotState> robotStates(const Rollout& r) {
  std::vector<RobotState> out;
  out.reserve(r.states.size());
  for (const auto& s : r.states) out.push_back(s.robot);
  return out;
}

/// The objective of a rollout under the problem's cost-to-go.
double rolloutCost(const detail::Problem& problem, const Rollout& r) {
  const std::vector<RobotState> states = robotStates(r);
  double exposure = 0.0, proximity = 0.0;
  if (problem.appearances != nullptr)
    for (std::size_t k = 0; k + 1 < states.size(); ++k)
      exposure += detail::appearanceExposure(problem, states[k], states[k + 1]);
  if (problem.options->proximity.weight_s > 0.0)
    for (std::size_t k = 0; k + 1 < states.size(); ++k)
      proximity += detail::proximityExposure(problem, states[k], states[k + 1]);
  return costWithToGo(states, r.controls, rolloutRisk(r), problem.toGoal(states.back().position()),
                      *problem.options, exposure) +
         problem.options->proximity.weight_s * proximity;
}

void fillResult(const detail::Problem& problem, const Rollout& r, PlanResult* result) {
  result->trajectory = robotStates(r);
  result->controls = r.controls;
  result->risk_per_step = r.risk_per_step;
  result->risk_joint = rolloutRisk(r);
  if (problem.committing()) {
    // The promise is the committed segment plus a contingency from its end, braking or the
    // plan's rest, whichever is less; beyond that the plan's risk is cost only.
    double committed = 0.0;
    std::size_t k = 0;
    for (; k < r.risk_per_step.size() && k + 1 < r.states.size(); ++k) {
      if (r.states[k].robot.t_s >= problem.t_commit - 1e-9) break;
      committed += r.risk_per_step[k];
    }
    const bool at_commit =
        k < r.states.size() && std::abs(r.states[k].robot.t_s - problem.t_commit) <= 1e-6;
    const double braking = at_commit ? r.states[k].contingency : committed;
    result->risk_joint = std::min({1.0, braking, rolloutRiskSum(r)});
  }
  result->risk_estimate = r.risk_estimate;
  result->cost_after = rolloutCost(problem, r);
}

/// An escape manoeuvre: turns toward the world direction `heading_rad` and drives at `speed_mps`
/// for `drive_s`, then brakes and stands until the horizon.
std::vector<RobotControl> escapeControls(const detail::Problem& problem, const RobotState& start,
                                         double heading_rad, double speed_mps, double drive_s) {
  const PlannerOptions& opt = *problem.options;
  const RobotOptions& robot = opt.robot;
  const double step = opt.propagation_step_s;
  const int n = std::max(1, static_cast<int>(std::ceil((problem.t_end - start.t_s) / step - 1e-9)));
  std::vector<RobotControl> out;
  RobotState s = start;
  for (int k = 0; k < n; ++k) {
    const double v_des = (k + 0.5) * step < drive_s ? speed_mps : 0.0;
    RobotControl u;
    if (robot.kind == RobotKind::kUnicycle) {
      const double err = std::remainder(heading_rad - s.theta_rad, 2.0 * M_PI);
      u.u1 = 2.0 * err;
      u.u0 = ((std::abs(err) > 1.0 ? 0.3 * v_des : v_des) - s.v_mps) / step;
    } else {
      u.u0 = (v_des * std::cos(heading_rad) - s.vx_mps) / step;
      u.u1 = (v_des * std::sin(heading_rad) - s.vy_mps) / step;
    }
    u = clampControl(robot, u);
    out.push_back(u);
    s = propagate(robot, s, u, step, opt.integration_step_s);
  }
  return out;
}

/// When nothing within delta exists, not even braking: the manoeuvre of least risk bound (the
/// unclamped Boole sum, so that bounds over 1 still rank) among
/// braking and escapes in 12 directions (every 30 degrees from the heading) at full and half
/// speed, driven for a quarter or half of the plan's span before braking (1.2 s or 2.4 s of a
/// 4.8 s horizon; from full speed the robot then stands by the horizon's end when it is at least
/// 2 v_max / a_max long), and the previous plan's continuation; only
/// those that stay in bounds and clear of static obstacles count. `more` is asked before each
/// rollout after braking's (a deadline's time left): the previous plan's continuation first,
/// then the escapes at full speed for a quarter of the span in the 12 directions, then the
/// others, so that a deadline cut keeps the likeliest ones (with every rollout run, the choice
/// does not depend on the order). `paid` (the candidate library's least-risk rollout, when not
/// empty) competes first, at no cost: a search whose candidates used up the deadline still has
/// those to choose from, not only braking (since session 20). Returns false when none does
/// (then braking is returned).
bool leastRiskEscape(const detail::Problem& problem, const RobotState& start,
                     const std::vector<RobotControl>& continuation, const Rollout& paid,
                     Rollout* best, const std::function<bool()>& more) {
  const PlannerOptions& opt = *problem.options;
  const double heading =
      opt.robot.kind == RobotKind::kUnicycle
          ? start.theta_rad
          : (start.speed() > 1e-6 ? std::atan2(start.vy_mps, start.vx_mps) : 0.0);
  const double span_s = problem.t_end - start.t_s;
  bool found = false;
  double best_risk = 0.0, best_cost = 0.0;
  auto consider = [&](const Rollout& r) {
    if (!r.static_ok || r.states.size() < 2) return;
    const double risk = rolloutRiskSum(r);
    const double cost = rolloutCost(problem, r);
    if (!found || risk < best_risk - 1e-12 || (risk <= best_risk + 1e-12 && cost < best_cost)) {
      *best = r;
      best_risk = risk;
      best_cost = cost;
      found = true;
    }
  };
  consider(brakingRollout(problem, start));
  if (!paid.states.empty()) consider(paid);
  if (!continuation.empty() && more()) consider(rollout(problem, start, continuation));
  for (const auto& [f, drive] :
       {std::pair<double, double>{1.0, 0.25}, {1.0, 0.5}, {0.5, 0.25}, {0.5, 0.5}}) {
    for (int k = 0; k < 12; ++k) {
      if (!more()) return found;
      consider(rollout(problem, start,
                       escapeControls(problem, start, heading + k * M_PI / 6.0,
                                      f * opt.robot.max_speed_mps, drive * span_s)));
    }
  }
  return found;
}

/// A goal-directed feedback rollout: heads for `via` until within 1 m of it (or past it along
/// the start-goal line), then for the goal, tracking the speed `speed_mps` and stopping after
/// `stop_after_m` of travel (or at the goal); one control per propagation step up to the horizon.
std::vector<RobotControl> candidateControls(const detail::Problem& problem, const RobotState& start,
                                            const Eigen::Vector2d& via, double speed_mps,
                                            double stop_after_m) {
  const PlannerOptions& opt = *problem.options;
  const RobotOptions& robot = opt.robot;
  const double step = opt.propagation_step_s;
  const int n = std::max(1, static_cast<int>(std::ceil((problem.t_end - start.t_s) / step - 1e-9)));
  const Eigen::Vector2d goal = problem.goal.position_m;
  const Eigen::Vector2d line = goal - start.position();
  bool via_done = (via - goal).norm() < 1e-9;
  std::vector<RobotControl> out;
  RobotState s = start;
  double travelled = 0.0;
  for (int k = 0; k < n; ++k) {
    if (!via_done && ((s.position() - via).norm() < 1.0 || (s.position() - via).dot(line) > 0.0)) {
      via_done = true;
    }
    // After the via point: the goal, or with the cost-to-go around the map a point about 2 m
    // ahead on the shortest clear path to it (the robot follows the path around obstacles).
    const Eigen::Vector2d target = !via_done ? via
                                   : problem.goal_distance != nullptr
                                       ? problem.goal_distance->lookahead(s.position(), 2.0)
                                       : goal;
    const Eigen::Vector2d to = target - s.position();
    const double dist_goal = problem.toGoal(s.position());
    // Slow down to stop at the goal.
    const double left = std::max(0.0, std::min(dist_goal, stop_after_m - travelled));
    const double v_des = std::min(speed_mps, std::sqrt(2.0 * robot.max_accel_mps2 * left));
    RobotControl u;
    if (robot.kind == RobotKind::kUnicycle) {
      const double err = std::remainder(std::atan2(to.y(), to.x()) - s.theta_rad, 2.0 * M_PI);
      u.u1 = 2.0 * err;
      const double v_turn = std::abs(err) > 1.0 ? 0.3 * v_des : v_des;
      u.u0 = (v_turn - s.v_mps) / step;
    } else {
      const Eigen::Vector2d v_goal =
          to.norm() > 1e-9 ? Eigen::Vector2d(v_des * to.normalized()) : Eigen::Vector2d::Zero();
      u.u0 = (v_goal.x() - s.vx_mps) / step;
      u.u1 = (v_goal.y() - s.vy_mps) / step;
    }
    u = clampControl(robot, u);
    out.push_back(u);
    const Eigen::Vector2d before = s.position();
    s = propagate(robot, s, u, step, opt.integration_step_s);
    travelled += (s.position() - before).norm();
  }
  return out;
}

/// A constant (speed, yaw rate) arc for PlannerOptions::arc_candidates_s (the speed reached as the
/// acceleration limit allows), then candidateControls toward the goal at top speed until the
/// horizon.
std::vector<RobotControl> arcThenGoalControls(const detail::Problem& problem,
                                              const RobotState& start, double speed_mps,
                                              double yaw_rate_rps) {
  const PlannerOptions& opt = *problem.options;
  const double step = opt.propagation_step_s;
  const int n = std::max(1, static_cast<int>(std::ceil((problem.t_end - start.t_s) / step - 1e-9)));
  const int n_arc =
      std::min(n, std::max(1, static_cast<int>(std::lround(opt.arc_candidates_s / step))));
  std::vector<RobotControl> out;
  RobotState s = start;
  for (int k = 0; k < n_arc; ++k) {
    RobotControl u{(speed_mps - s.v_mps) / step, yaw_rate_rps};
    if (opt.robot.kind == RobotKind::kDoubleIntegrator) {
      const double heading = std::atan2(s.vy_mps, s.vx_mps) + yaw_rate_rps * step;
      u = {(speed_mps * std::cos(heading) - s.vx_mps) / step,
           (speed_mps * std::sin(heading) - s.vy_mps) / step};
    }
    u = clampControl(opt.robot, u);
    out.push_back(u);
    s = propagate(opt.robot, s, u, step, opt.integration_step_s);
  }
  if (n_arc < n) {
    const std::vector<RobotControl> rest =
        candidateControls(problem, s, problem.goal.position_m, opt.robot.max_speed_mps, 1e9);
    out.insert(out.end(), rest.begin(), rest.end());
  }
  out.resize(static_cast<std::size_t>(n));
  return out;
}

/// The remainder of the previous plan from start.t_s on, then braking until the horizon; empty
/// when there is no previous plan or its span does not contain start.t_s.
std::vector<RobotControl> continuationControls(const detail::Problem& problem,
                                               const RobotState& start,
                                               const PlanResult* previous) {
  if (previous == nullptr || previous->controls.empty() || previous->trajectory.empty()) return {};
  const PlannerOptions& opt = *problem.options;
  const double step = opt.propagation_step_s;
  const double since = start.t_s - previous->trajectory.front().t_s;
  if (!(since >= -1e-9)) return {};
  const auto k0 = static_cast<std::size_t>(std::max(0.0, std::floor(since / step + 1e-6)));
  if (k0 >= previous->controls.size()) return {};
  std::vector<RobotControl> out(previous->controls.begin() + static_cast<std::ptrdiff_t>(k0),
                                previous->controls.end());
  const int n = std::max(1, static_cast<int>(std::ceil((problem.t_end - start.t_s) / step - 1e-9)));
  RobotState s = start;
  for (int k = 0; k < n; ++k) {
    if (k >= static_cast<int>(out.size())) out.push_back(stepBrakingControl(opt.robot, s, step));
    s = propagate(opt.robot, s, out[static_cast<std::size_t>(k)], step, opt.integration_step_s);
  }
  out.resize(static_cast<std::size_t>(n));
  return out;
}

/// The best valid rollout among the candidate library: via-points on the start-goal line's
/// normal at its middle (0, +-1.5 m) times speeds (1, 0.5) x v_max times stopping distances
/// (none, 1 m, 2.5 m), plus braking and the previous plan's continuation: 19 or 20 rollouts;
/// with PlannerOptions::arc_candidates_s 15 constant (speed, yaw-rate) arcs more.
/// Every candidate is checked exactly like the tree's motions. `least_risk` (when not null)
/// gets the candidate of least risk bound (the Boole sum of its step bounds) among those that
/// run to the horizon or the goal in bounds and clear of static obstacles and end standing (or
/// at the goal), within delta or not: an escape already paid for (leastRiskEscape()).
bool bestCandidate(const detail::Problem& problem, const RobotState& start,
                   const std::vector<RobotControl>& continuation, Rollout* best, double* best_cost,
                   Rollout* least_risk = nullptr) {
  const PlannerOptions& opt = *problem.options;
  const Eigen::Vector2d goal = problem.goal.position_m;
  const Eigen::Vector2d line = goal - start.position();
  const Eigen::Vector2d normal = line.norm() > 1e-9
                                     ? Eigen::Vector2d(-line.y(), line.x()).normalized()
                                     : Eigen::Vector2d(0, 1);
  const Eigen::Vector2d mid = start.position() + 0.5 * line;
  bool found = false;
  double least_sum = 0.0;
  auto consider = [&](const Rollout& r, double bonus = 0.0) {
    if (!r.reaches || r.states.size() < 2) return;
    if (!r.valid && (least_risk == nullptr || !r.static_ok)) return;
    if (!brakesClear(problem, r.states.back().robot)) return;
    // An escape ends standing, as braking and the escapes do (or at the goal).
    const bool stands =
        r.states.back().robot.speed() <= 1e-6 ||
        (r.states.back().robot.position() - goal).norm() <= problem.goal.tolerance_m;
    if (least_risk != nullptr && r.static_ok && stands) {
      const double sum = rolloutRiskSum(r);
      if (least_risk->states.empty() || sum < least_sum) {
        *least_risk = r;
        least_sum = sum;
      }
    }
    if (!r.valid) return;
    const double cost = rolloutCost(problem, r) - bonus;
    if (!found || cost < *best_cost) {
      *best = r;
      *best_cost = cost;
      found = true;
    }
  };
  constexpr double kNoStop = 1e9;
  for (double offset : {0.0, 1.5, -1.5}) {
    for (double f : {1.0, 0.5}) {
      for (double stop : {kNoStop, 1.0, 2.5}) {
        const Eigen::Vector2d via = offset == 0.0 ? goal : Eigen::Vector2d(mid + offset * normal);
        consider(
            rollout(problem, start,
                    candidateControls(problem, start, via, f * opt.robot.max_speed_mps, stop)));
      }
    }
  }
  if (opt.arc_candidates_s > 0.0) {
    for (double v : {0.4, 0.8, 1.2})
      for (double w : {0.0, 0.6, -0.6, 1.2, -1.2})
        consider(rollout(problem, start, arcThenGoalControls(problem, start, v, w)));
  }
  consider(brakingRollout(problem, start));
  // The plan being executed keeps its place unless another is cheaper by the commitment.
  if (!continuation.empty()) consider(rollout(problem, start, continuation), opt.commitment_s);
  return found;
}

/// The controls of an OMPL control path, one per propagation step.
std::vector<RobotControl> stepControls(const oc::PathControl& path, double step) {
  std::vector<RobotControl> out;
  for (std::size_t i = 0; i < path.getControlCount(); ++i) {
    const double* u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
    const int n = std::max(1, static_cast<int>(std::lround(path.getControlDuration(i) / step)));
    for (int k = 0; k < n; ++k) out.push_back({u[0], u[1]});
  }
  return out;
}

}  // namespace

std::string PlannerOptions::validate() const {
  std::ostringstream os;
  const std::string robot_problem = robot.validate();
  const std::string risk_problem = risk.validate();
  if (!robot_problem.empty())
    os << robot_problem;
  else if (!risk_problem.empty())
    os << risk_problem;
  else if (!(delta > 0.0 && delta < 1.0))
    os << "delta must be in (0, 1), got " << delta;
  else if (!(horizon_s > 0.0) || !(horizon_s <= 600.0))
    os << "horizon must be in (0, 600] s, got " << horizon_s;
  else if (!RiskAwarePlanner::unknownAlgorithm(algorithm).empty())
    os << RiskAwarePlanner::unknownAlgorithm(algorithm);
  else if (iterations == 0 && (!(deadline_ms > 0.0) || !(deadline_ms <= 3.6e6)))
    os << "deadline must be in (0, 3600000] ms, got " << deadline_ms;
  else if (iterations > 100000000)
    os << "iterations must be at most 1e8, got " << iterations;
  else if (!(refine_fraction >= 0.0 && refine_fraction < 1.0))
    os << "refine fraction must be in [0, 1), got " << refine_fraction;
  else if (refine_iterations < 1 || refine_iterations > 10000)
    os << "refine iterations must be in [1, 10000], got " << refine_iterations;
  else if (!(propagation_step_s >= 0.01 && propagation_step_s <= 1.0))
    os << "propagation step must be in [0.01, 1] s, got " << propagation_step_s;
  else if (!(integration_step_s > 0.0 && integration_step_s <= propagation_step_s))
    os << "integration step must be in (0, propagation step], got " << integration_step_s;
  else if (min_control_steps < 1 || max_control_steps < min_control_steps ||
           max_control_steps > 100)
    os << "control steps need 1 <= min <= max <= 100, got " << min_control_steps << " and "
       << max_control_steps;
  else if (!(risk_weight >= 0.0) || !std::isfinite(risk_weight))
    os << "risk weight must be finite and >= 0, got " << risk_weight;
  else if (!(effort_weight >= 0.0) || !std::isfinite(effort_weight))
    os << "effort weight must be finite and >= 0, got " << effort_weight;
  else if (!(goal_bias >= 0.0 && goal_bias <= 1.0))
    os << "goal bias must be in [0, 1], got " << goal_bias;
  else if (!(commitment_s >= 0.0 && commitment_s <= 100.0))
    os << "commitment must be in [0, 100] s, got " << commitment_s;
  else if (!(commit_s >= 0.0 && commit_s <= horizon_s))
    os << "the committed segment must be in [0, horizon] s, got " << commit_s;
  else if (!(executed_delta >= 0.0 && executed_delta <= delta))
    os << "the executed part's delta must be in [0, delta], got " << executed_delta;
  else if (!(executed_s > 0.0 && executed_s <= horizon_s))
    os << "the executed part must be in (0, horizon] s, got " << executed_s;
  else if (!(arc_candidates_s >= 0.0 && arc_candidates_s <= horizon_s))
    os << "the arc candidates' span must be in [0, horizon] s, got " << arc_candidates_s;
  else if (!(proximity.weight_s >= 0.0) || !std::isfinite(proximity.weight_s))
    os << "proximity weight must be finite and >= 0, got " << proximity.weight_s;
  else if (!(proximity.range_m > 0.0) || !std::isfinite(proximity.range_m))
    os << "proximity range must be finite and > 0 m, got " << proximity.range_m;
  else if (const std::string a = appearance.validate(); !a.empty())
    os << a;
  return os.str();
}

std::string planStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kApproximate:
      return "approximate";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kInfeasible:
      return "infeasible";
    case PlanStatus::kInvalidStart:
      return "invalid_start";
    case PlanStatus::kFallback:
      return "fallback";
  }
  return "unknown";
}

void restartRandomSeed(std::uint32_t seed) {
  detail::initOmplOnce(seed == 0 ? 1 : seed);
  // OMPL 1.5.2 reseeds its seed generator with the given seed even after generators exist (it
  // then only logs an error, silenced by initOmplOnce): every RNG created afterwards, and so
  // every plan(), starts from the same state.
  ompl::RNG::setSeed(seed == 0 ? 1 : seed);
}

const std::vector<std::string>& RiskAwarePlanner::algorithms() {
  static const std::vector<std::string> names = {"sst", "rrt", "kpiece"};
  return names;
}

std::string RiskAwarePlanner::unknownAlgorithm(const std::string& name) {
  const auto& known = algorithms();
  if (std::find(known.begin(), known.end(), name) != known.end()) return {};
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return "unknown planner '" + name.substr(0, 40) + "' (known: " + list + ")";
}

namespace {

double costWithToGo(const std::vector<RobotState>& trajectory,
                    const std::vector<RobotControl>& controls, double risk_joint, double to_go_m,
                    const PlannerOptions& options, double exposure) {
  if (trajectory.empty()) return 0.0;
  const RobotOptions& robot = options.robot;
  const double u1_max =
      robot.kind == RobotKind::kUnicycle ? robot.max_yaw_rate_rps : robot.max_accel_mps2;
  double effort = 0.0;
  for (std::size_t i = 0; i < controls.size() && i + 1 < trajectory.size(); ++i) {
    const double dt = trajectory[i + 1].t_s - trajectory[i].t_s;
    const RobotControl u = clampControl(robot, controls[i]);
    effort += dt * (u.u0 * u.u0 / (robot.max_accel_mps2 * robot.max_accel_mps2) +
                    u.u1 * u.u1 / (u1_max * u1_max));
  }
  const double duration = trajectory.back().t_s - trajectory.front().t_s;
  return options.risk_weight * risk_joint + duration + options.effort_weight * effort +
         options.appearance.weight_s * exposure + to_go_m / robot.max_speed_mps;
}

}  // namespace

double trajectoryCost(const std::vector<RobotState>& trajectory,
                      const std::vector<RobotControl>& controls, double risk_joint,
                      const PlanGoal& goal, const PlannerOptions& options) {
  if (trajectory.empty()) return 0.0;
  return costWithToGo(trajectory, controls, risk_joint,
                      (trajectory.back().position() - goal.position_m).norm(), options);
}

namespace {

/// Throws covnav::Error for options that do not validate and for a goal without a finite
/// position and a tolerance > 0.
void checkRequest(const PlannerOptions& options, const PlanGoal& goal) {
  const std::string problem_text = options.validate();
  if (!problem_text.empty()) throw Error("planner options: " + problem_text);
  if (!goal.position_m.allFinite() || !(goal.tolerance_m > 0.0) || !std::isfinite(goal.tolerance_m))
    throw Error("planner: the goal needs a finite position and a tolerance > 0");
}

/// The geodesic cost-to-go for (world, goal), built once and kept in *cache for the plans that
/// follow (a receding-horizon loop plans to one goal many times). Its clearance is the robot's
/// disc with the sub-step inflation of the static check (docs/planner.md).
const GoalDistance* cachedGoalDistance(const PlanningWorld& world, const PlanGoal& goal,
                                       const PlannerOptions& options,
                                       std::shared_ptr<const GoalDistance>* cache) {
  const double clearance =
      options.robot.radius_m + 0.5 * options.robot.max_speed_mps * options.integration_step_s;
  if (!*cache || !(*cache)->builtFor(world, goal.position_m, clearance))
    *cache = std::make_shared<const GoalDistance>(world, goal.position_m, clearance);
  return cache->get();
}

/// Empty when the robot's disc at the start is inside the map and clear of the static
/// obstacles, else what is wrong.
std::string startProblem(const PlanningWorld& world, const RobotState& start, double radius_m) {
  if (!world.inBounds(start.position())) return "the start is outside the map bounds";
  if (world.world().inCollision(start.position(), radius_m))
    return "the start is inside a static obstacle";
  return {};
}

/// What plan()'s search step found.
struct SearchOutcome {
  Rollout found;
  bool have_path = false;
  double rollout_ms = 0.0;  ///< one exact rollout's cost, for the later steps' time budgets
  std::vector<RobotControl> continuation;  ///< the previous plan's rest from this start
  /// The candidate of least risk bound, within delta or not (empty when none qualified): the
  /// escapes' first rival, already rolled out (bestCandidate()).
  Rollout least_risk_candidate;
};

/// The search: the start itself when it already reaches the goal or the horizon; else the
/// candidate library, then OMPL's planner until the iteration budget or the search's share of
/// the deadline, the candidates' best winning when the tree found nothing better. Sets the
/// result's iterations and search time, and kTimeout when set-up used the whole deadline.
SearchOutcome search(const detail::Problem& problem, ob::Planner& planner,
                     const ob::ProblemDefinition& pdef, const RobotState& start,
                     const detail::FullState& start_full, const PlanResult* previous,
                     PlanResult* result) {
  const PlannerOptions& options = *problem.options;
  const detail::BudgetClock& clock = *problem.clock;
  const bool budget_mode = options.iterations > 0;
  const double search_deadline_ms =
      options.deadline_ms * (options.refine ? 1.0 - options.refine_fraction : 1.0);
  SearchOutcome out;
  if (reachedGoalOrHorizon(problem, start_full)) {
    out.found = rollout(problem, start, {});
    out.have_path = true;
    return out;
  }
  if (!budget_mode && result->timings.setup_ms >= options.deadline_ms) {
    result->status = PlanStatus::kTimeout;
    return out;
  }
  const double candidates_start = clock.elapsedMs();
  out.continuation = continuationControls(problem, start, previous);
  Rollout candidate;
  double candidate_cost = 0.0;
  const bool have_candidate = bestCandidate(problem, start, out.continuation, &candidate,
                                            &candidate_cost, &out.least_risk_candidate);
  // One exact rollout's cost, for the refinement's time budget (19 or 20 were rolled out, 15
  // more with the arc candidates).
  const double rolled =
      (out.continuation.empty() ? 19.0 : 20.0) + (options.arc_candidates_s > 0.0 ? 15.0 : 0.0);
  out.rollout_ms = (clock.elapsedMs() - candidates_start) / rolled;
  if (have_candidate && problem.first_solution_ms.load() < 0.0) {
    problem.first_solution_ms.store(clock.elapsedMs());
  }
  std::size_t count = 0;
  const double search_start = clock.elapsedMs();
  ob::PlannerTerminationCondition ptc([&] {
    ++count;
    if (budget_mode) return count > options.iterations;
    return clock.elapsedMs() >= search_deadline_ms;
  });
  planner.solve(ptc);
  result->iterations = count > 0 ? count - 1 : 0;
  result->timings.search_ms = clock.elapsedMs() - search_start;
  if (pdef.hasSolution()) {
    const auto* path = pdef.getSolutionPath()->as<oc::PathControl>();
    out.found = rollout(problem, start, stepControls(*path, options.propagation_step_s));
    out.have_path =
        out.found.valid && out.found.states.size() > 1 && cutToPassiveSafety(problem, &out.found);
  }
  // The candidate library's best wins when the tree found nothing better (or only an
  // approximate path).
  if (have_candidate) {
    const double tree_cost = out.have_path ? rolloutCost(problem, out.found) : 0.0;
    if (!out.have_path || !out.found.reaches || candidate_cost < tree_cost) {
      out.found = candidate;
      out.have_path = true;
    }
  }
  return out;
}

/// No trajectory within delta: braking, or, when braking is over delta too, the manoeuvre of
/// least risk (not on a timeout; under a deadline, as many of its 48 or 49 rollouts as the time
/// left holds: until session 14 none unless all fitted, braking into the flow's way).
void fallBack(const detail::Problem& problem, const RobotState& start,
              const SearchOutcome& searched, PlanResult* result) {
  const PlannerOptions& options = *problem.options;
  const detail::BudgetClock& clock = *problem.clock;
  const bool budget_mode = options.iterations > 0;
  Rollout fallback = brakingRollout(problem, start);
  bool escape = false;
  const auto time_for_one = [&] {
    return budget_mode || clock.elapsedMs() + searched.rollout_ms < options.deadline_ms;
  };
  if (!fallback.valid && result->status != PlanStatus::kTimeout) {
    Rollout least;
    // A braking that hits a wall loses to any manoeuvre clear of it (its risk sum stops
    // growing where it is blocked, so the sums do not compare).
    if (leastRiskEscape(problem, start, searched.continuation, searched.least_risk_candidate,
                        &least, time_for_one) &&
        (!fallback.static_ok || rolloutRiskSum(least) < rolloutRiskSum(fallback))) {
      fallback = least;
      escape = true;
    }
  }
  fillResult(problem, fallback, result);
  result->trajectory_before_refinement = result->trajectory;
  result->cost_before_refinement = result->cost_after;
  if (result->status != PlanStatus::kTimeout) {
    result->status = fallback.valid ? PlanStatus::kFallback : PlanStatus::kInfeasible;
  }
  std::ostringstream os;
  os << "no trajectory within delta " << options.delta << " found in "
     << (budget_mode ? std::to_string(result->iterations) + " iterations"
                     : std::to_string(static_cast<int>(options.deadline_ms)) + " ms")
     << (escape ? "; braking is over delta too: the least-risk escape returned (risk bound "
                : "; braking trajectory returned (risk bound ")
     << result->risk_joint << ")";
  result->message = os.str();
}

/// The Ceres refinement of the found controls, within the deadline's rest: backtracking along
/// the change (the full step, then half and a quarter of it), each re-propagated and re-checked
/// exactly; the first valid and cheaper one that keeps the status and brakes clear is kept.
void refine(const detail::Problem& problem, const RobotState& start, const Rollout& found,
            double rollout_ms, PlanResult* result) {
  const PlannerOptions& options = *problem.options;
  const detail::BudgetClock& clock = *problem.clock;
  const bool budget_mode = options.iterations > 0;
  const double refine_start = clock.elapsedMs();
  detail::RefineRequest request;
  request.options = &options;
  request.world = problem.world;
  request.risk = problem.risk;
  request.goal = problem.goal;
  request.start = start;
  request.controls = found.controls;
  // Keep time for two exact re-checks after Ceres (its time limit is checked only between
  // iterations, so it also gets a margin of one rollout).
  const double left_ms = options.deadline_ms - clock.elapsedMs() - 3.0 * rollout_ms - 0.5;
  request.max_seconds = budget_mode ? 0.0 : std::max(1e-4, left_ms / 1000.0);
  request.clock = &clock;
  if (budget_mode || left_ms > 2.0) {
    const std::vector<RobotControl> refined = detail::refineControls(request);
    for (double alpha : {1.0, 0.5, 0.25}) {
      // Each trial is one exact rollout: none that would end past the deadline.
      if (!budget_mode && clock.elapsedMs() + rollout_ms >= options.deadline_ms) break;
      std::vector<RobotControl> trial(refined.size());
      for (std::size_t k = 0; k < refined.size(); ++k) {
        trial[k] = {found.controls[k].u0 + alpha * (refined[k].u0 - found.controls[k].u0),
                    found.controls[k].u1 + alpha * (refined[k].u1 - found.controls[k].u1)};
      }
      const Rollout again = rollout(problem, start, trial);
      const double cost = rolloutCost(problem, again);
      const bool as_good_status = again.reaches || !found.reaches;
      if (again.valid && as_good_status && cost < result->cost_after &&
          brakesClear(problem, again.states.back().robot)) {
        fillResult(problem, again, result);
        result->refined = true;
        result->status = again.reaches ? PlanStatus::kSolved : PlanStatus::kApproximate;
        break;
      }
    }
  }
  result->timings.refine_ms = clock.elapsedMs() - refine_start;
}

}  // namespace

PlanResult RiskAwarePlanner::plan(const RobotState& start, const PlanGoal& goal,
                                  const std::vector<core::PredictedTrajectory>& predictions,
                                  const PlanningWorld& world, const PlannerOptions& options_in,
                                  const PlanResult* previous,
                                  const AppearanceMap* appearances) const {
  const detail::BudgetClock clock(options_in.cpu_time_budget);
  const auto wall_start = std::chrono::steady_clock::now();
  auto finish = [&](PlanResult* r) {
    r->timings.total_ms = clock.elapsedMs();
    r->timings.wall_total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start)
            .count();
  };
  checkRequest(options_in, goal);
  PlannerOptions options = options_in;
  options.risk.robot_radius_m = options.robot.radius_m;  // one robot radius everywhere
  detail::initOmplOnce(options.seed);

  PlanResult result;
  result.delta = options.delta;
  result.risk_model = options.risk.modelName();
  result.risk_temporal = options.risk.temporalName();
  const CrowdRisk crowd(predictions, options.risk);

  detail::Problem problem(options, world, crowd, goal, start.t_s, clock);
  if (appearances != nullptr && !appearances->empty()) problem.appearances = appearances;
  if (options.geodesic_cost_to_go)
    problem.goal_distance = cachedGoalDistance(world, goal, options, &goal_distance_);
  if (!start.finite()) {
    result.status = PlanStatus::kInvalidStart;
    result.message = "the start state is not finite";
    return result;
  }
  if (!(problem.t_end > start.t_s + 0.5 * options.propagation_step_s)) {
    std::ostringstream os;
    os << "planner: the predictions end at " << crowd.horizonEnd() << " s, before the plan's start "
       << start.t_s << " s plus one step: predict again from newer observations";
    throw Error(os.str());
  }
  if (const std::string where = startProblem(world, start, options.robot.radius_m);
      !where.empty()) {
    result.status = PlanStatus::kInvalidStart;
    result.message = where;
    result.trajectory = {start};
    result.trajectory_before_refinement = result.trajectory;
    result.timings.total_ms = clock.elapsedMs();
    return result;
  }
  detail::FullState start_full;
  start_full.robot = start;

  const oc::SpaceInformationPtr si = detail::makeSpaceInformation(problem);
  const ob::ProblemDefinitionPtr pdef = detail::makeProblemDefinition(si, problem, start_full);
  ob::PlannerPtr planner = detail::makePlanner(options.algorithm, si, options);
  planner->setProblemDefinition(pdef);
  planner->setup();
  result.timings.setup_ms = clock.elapsedMs();

  const SearchOutcome searched =
      search(problem, *planner, *pdef, start, start_full, previous, &result);
  result.timings.first_solution_ms = problem.first_solution_ms.load();
  if (!searched.have_path) {
    fallBack(problem, start, searched, &result);
    finish(&result);
    return result;
  }
  fillResult(problem, searched.found, &result);
  result.trajectory_before_refinement = result.trajectory;
  result.cost_before_refinement = result.cost_after;
  result.status = searched.found.reaches ? PlanStatus::kSolved : PlanStatus::kApproximate;
  if (options.refine && !searched.found.controls.empty())
    refine(problem, start, searched.found, searched.rollout_ms, &result);
  std::ostringstream os;
  os << planStatusName(result.status) << ": risk bound " << result.risk_joint << " <= delta "
     << options.delta << (result.refined ? ", refined" : "");
  result.message = os.str();
  finish(&result);
  return result;
}

}  // namespace covnav::planner
