#pragma once
// Private: what each controller file gives the registry (controller.cpp), and what they share.

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "covnav/navigation/controller.h"

namespace covnav::navigation::detail {

/// One named parameter of a controller: its default and its closed range.
struct ParamSpec {
  std::string name;
  double value;
  double lo, hi;
};

/// The parameters a controller is made with: every ParamSpec's value, or the settings' one.
using Params = std::map<std::string, double>;

struct ControllerSpec {
  std::string name;
  std::string about;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Controller>(const Params&, const planner::PlannerOptions&)> make;
};

ControllerSpec mpcSpec();
ControllerSpec dwaSpec();
ControllerSpec orcaSpec();
ControllerSpec socialForceSpec();

/// The mpc's last act(): every rollout's target speed, yaw rate and cost (empty for another
/// controller).
struct MpcRolloutCost {
  double speed_mps, yaw_rate_rps, cost;
};
std::vector<MpcRolloutCost> lastMpcCosts(const Controller& controller);

/// The dwa's last choice: its (v, omega) and whether any velocity of the window was admissible
/// (none: it brakes, omega 0).
struct DwaChoice {
  double speed_mps = 0.0, yaw_rate_rps = 0.0;
  bool admissible = false;
};
DwaChoice lastDwaChoice(const Controller& controller);

/// A pedestrian as the reactive controllers see it now: the last observed position and the
/// velocity of the last grid step (the finite difference of the last two samples on the
/// predictor's 0.4 s grid; zero for an agent seen once).
struct Pedestrian {
  int id = -1;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
};
std::vector<Pedestrian> currentPedestrians(const prediction::Observation& observation);

/// The velocity toward the goal along the way around the static map: toward the goal
/// distance's lookahead point 1 m ahead, at the top speed, slowing within the last metre to stop
/// at the goal (speed = v_max * min(1, distance left / 1 m)).
Eigen::Vector2d preferredVelocity(const ControllerInput& input, double max_speed_mps);

}  // namespace covnav::navigation::detail
