// orca: optimal reciprocal collision avoidance (van den Berg, Guy, Lin, Manocha 2011), the robot
// one agent among the observed pedestrians (docs/controllers.md).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "controller_spec.h"
#include "orca_lp.h"

namespace covnav::navigation {
namespace detail {

namespace {

class Orca final : public Controller {
 public:
  Orca(const Params& p, const planner::PlannerOptions& planner)
      : planner_(planner),
        time_horizon_s_(p.at("time_horizon_s")),
        obstacle_time_horizon_s_(p.at("obstacle_time_horizon_s")),
        neighbour_distance_m_(p.at("neighbour_distance_m")),
        pedestrian_radius_m_(p.at("pedestrian_radius_m")),
        radius_margin_m_(p.at("radius_margin_m")),
        responsibility_(p.at("responsibility")) {}
  std::string name() const override { return "orca"; }

  planner::PlanResult act(const ControllerInput& in) override {
    const Eigen::Vector2d p = in.robot.position();
    const double r = planner_.robot.radius_m + radius_margin_m_;
    const Eigen::Vector2d v(in.robot.v_mps * std::cos(in.robot.theta_rad),
                            in.robot.v_mps * std::sin(in.robot.theta_rad));
    std::vector<OrcaNeighbour> people;
    for (const auto& ped : currentPedestrians(in.observation)) {
      if ((ped.position_m - p).norm() > neighbour_distance_m_) continue;
      people.push_back({ped.position_m, ped.velocity_mps, pedestrian_radius_m_, responsibility_});
    }
    // The static map: its nearest surface point, a standing point that does not react.
    std::vector<OrcaNeighbour> statics;
    Eigen::Vector2d grad;
    const double d = in.world.field().value(p, &grad);
    if (d < neighbour_distance_m_ && grad.norm() > 1e-9)
      statics.push_back({p - grad.normalized() * d, Eigen::Vector2d::Zero(), 0.0, 1.0});
    std::vector<OrcaLine> lines =
        orcaLines(p, v, r, statics, obstacle_time_horizon_s_, in.period_s);
    const std::vector<OrcaLine> ped_lines =
        orcaLines(p, v, r, people, time_horizon_s_, in.period_s);
    lines.insert(lines.end(), ped_lines.begin(), ped_lines.end());
    const Eigen::Vector2d preferred = preferredVelocity(in, planner_.robot.max_speed_mps);
    bool feasible = true;
    const Eigen::Vector2d chosen =
        solveOrca(lines, planner_.robot.max_speed_mps, preferred, &feasible);
    const double h = planner_.propagation_step_s;
    const int steps = std::max(1, static_cast<int>(std::ceil(in.period_s / h - 1e-9)));
    planner::PlanResult out = trackVelocity(planner_, in.robot, chosen, steps);
    std::ostringstream os;
    os << "orca: " << people.size() << " neighbours, velocity (" << chosen.x() << ", " << chosen.y()
       << ") m/s" << (feasible ? "" : ", the 3-D program (no velocity meets all)");
    out.message = os.str();
    return out;
  }

 private:
  planner::PlannerOptions planner_;
  double time_horizon_s_, obstacle_time_horizon_s_, neighbour_distance_m_;
  double pedestrian_radius_m_, radius_margin_m_, responsibility_;
};

}  // namespace

ControllerSpec orcaSpec() {
  return {"orca",
          "optimal reciprocal collision avoidance: the robot one agent among the observed "
          "pedestrians (velocities from their last grid step), the velocity closest to the "
          "preferred one outside every truncated velocity obstacle",
          {{"time_horizon_s", 4.0, 0.1, 30.0},
           {"obstacle_time_horizon_s", 1.0, 0.1, 30.0},
           {"neighbour_distance_m", 10.0, 0.5, 100.0},
           {"pedestrian_radius_m", 0.3, 0.0, 2.0},
           {"radius_margin_m", 0.2, 0.0, 2.0},
           {"responsibility", 1.0, 0.01, 1.0}},
          [](const Params& p, const planner::PlannerOptions& o) -> std::unique_ptr<Controller> {
            return std::make_unique<Orca>(p, o);
          }};
}

}  // namespace detail
}  // namespace covnav::navigation
