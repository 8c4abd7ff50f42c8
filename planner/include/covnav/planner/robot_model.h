#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace covnav::planner {

/// The robot's kinodynamic model. Metres, seconds, radians, world frame.
enum class RobotKind {
  kUnicycle,          ///< state (x, y, theta, v); controls (a, omega): x' = v cos, y' = v sin
  kDoubleIntegrator,  ///< state (x, y, vx, vy); controls (ax, ay)
};

/// "unicycle" or "double_integrator".
std::string robotKindName(RobotKind kind);
/// Parses robotKindName(); throws covnav::Error naming the known kinds otherwise.
RobotKind parseRobotKind(const std::string& name);

/// The robot's shape and limits. Defaults: a 0.3 m disc, v <= 1.2 m/s, |a| <= 1.0 m/s^2,
/// |omega| <= 1.5 rad/s (a small indoor base). validate() bounds each to what a robot among
/// pedestrians can mean: radius at most kMaxRadiusM, and so on.
struct RobotOptions {
  static constexpr double kMaxRadiusM = 5.0;
  static constexpr double kMaxSpeedMps = 10.0;
  static constexpr double kMaxAccelMps2 = 20.0;
  static constexpr double kMaxYawRateRps = 10.0;
  RobotKind kind = RobotKind::kUnicycle;
  double radius_m = 0.3;          ///< the robot is a disc
  double max_speed_mps = 1.2;     ///< |v| (unicycle: 0 <= v <= max, no reversing)
  double max_accel_mps2 = 1.0;    ///< |a| (double integrator: per axis)
  double max_yaw_rate_rps = 1.5;  ///< |omega| (unicycle only)
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// A robot state on the common clock. Unicycle uses (theta, v), the double integrator (vx, vy);
/// both keep the other pair consistent (v = |(vx, vy)|, theta its heading) so callers can read
/// either.
struct RobotState {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
  double v_mps = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double t_s = 0.0;

  Eigen::Vector2d position() const { return {x_m, y_m}; }
  /// Speed |velocity| for either model.
  double speed() const;
  /// True when every field is finite.
  bool finite() const;
};

/// A control held constant over one propagation step: (a, omega) for the unicycle, (ax, ay) for
/// the double integrator.
struct RobotControl {
  double u0 = 0.0;
  double u1 = 0.0;
};

/// Clamps a control to the actuation limits of the model.
RobotControl clampControl(const RobotOptions& robot, const RobotControl& u);

/// Integrates the model from `state` under a constant control for duration_s with the classical
/// fourth-order Runge-Kutta method on sub-steps of at most substep_s. Speed limits are enforced
/// as saturation (the unicycle's v stays in [0, max], the double integrator's |v| <= max). The
/// time advances by duration_s. Fills `samples` (if not null) with the state after every sub-step.
RobotState propagate(const RobotOptions& robot, const RobotState& state, const RobotControl& u,
                     double duration_s, double substep_s = 0.05,
                     std::vector<RobotState>* samples = nullptr);

/// The braking control from a state: full deceleration along the velocity, no turning (none for
/// a double integrator standing or with a velocity that is not finite).
RobotControl brakingControl(const RobotOptions& robot, const RobotState& state);

}  // namespace covnav::planner
