// dwa: the dynamic window approach (Fox, Burgard, Thrun 1997) over the unicycle's (v, omega),
// pedestrians as inflated discs where they are now, no prediction (docs/controllers.md).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "controller_spec.h"

namespace covnav::navigation {
namespace detail {

namespace {

class Dwa final : public Controller {
 public:
  Dwa(const Params& p, const planner::PlannerOptions& planner)
      : planner_(planner),
        sim_time_s_(p.at("sim_time_s")),
        speeds_(static_cast<int>(p.at("speeds"))),
        yaw_rates_(static_cast<int>(p.at("yaw_rates"))),
        heading_weight_(p.at("heading_weight")),
        clearance_weight_(p.at("clearance_weight")),
        velocity_weight_(p.at("velocity_weight")),
        clearance_cap_m_(p.at("clearance_cap_m")),
        pedestrian_radius_m_(p.at("pedestrian_radius_m")),
        inflation_m_(p.at("inflation_m")) {}
  std::string name() const override { return "dwa"; }

  planner::PlanResult act(const ControllerInput& in) override {
    const auto& robot = planner_.robot;
    const double v0 = in.robot.speed();
    // The dynamic window: speeds reachable within one period; any yaw rate within the limit
    // (the unicycle's yaw rate is a control, not a state).
    const double v_lo = std::max(0.0, v0 - robot.max_accel_mps2 * in.period_s);
    const double v_hi = std::min(robot.max_speed_mps, v0 + robot.max_accel_mps2 * in.period_s);
    const std::vector<Pedestrian> peds = currentPedestrians(in.observation);
    const Eigen::Vector2d target = in.goal_distance.lookahead(in.robot.position(), 3.0);
    struct Candidate {
      double v, w, heading, clearance, velocity;
    };
    std::vector<Candidate> admissible;
    for (int i = 0; i < speeds_; ++i) {
      const double v = speeds_ > 1 ? v_lo + (v_hi - v_lo) * i / (speeds_ - 1) : v_lo;
      for (int j = 0; j < yaw_rates_; ++j) {
        const double w =
            yaw_rates_ > 1 ? robot.max_yaw_rate_rps * (-1.0 + 2.0 * j / (yaw_rates_ - 1)) : 0.0;
        double end_heading = 0.0;
        const double free_m = arcFreeLength(in, peds, v, w, target, &end_heading);
        // Admissible: the robot can stop within the free length of its arc.
        if (v > std::sqrt(2.0 * free_m * robot.max_accel_mps2) + 1e-12) continue;
        admissible.push_back(
            {v, w, end_heading, std::min(free_m, clearance_cap_m_), v / robot.max_speed_mps});
      }
    }
    chosen_v_ = v_lo;
    chosen_w_ = 0.0;
    chosen_admissible_ = !admissible.empty();
    if (!admissible.empty()) {
      // Fox et al.'s weighted sum, each term normalised over the admissible window.
      double hmax = 1e-12, cmax = 1e-12, vmax = 1e-12;
      for (const auto& c : admissible) {
        hmax = std::max(hmax, c.heading);
        cmax = std::max(cmax, c.clearance);
        vmax = std::max(vmax, c.velocity);
      }
      double best = -std::numeric_limits<double>::infinity();
      for (const auto& c : admissible) {
        const double g = heading_weight_ * c.heading / hmax +
                         clearance_weight_ * c.clearance / cmax +
                         velocity_weight_ * c.velocity / vmax;
        if (g > best) {
          best = g;
          chosen_v_ = c.v;
          chosen_w_ = c.w;
        }
      }
    }
    const double h = planner_.propagation_step_s;
    const int steps = std::max(1, static_cast<int>(std::ceil(in.period_s / h - 1e-9)));
    std::vector<planner::RobotControl> controls;
    double v = v0;
    for (int k = 0; k < steps; ++k) {
      const planner::RobotControl u =
          planner::clampControl(robot, {(chosen_v_ - v) / h, chosen_admissible_ ? chosen_w_ : 0.0});
      controls.push_back(u);
      v = std::clamp(v + u.u0 * h, 0.0, robot.max_speed_mps);
    }
    planner::PlanResult out = controlledTrajectory(planner_, in.robot, controls);
    std::ostringstream os;
    os << "dwa: v " << chosen_v_ << " m/s, omega " << chosen_w_ << " rad/s, " << admissible.size()
       << " admissible of " << speeds_ * yaw_rates_;
    out.message = os.str();
    return out;
  }

  double chosenSpeed() const { return chosen_v_; }
  double chosenYawRate() const { return chosen_w_; }
  bool chosenAdmissible() const { return chosen_admissible_; }

 private:
  /// The length of the circular arc (v, w) from the robot over sim_time_s before it meets an
  /// inflated pedestrian disc (where the pedestrian is now) or a static obstacle or the map's
  /// edge (+infinity when it meets none), and the heading score at its end: 1 - |the angle
  /// between the end heading and the direction to the target| / pi.
  double arcFreeLength(const ControllerInput& in, const std::vector<Pedestrian>& peds, double v,
                       double w, const Eigen::Vector2d& target, double* heading) const {
    const double step = 0.05;
    const int n = std::max(1, static_cast<int>(std::ceil(sim_time_s_ / step)));
    const double r_ped = planner_.robot.radius_m + pedestrian_radius_m_ + inflation_m_;
    const double r_static = planner_.robot.radius_m + inflation_m_;
    double x = in.robot.x_m, y = in.robot.y_m, th = in.robot.theta_rad;
    double free_m = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= n && v > 0.0; ++k) {
      // Exact unicycle arc over one step.
      if (std::abs(w) > 1e-9) {
        x += v / w * (std::sin(th + w * step) - std::sin(th));
        y -= v / w * (std::cos(th + w * step) - std::cos(th));
      } else {
        x += v * step * std::cos(th);
        y += v * step * std::sin(th);
      }
      th += w * step;
      const Eigen::Vector2d p(x, y);
      bool hit = !in.world.inBounds(p) || in.world.world().inCollision(p, r_static);
      for (const auto& ped : peds) hit = hit || (p - ped.position_m).norm() < r_ped;
      if (hit) {
        free_m = v * step * (k - 1);
        break;
      }
    }
    if (v <= 0.0) th = in.robot.theta_rad + w * sim_time_s_;
    const Eigen::Vector2d d = target - Eigen::Vector2d(x, y);
    const double err =
        d.norm() > 1e-9 ? std::remainder(std::atan2(d.y(), d.x()) - th, 2.0 * M_PI) : 0.0;
    *heading = 1.0 - std::abs(err) / M_PI;
    return free_m;
  }

  planner::PlannerOptions planner_;
  double sim_time_s_;
  int speeds_, yaw_rates_;
  double heading_weight_, clearance_weight_, velocity_weight_, clearance_cap_m_;
  double pedestrian_radius_m_, inflation_m_;
  double chosen_v_ = 0.0, chosen_w_ = 0.0;
  bool chosen_admissible_ = false;
};

}  // namespace

DwaChoice lastDwaChoice(const Controller& controller) {
  const auto* dwa = dynamic_cast<const Dwa*>(&controller);
  if (dwa == nullptr) return {};
  return {dwa->chosenSpeed(), dwa->chosenYawRate(), dwa->chosenAdmissible()};
}

ControllerSpec dwaSpec() {
  return {"dwa",
          "the dynamic window approach: admissible (v, omega) reachable within one cycle, scored "
          "by heading, clearance and speed, pedestrians as inflated discs where they are now",
          {{"sim_time_s", 1.6, 0.1, 10.0},
           {"speeds", 11, 2, 101},
           {"yaw_rates", 21, 1, 201},
           {"heading_weight", 2.0, 0.0, 1e6},
           {"clearance_weight", 0.2, 0.0, 1e6},
           {"velocity_weight", 0.2, 0.0, 1e6},
           {"clearance_cap_m", 3.0, 0.1, 100.0},
           {"pedestrian_radius_m", 0.3, 0.0, 2.0},
           {"inflation_m", 0.1, 0.0, 2.0}},
          [](const Params& p, const planner::PlannerOptions& o) -> std::unique_ptr<Controller> {
            return std::make_unique<Dwa>(p, o);
          }};
}

}  // namespace detail
}  // namespace covnav::navigation
