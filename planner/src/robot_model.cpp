#include "covnav/planner/robot_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::planner {

std::string robotKindName(RobotKind kind) {
  return kind == RobotKind::kUnicycle ? "unicycle" : "double_integrator";
}

RobotKind parseRobotKind(const std::string& name) {
  if (name == "unicycle") return RobotKind::kUnicycle;
  if (name == "double_integrator") return RobotKind::kDoubleIntegrator;
  throw Error("unknown robot model '" + name + "' (known: unicycle, double_integrator)");
}

std::string RobotOptions::validate() const {
  std::ostringstream os;
  auto positive = [&](double v, double hi, const char* what) {
    if (os.tellp() == 0 && (!(v > 0.0) || !(v <= hi)))
      os << what << " must be in (0, " << hi << "], got " << v;
  };
  positive(radius_m, kMaxRadiusM, "robot radius (m)");
  positive(max_speed_mps, kMaxSpeedMps, "max speed (m/s)");
  positive(max_accel_mps2, kMaxAccelMps2, "max acceleration (m/s^2)");
  positive(max_yaw_rate_rps, kMaxYawRateRps, "max yaw rate (rad/s)");
  return os.str();
}

double RobotState::speed() const { return std::hypot(vx_mps, vy_mps); }

bool RobotState::finite() const {
  return std::isfinite(x_m) && std::isfinite(y_m) && std::isfinite(theta_rad) &&
         std::isfinite(v_mps) && std::isfinite(vx_mps) && std::isfinite(vy_mps) &&
         std::isfinite(t_s);
}

RobotControl clampControl(const RobotOptions& robot, const RobotControl& u) {
  RobotControl c;
  c.u0 = std::clamp(u.u0, -robot.max_accel_mps2, robot.max_accel_mps2);
  const double second =
      robot.kind == RobotKind::kUnicycle ? robot.max_yaw_rate_rps : robot.max_accel_mps2;
  c.u1 = std::clamp(u.u1, -second, second);
  return c;
}

namespace {

// Unicycle: s = (x, y, theta, v). The acceleration is cut where it would push v past a limit.
using Vec4 = std::array<double, 4>;

Vec4 unicycleDerivative(const RobotOptions& robot, const Vec4& s, const RobotControl& u) {
  double a = u.u0;
  if ((s[3] >= robot.max_speed_mps && a > 0.0) || (s[3] <= 0.0 && a < 0.0)) a = 0.0;
  const double v = std::clamp(s[3], 0.0, robot.max_speed_mps);
  return {v * std::cos(s[2]), v * std::sin(s[2]), u.u1, a};
}

// Double integrator: s = (x, y, vx, vy). The acceleration component along the velocity is cut
// at the speed limit.
Vec4 doubleIntegratorDerivative(const RobotOptions& robot, const Vec4& s, const RobotControl& u) {
  double ax = u.u0, ay = u.u1;
  const double speed = std::hypot(s[2], s[3]);
  if (speed >= robot.max_speed_mps && speed > 0.0) {
    const double along = (ax * s[2] + ay * s[3]) / speed;
    if (along > 0.0) {
      ax -= along * s[2] / speed;
      ay -= along * s[3] / speed;
    }
  }
  return {s[2], s[3], ax, ay};
}

Vec4 axpy(const Vec4& s, double h, const Vec4& d) {
  return {s[0] + h * d[0], s[1] + h * d[1], s[2] + h * d[2], s[3] + h * d[3]};
}

RobotState fromVec(const RobotOptions& robot, const Vec4& s, double t) {
  RobotState out;
  out.x_m = s[0];
  out.y_m = s[1];
  out.t_s = t;
  if (robot.kind == RobotKind::kUnicycle) {
    out.theta_rad = std::remainder(s[2], 2.0 * M_PI);
    out.v_mps = std::clamp(s[3], 0.0, robot.max_speed_mps);
    out.vx_mps = out.v_mps * std::cos(out.theta_rad);
    out.vy_mps = out.v_mps * std::sin(out.theta_rad);
  } else {
    double vx = s[2], vy = s[3];
    const double speed = std::hypot(vx, vy);
    if (speed > robot.max_speed_mps) {
      vx *= robot.max_speed_mps / speed;
      vy *= robot.max_speed_mps / speed;
    }
    out.vx_mps = vx;
    out.vy_mps = vy;
    out.v_mps = std::hypot(vx, vy);
    out.theta_rad = out.v_mps > 1e-9 ? std::atan2(vy, vx) : 0.0;
  }
  return out;
}

}  // namespace

RobotState propagate(const RobotOptions& robot, const RobotState& state, const RobotControl& u_in,
                     double duration_s, double substep_s, std::vector<RobotState>* samples) {
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s) || !(substep_s > 0.0)) {
    std::ostringstream os;
    os << "propagate: duration must be finite and >= 0 and the sub-step > 0, got " << duration_s
       << " and " << substep_s;
    throw Error(os.str());
  }
  const RobotControl u = clampControl(robot, u_in);
  const bool unicycle = robot.kind == RobotKind::kUnicycle;
  Vec4 s = unicycle ? Vec4{state.x_m, state.y_m, state.theta_rad, state.v_mps}
                    : Vec4{state.x_m, state.y_m, state.vx_mps, state.vy_mps};
  auto f = [&](const Vec4& x) {
    return unicycle ? unicycleDerivative(robot, x, u) : doubleIntegratorDerivative(robot, x, u);
  };
  const int n = std::max(1, static_cast<int>(std::ceil(duration_s / substep_s - 1e-9)));
  const double h = duration_s / n;
  double t = state.t_s;
  if (samples) samples->clear();
  for (int i = 0; i < n; ++i) {
    const Vec4 k1 = f(s);
    const Vec4 k2 = f(axpy(s, 0.5 * h, k1));
    const Vec4 k3 = f(axpy(s, 0.5 * h, k2));
    const Vec4 k4 = f(axpy(s, h, k3));
    for (int j = 0; j < 4; ++j) s[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    // Saturate (the derivative already stops at the limits; this removes round-off past them).
    if (unicycle) {
      s[3] = std::clamp(s[3], 0.0, robot.max_speed_mps);
    } else {
      const double speed = std::hypot(s[2], s[3]);
      if (speed > robot.max_speed_mps) {
        s[2] *= robot.max_speed_mps / speed;
        s[3] *= robot.max_speed_mps / speed;
      }
    }
    t = state.t_s + (i + 1) * h;
    if (samples) samples->push_back(fromVec(robot, s, t));
  }
  return fromVec(robot, s, state.t_s + duration_s);
}

RobotControl brakingControl(const RobotOptions& robot, const RobotState& state) {
  if (robot.kind == RobotKind::kUnicycle) return {-robot.max_accel_mps2, 0.0};
  const double speed = state.speed();
  if (!(speed >= 1e-9)) return {0.0, 0.0};  // standing, or a velocity that is not finite
  return {-robot.max_accel_mps2 * state.vx_mps / speed,
          -robot.max_accel_mps2 * state.vy_mps / speed};
}

}  // namespace covnav::planner
