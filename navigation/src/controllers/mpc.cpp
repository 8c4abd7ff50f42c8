// mpc: a sampling model-predictive controller over a fixed library of rollouts, pedestrians
// moving along the loop's predicted means (constant velocity with the `cv` predictor: the
// issue's mpc_cv), soft collision costs (docs/controllers.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "controller_spec.h"

namespace covnav::navigation {
namespace detail {

namespace {

/// Where each observed pedestrian is expected at the rollout's sample times: its prediction's
/// mean, linear between the steps (step 0 its position now), or where it is now without one.
class PedestrianMeans {
 public:
  PedestrianMeans(const ControllerInput& in, const std::vector<double>& times_s) {
    const double t0 = in.observation.t0_s;
    for (const auto& a : in.observation.agents) {
      if (a.empty()) continue;
      const core::PredictedTrajectory* pred = nullptr;
      for (const auto& p : in.predictions)
        if (p.agent_id == a.id && !p.steps.empty()) pred = &p;
      std::vector<Eigen::Vector2d> at;
      for (double t : times_s)
        at.push_back(pred ? meanAt(*pred, a.p_world.back(), t0, t) : a.p_world.back());
      positions_.push_back(std::move(at));
    }
  }
  /// positions()[agent][sample]
  const std::vector<std::vector<Eigen::Vector2d>>& positions() const { return positions_; }

 private:
  static Eigen::Vector2d meanAt(const core::PredictedTrajectory& p, const Eigen::Vector2d& now,
                                double t0, double t) {
    Eigen::Vector2d prev = now;
    double t_prev = t0;
    for (std::size_t k = 0; k < p.steps.size(); ++k) {
      const double tk = p.timeOf(k);
      const Eigen::Vector2d mk = p.steps[k].mean();
      if (t <= tk) {
        const double u = tk > t_prev ? std::clamp((t - t_prev) / (tk - t_prev), 0.0, 1.0) : 1.0;
        return prev + u * (mk - prev);
      }
      prev = mk;
      t_prev = tk;
    }
    return prev;  // past the last step: its mean
  }
  std::vector<std::vector<Eigen::Vector2d>> positions_;
};

class Mpc final : public Controller {
 public:
  Mpc(const Params& p, const planner::PlannerOptions& planner) : planner_(planner) {
    horizon_steps_ =
        std::max(1, static_cast<int>(std::lround(p.at("horizon_s") / planner.propagation_step_s)));
    const int nv = static_cast<int>(p.at("speeds")), nw = static_cast<int>(p.at("yaw_rates"));
    for (int i = 0; i < nv; ++i)
      for (int j = 0; j < nw; ++j)
        library_.push_back(
            {planner.robot.max_speed_mps * i / std::max(1, nv - 1),
             planner.robot.max_yaw_rate_rps * (nw > 1 ? -1.0 + 2.0 * j / (nw - 1) : 0.0)});
    collision_cost_ = p.at("collision_cost");
    proximity_weight_ = p.at("proximity_weight");
    proximity_range_m_ = p.at("proximity_range_m");
    pedestrian_radius_m_ = p.at("pedestrian_radius_m");
  }
  std::string name() const override { return "mpc"; }

  planner::PlanResult act(const ControllerInput& in) override {
    // Sample times of every rollout: the integration sub-steps of each propagation step.
    const double h = planner_.propagation_step_s;
    std::vector<double> times;
    const int sub = std::max(1, static_cast<int>(std::lround(h / planner_.integration_step_s)));
    for (int k = 0; k < horizon_steps_; ++k)
      for (int s = 1; s <= sub; ++s) times.push_back(in.robot.t_s + h * (k + double(s) / sub));
    const PedestrianMeans peds(in, times);
    double best = std::numeric_limits<double>::infinity();
    std::vector<planner::RobotControl> best_controls;
    std::size_t best_index = 0;
    costs_.clear();
    for (std::size_t r = 0; r < library_.size(); ++r) {
      std::vector<planner::RobotControl> controls;
      const double c = rolloutCost(in, peds, library_[r], &controls);
      costs_.push_back(c);
      if (c < best) {
        best = c;
        best_controls = std::move(controls);
        best_index = r;
      }
    }
    const int keep = std::max(1, static_cast<int>(std::ceil(in.period_s / h - 1e-9)));
    best_controls.resize(std::min<std::size_t>(best_controls.size(), keep));
    planner::PlanResult out = controlledTrajectory(planner_, in.robot, best_controls);
    out.cost_after = out.cost_before_refinement = best;
    std::ostringstream os;
    os << "mpc: rollout " << best_index << " of " << library_.size() << " (v "
       << library_[best_index].v << " m/s, omega " << library_[best_index].w << " rad/s), cost "
       << best;
    out.message = os.str();
    return out;
  }

  struct Rollout {
    double v, w;  ///< target speed, yaw rate
  };
  const std::vector<double>& costs() const { return costs_; }
  const std::vector<Rollout>& library() const { return library_; }

 private:
  /// The rollout's controls (speed reached within each step as the acceleration limit allows,
  /// yaw rate held) and its cost: the time the way to the goal still takes at the top speed from
  /// its end, plus collision_cost per sample in contact with a pedestrian's mean or a static
  /// obstacle (at least one sample: any contact costs more than any progress), plus the
  /// proximity cost, proximity_weight * the step length * exp(-(gap) / proximity_range_m) summed
  /// over samples and pedestrians (gap: centre distance minus both radii).
  double rolloutCost(const ControllerInput& in, const PedestrianMeans& peds, const Rollout& roll,
                     std::vector<planner::RobotControl>* controls) const {
    const auto& robot = planner_.robot;
    const double h = planner_.propagation_step_s;
    const double contact = robot.radius_m + pedestrian_radius_m_;
    planner::RobotState s = in.robot;
    double cost = 0.0;
    std::size_t sample = 0;
    for (int k = 0; k < horizon_steps_; ++k) {
      planner::RobotControl u{(roll.v - s.v_mps) / h, roll.w};
      u = planner::clampControl(robot, u);
      controls->push_back(u);
      std::vector<planner::RobotState> subs;
      s = planner::propagate(robot, s, u, h, planner_.integration_step_s, &subs);
      const double dt = h / static_cast<double>(std::max<std::size_t>(1, subs.size()));
      for (const auto& q : subs) {
        const Eigen::Vector2d p = q.position();
        if (in.world.world().inCollision(p, robot.radius_m) || !in.world.inBounds(p))
          cost += collision_cost_;
        for (const auto& ped : peds.positions()) {
          if (sample >= ped.size()) continue;
          const double gap = (p - ped[sample]).norm() - contact;
          if (gap < 0.0) cost += collision_cost_;
          cost += proximity_weight_ * dt * std::exp(-std::max(0.0, gap) / proximity_range_m_);
        }
        ++sample;
      }
    }
    return cost + in.goal_distance.metres(s.position()) / robot.max_speed_mps;
  }

  planner::PlannerOptions planner_;
  int horizon_steps_ = 8;
  std::vector<Rollout> library_;
  std::vector<double> costs_;  ///< of every rollout, in the last act()
  double collision_cost_, proximity_weight_, proximity_range_m_, pedestrian_radius_m_;
};

}  // namespace

std::vector<MpcRolloutCost> lastMpcCosts(const Controller& controller) {
  std::vector<MpcRolloutCost> out;
  const auto* mpc = dynamic_cast<const Mpc*>(&controller);
  if (mpc == nullptr) return out;
  for (std::size_t r = 0; r < mpc->costs().size(); ++r)
    out.push_back({mpc->library()[r].v, mpc->library()[r].w, mpc->costs()[r]});
  return out;
}

ControllerSpec mpcSpec() {
  return {"mpc",
          "a sampling MPC: a fixed library of constant (speed, yaw-rate) rollouts scored by "
          "progress, a collision penalty and a proximity cost against the predicted means (cv: "
          "constant velocity)",
          {{"horizon_s", 1.2, 0.2, 10.0},
           {"speeds", 5, 2, 50},
           {"yaw_rates", 9, 1, 101},
           {"collision_cost", 100.0, 0.0, 1e9},
           {"proximity_weight", 10.0, 0.0, 1e6},
           {"proximity_range_m", 0.3, 0.01, 10.0},
           {"pedestrian_radius_m", 0.3, 0.0, 2.0}},
          [](const Params& p, const planner::PlannerOptions& o) -> std::unique_ptr<Controller> {
            return std::make_unique<Mpc>(p, o);
          }};
}

}  // namespace detail
}  // namespace covnav::navigation
