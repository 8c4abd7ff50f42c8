#include "covnav/navigation/controller.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "controller_spec.h"
#include "covnav/core/error.h"

namespace covnav::navigation {

namespace {

const std::vector<detail::ControllerSpec>& specs() {
  static const std::vector<detail::ControllerSpec> all = {
      detail::orcaSpec(), detail::socialForceSpec(), detail::mpcSpec(), detail::dwaSpec()};
  return all;
}

const detail::ControllerSpec* findSpec(const std::string& name) {
  for (const auto& s : specs())
    if (s.name == name) return &s;
  return nullptr;
}

std::string knownNames() {
  std::string out = "planner";
  for (const auto& s : specs()) out += ", " + s.name;
  return out;
}

}  // namespace

std::vector<ControllerInfo> controllerInfos() {
  std::vector<ControllerInfo> out = {
      {"planner",
       "the risk-aware planner (OMPL search under the chance constraint, Ceres refinement; the "
       "default)",
       {}}};
  for (const auto& s : specs()) {
    ControllerInfo info{s.name, s.about, {}};
    for (const auto& p : s.params) info.params.push_back({p.name, p.value, p.lo, p.hi});
    out.push_back(std::move(info));
  }
  return out;
}

std::string validateController(const ControllerSettings& settings) {
  std::ostringstream os;
  if (settings.name == "planner") {
    if (!settings.params.empty()) os << "the planner takes no controller parameters";
    return os.str();
  }
  const detail::ControllerSpec* spec = findSpec(settings.name);
  if (spec == nullptr) {
    os << "unknown controller '" << settings.name.substr(0, 40) << "' (known: " << knownNames()
       << ")";
    return os.str();
  }
  for (const auto& kv : settings.params) {
    const std::string& key = kv.first;  // named, not a structured binding: a lambda captures it
    const double value = kv.second;
    const auto it = std::find_if(spec->params.begin(), spec->params.end(),
                                 [&](const detail::ParamSpec& p) { return p.name == key; });
    if (it == spec->params.end()) {
      std::string known;
      for (const auto& p : spec->params) known += (known.empty() ? "" : ", ") + p.name;
      os << "controller " << spec->name << ": unknown parameter '" << key.substr(0, 40)
         << "' (known: " << known << ")";
      return os.str();
    }
    if (!(value >= it->lo && value <= it->hi)) {
      os << "controller " << spec->name << ": " << key << " must be in [" << it->lo << ", "
         << it->hi << "], got " << value;
      return os.str();
    }
  }
  return os.str();
}

std::unique_ptr<Controller> makeController(const ControllerSettings& settings,
                                           const planner::PlannerOptions& planner) {
  if (settings.name == "planner")
    throw Error("the planner is not a Controller: plan with planner::RiskAwarePlanner");
  const std::string problem = validateController(settings);
  if (!problem.empty()) throw Error(problem);
  const detail::ControllerSpec& spec = *findSpec(settings.name);
  detail::Params params;
  for (const auto& p : spec.params) params[p.name] = p.value;
  for (const auto& [key, value] : settings.params) params[key] = value;
  return spec.make(params, planner);
}

planner::PlanResult controlledTrajectory(const planner::PlannerOptions& planner,
                                         const planner::RobotState& start,
                                         const std::vector<planner::RobotControl>& controls) {
  planner::PlanResult r;
  r.status = planner::PlanStatus::kSolved;
  r.delta = planner.delta;
  r.risk_model = "none";
  r.trajectory.push_back(start);
  planner::RobotState s = start;
  for (const auto& u0 : controls) {
    const planner::RobotControl u = planner::clampControl(planner.robot, u0);
    s = planner::propagate(planner.robot, s, u, planner.propagation_step_s,
                           planner.integration_step_s);
    r.controls.push_back(u);
    r.trajectory.push_back(s);
  }
  r.trajectory_before_refinement = r.trajectory;
  return r;
}

planner::PlanResult trackVelocity(const planner::PlannerOptions& planner,
                                  const planner::RobotState& start,
                                  const Eigen::Vector2d& velocity_mps, int steps) {
  const auto& robot = planner.robot;
  const double h = planner.propagation_step_s;
  std::vector<planner::RobotControl> controls;
  planner::RobotState s = start;
  for (int k = 0; k < steps; ++k) {
    planner::RobotControl u;
    const double speed = std::min(velocity_mps.norm(), robot.max_speed_mps);
    if (robot.kind == planner::RobotKind::kDoubleIntegrator) {
      const Eigen::Vector2d v(s.vx_mps, s.vy_mps);
      const Eigen::Vector2d target = velocity_mps.norm() > 1e-9
                                         ? Eigen::Vector2d(velocity_mps.normalized() * speed)
                                         : Eigen::Vector2d::Zero();
      u.u0 = (target.x() - v.x()) / h;
      u.u1 = (target.y() - v.y()) / h;
    } else {
      double error = 0.0;
      if (speed > 1e-6) {
        error = std::remainder(std::atan2(velocity_mps.y(), velocity_mps.x()) - s.theta_rad,
                               2.0 * M_PI);
        u.u1 = error / h;  // turn toward the command within the step (clamped below)
      }
      const double target = speed * std::max(0.0, std::cos(error));
      u.u0 = (target - s.v_mps) / h;
    }
    u = planner::clampControl(robot, u);
    controls.push_back(u);
    s = planner::propagate(robot, s, u, h, planner.integration_step_s);
  }
  return controlledTrajectory(planner, start, controls);
}

namespace detail {

std::vector<Pedestrian> currentPedestrians(const prediction::Observation& observation) {
  std::vector<Pedestrian> out;
  for (const auto& a : observation.agents) {
    if (a.empty()) continue;
    Pedestrian p;
    p.id = a.id;
    p.position_m = a.p_world.back();
    const std::size_t n = a.p_world.size();
    if (n >= 2) {
      const double dt = a.t_s[n - 1] - a.t_s[n - 2];
      if (dt > 1e-9) p.velocity_mps = (a.p_world[n - 1] - a.p_world[n - 2]) / dt;
    }
    out.push_back(p);
  }
  return out;
}

Eigen::Vector2d preferredVelocity(const ControllerInput& in, double max_speed_mps) {
  const Eigen::Vector2d p = in.robot.position();
  const double left = (in.goal.position_m - p).norm();
  if (left < 1e-9) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d ahead = in.goal_distance.lookahead(p, 1.0);
  Eigen::Vector2d dir = ahead - p;
  if (dir.norm() < 1e-9) dir = in.goal.position_m - p;
  return dir.normalized() * max_speed_mps * std::min(1.0, left / 1.0);
}

}  // namespace detail

}  // namespace covnav::navigation
