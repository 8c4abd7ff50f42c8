// social_force: the robot moved by the project's Social Force Model (prediction/social_force.h)
// toward its goal, within its acceleration limits (docs/controllers.md).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "controller_spec.h"
#include "covnav/prediction/social_force.h"

namespace covnav::navigation {
namespace detail {

namespace {

class SocialForceRobot final : public Controller {
 public:
  SocialForceRobot(const Params& p, const planner::PlannerOptions& planner) : planner_(planner) {
    params_.relaxation_time_s = p.at("relaxation_time_s");
    params_.repulsion_mps2 = p.at("repulsion_mps2");
    params_.repulsion_range_m = p.at("repulsion_range_m");
    params_.anisotropy = p.at("anisotropy");
    params_.agent_radius_m = planner.robot.radius_m;
    params_.obstacle_repulsion_mps2 = p.at("obstacle_repulsion_mps2");
    params_.obstacle_range_m = p.at("obstacle_range_m");
    params_.max_speed_factor = 1.0;
    desired_speed_mps_ = std::min(p.at("desired_speed_mps"), planner.robot.max_speed_mps);
  }
  std::string name() const override { return "social_force"; }

  planner::PlanResult act(const ControllerInput& in) override {
    if (world_ != &in.world) {
      obstacles_ = prediction::prepareObstacles(in.world.world().obstacles());
      world_ = &in.world;
    }
    const std::vector<Pedestrian> peds = currentPedestrians(in.observation);
    // Agent 0 is the robot; the pedestrians stand in the force only through their states.
    std::vector<prediction::SfmAgent> agents(1 + peds.size());
    agents[0].goal_m = in.goal_distance.lookahead(in.robot.position(), 1.0);
    // Slow down on the goal itself, as the pedestrians of the model do on theirs.
    agents[0].desired_speed_mps =
        desired_speed_mps_ * std::min(1.0, (in.goal.position_m - in.robot.position()).norm());
    for (std::size_t j = 0; j < peds.size(); ++j) {
      agents[1 + j].id = peds[j].id;
      agents[1 + j].standing = true;  // no force is computed for them
    }
    const auto c = prediction::SfmCoefficients<double>::from(params_);
    const double h = planner_.propagation_step_s;
    const int steps = std::max(1, static_cast<int>(std::ceil(in.period_s / h - 1e-9)));
    planner::RobotState s = in.robot;
    std::vector<planner::RobotControl> controls;
    for (int k = 0; k < steps; ++k) {
      // The pedestrians move on at their current velocities over the period.
      std::vector<prediction::SfmState<double>> states(agents.size());
      states[0].p_m = s.position();
      states[0].v_mps = {s.v_mps * std::cos(s.theta_rad), s.v_mps * std::sin(s.theta_rad)};
      for (std::size_t j = 0; j < peds.size(); ++j) {
        states[1 + j].p_m = peds[j].position_m + peds[j].velocity_mps * (s.t_s - in.robot.t_s);
        states[1 + j].v_mps = peds[j].velocity_mps;
      }
      Eigen::Vector2d a =
          prediction::socialForceAcceleration(params_, c, agents, obstacles_, states, 0);
      // The robot's acceleration limit.
      if (a.norm() > planner_.robot.max_accel_mps2) a *= planner_.robot.max_accel_mps2 / a.norm();
      Eigen::Vector2d v = states[0].v_mps + h * a;
      if (v.norm() > desired_speed_mps_) v *= desired_speed_mps_ / v.norm();
      const planner::PlanResult step = trackVelocity(planner_, s, v, 1);
      controls.push_back(step.controls.front());
      s = step.trajectory.back();
    }
    planner::PlanResult out = controlledTrajectory(planner_, in.robot, controls);
    std::ostringstream os;
    os << "social_force: " << peds.size() << " pedestrians";
    out.message = os.str();
    return out;
  }

 private:
  planner::PlannerOptions planner_;
  prediction::SocialForceParams params_;
  double desired_speed_mps_;
  const planner::PlanningWorld* world_ = nullptr;
  std::vector<prediction::SfmObstacle> obstacles_;
};

}  // namespace

ControllerSpec socialForceSpec() {
  const prediction::SocialForceParams d;
  return {"social_force",
          "the robot moved by the Social Force Model toward its goal (pedestrian repulsion, "
          "obstacle repulsion, relaxation to its desired velocity) within its acceleration and "
          "speed limits",
          {{"desired_speed_mps", 1.2, 0.1, 10.0},
           {"relaxation_time_s", d.relaxation_time_s, 0.05, 10.0},
           {"repulsion_mps2", 5.0, 0.0, 1000.0},
           {"repulsion_range_m", 0.6, 0.01, 10.0},
           {"anisotropy", d.anisotropy, 0.0, 1.0},
           {"obstacle_repulsion_mps2", d.obstacle_repulsion_mps2, 0.0, 1000.0},
           {"obstacle_range_m", d.obstacle_range_m, 0.01, 10.0}},
          [](const Params& p, const planner::PlannerOptions& o) -> std::unique_ptr<Controller> {
            return std::make_unique<SocialForceRobot>(p, o);
          }};
}

}  // namespace detail
}  // namespace covnav::navigation
