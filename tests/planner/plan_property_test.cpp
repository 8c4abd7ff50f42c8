// Property test of the planner: no plan that claims to be within delta (solved, approximate or the
// braking fallback) violates its constraints, over seeded random scenes. Every plan is re-checked
// by code outside the planner's own checking path:
// - dynamics: the stored controls against the limits of the options, and each step re-integrated
//   from its state by a separate integrator (closed-form speed, 0.1 ms midpoint quadrature) to the
//   next stored state;
// - static collision: the re-integrated path every 1 ms against core::closestPoint (the exact
//   signed distance of each obstacle, not the FCL collision query the planner uses) and the map
//   bounds;
// - joint risk, exact: the largest exact disc probability (collision::discProbability of
//   collision::interpolatePrediction) of any one pedestrian at any instant of a 10 ms grid over
//   [start, horizon end]: a lower bound on P(any collision) for any joint law, which must not
//   exceed the plan's risk_joint (its claimed upper bound) nor delta;
// - joint risk, Monte Carlo: crowds sampled with one persistent draw per pedestrian
//   (scenarios::sampleCrowd, kShared) and the exact continuous closest approach to the
//   re-integrated path; a plan fails when its count of sampled collisions k is implausible under
//   risk_joint: the Chernoff bound on P(Binomial(n, risk_joint) >= k) below kFalseAlarm. (A
//   normal-approximation interval such as Wilson's is not valid at such counts: in an earlier long
//   run it flagged 1 collision in 1000 samples against a bound of 9.3e-6, which has probability
//   0.9 %; 100,000 samples of that plan gave 1 collision, as the bound allows.)
//
// CI runs kDefaultScenes scenes; COVNAV_PLAN_PROPERTY_SCENES=N (and
// COVNAV_PLAN_PROPERTY_FIRST_SEED, COVNAV_PLAN_PROPERTY_MC for the Monte Carlo samples per plan)
// runs the long version (docs/results.md, "Plan property test").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "covnav/collision/disc_probability.h"
#include "covnav/collision/plan_risk.h"
#include "covnav/core/obstacles.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/scenarios/synthetic_crowd.h"

namespace covnav::planner {
namespace {

constexpr int kDefaultScenes = 40;
constexpr int kDefaultMonteCarlo = 400;
constexpr double kFalseAlarm = 1e-6;  // per plan, and for the aggregate over all plans

/// The Chernoff bound on P(X >= k) for X a sum of independent Bernoullis of total mean `mean`:
/// exp(-mean) (e mean / k)^k for k > mean, else 1. Valid for any n (no normal approximation).
double chernoffTail(double mean, double k) {
  if (!(k > mean)) return 1.0;
  if (mean <= 0.0) return 0.0;
  return std::exp(-mean + k * (1.0 + std::log(mean / k)));
}

long envInt(const char* name, long fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end != '\0' || n < 0) throw std::runtime_error(std::string(name) + ": not a count: " + v);
  return n;
}

/// A random planning problem: a synthetic crowd (scenarios::makeSyntheticCrowd with random
/// size, density and uncertainty; sometimes two-component mixtures), random static obstacles
/// clear of start and goal, a random robot, start state and planner options.
struct RandomScene {
  std::uint64_t seed = 0;
  Eigen::Vector2d lo, hi;
  std::vector<core::Obstacle> obstacles;
  std::vector<core::PredictedTrajectory> predictions;
  RobotState start;
  PlanGoal goal;
  PlannerOptions options;
  bool mixtures = false;
  std::string describe() const {
    std::ostringstream os;
    os << "seed " << seed << ": " << predictions.size() << " pedestrians"
       << (mixtures ? " (mixtures)" : "") << ", " << obstacles.size() << " obstacles, "
       << robotKindName(options.robot.kind) << ", " << options.algorithm << ", delta "
       << options.delta << ", " << options.risk.temporalName() << ", " << options.risk.modelName()
       << (options.refine ? "" : ", no refine") << ", " << options.iterations << " iterations";
    return os.str();
  }
};

core::PredictedTrajectory asMixture(const core::PredictedTrajectory& p, double weight,
                                    double spread_mps) {
  core::PredictedTrajectory out = p;
  for (std::size_t k = 0; k < p.steps.size(); ++k) {
    const core::Gaussian2& g = p.steps[k].components().front().gaussian;
    const Eigen::Vector2d step_along =
        k > 0 ? Eigen::Vector2d(g.mean() - p.steps[k - 1].components().front().gaussian.mean())
              : Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d along =
        step_along.norm() > 1e-9 ? step_along.normalized() : Eigen::Vector2d(1.0, 0.0);
    const Eigen::Vector2d across(-along.y(), along.x());
    const double off = spread_mps * p.timeOf(k) - spread_mps * p.t0_s;
    out.steps[k] = core::GaussianMixture2(std::vector<core::GaussianMixture2::Component>{
        {weight, core::Gaussian2(g.mean() + off * across, g.cov())},
        {1.0 - weight, core::Gaussian2(g.mean() - off * across, g.cov())}});
  }
  return out;
}

RandomScene makeRandomScene(std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto uni = [&](double a, double b) { return a + (b - a) * u(rng); };
  RandomScene s;
  s.seed = seed;
  scenarios::SyntheticCrowdOptions so;
  so.seed = seed;
  so.pedestrians = static_cast<int>(std::floor(uni(0.0, 9.0)));
  so.length_m = uni(5.0, 10.0);
  so.half_width_m = uni(2.5, 5.0);
  so.t0_s = uni(-2.0, 20.0);
  so.sigma0_m = uni(0.05, 0.3);
  so.sigma_growth_along_mps = uni(0.05, 0.35);
  so.sigma_growth_across_mps = uni(0.02, 0.2);
  const auto crowd = scenarios::makeSyntheticCrowd(so);
  s.lo = crowd.lo_m;
  s.hi = crowd.hi_m;
  s.predictions = crowd.predictions;
  s.mixtures = u(rng) < 0.25;
  if (s.mixtures) {
    const double w = uni(0.5, 0.85), spread = uni(0.05, 0.3);
    for (auto& p : s.predictions) p = asMixture(p, w, spread);
  }
  // Options: robot, risk, search.
  PlannerOptions& o = s.options;
  o.robot.kind = u(rng) < 0.7 ? RobotKind::kUnicycle : RobotKind::kDoubleIntegrator;
  o.robot.radius_m = uni(0.2, 0.4);
  o.robot.max_speed_mps = uni(0.8, 1.5);
  o.robot.max_accel_mps2 = uni(0.5, 1.5);
  o.robot.max_yaw_rate_rps = uni(1.0, 2.0);
  o.risk.robot_radius_m = o.robot.radius_m;
  o.risk.pedestrian_radius_m = uni(0.2, 0.35);
  const double kinds = u(rng);
  if (kinds < 0.08) {
    o.risk.parseModel("margin:0.3");
  } else if (kinds < 0.25) {
    o.risk.temporal = TemporalModel::kSharedDraw;
  }
  const double deltas[] = {0.01, 0.02, 0.05, 0.1, 0.2};
  o.delta = deltas[static_cast<int>(std::floor(uni(0.0, 5.0)))];
  const char* algorithms[] = {"sst", "sst", "rrt", "kpiece"};
  o.algorithm = algorithms[static_cast<int>(std::floor(uni(0.0, 4.0)))];
  o.refine = u(rng) < 0.7;
  o.refine_iterations = 10;
  o.iterations = static_cast<std::size_t>(uni(200.0, 1200.0));
  o.seed = 1;
  // Start and goal.
  s.start.x_m = crowd.start_m.x();
  s.start.y_m = crowd.start_m.y() + uni(-1.0, 1.0);
  s.start.t_s = so.t0_s + uni(0.0, 0.8);
  s.start.theta_rad = uni(-0.6, 0.6);
  const double v0 = uni(0.0, o.robot.max_speed_mps);
  s.start.v_mps = v0;
  s.start.vx_mps = v0 * std::cos(s.start.theta_rad);
  s.start.vy_mps = v0 * std::sin(s.start.theta_rad);
  s.goal.position_m = crowd.goal_m + Eigen::Vector2d(0.0, uni(-1.0, 1.0));
  s.goal.tolerance_m = uni(0.2, 0.5);
  // Static obstacles of every kind, clear of the start and goal discs by at least 0.3 m.
  const int n_obstacles = static_cast<int>(std::floor(uni(0.0, 5.0)));
  for (int tries = 0; static_cast<int>(s.obstacles.size()) < n_obstacles && tries < 50; ++tries) {
    // Half of them near the straight line from start to goal, where the robot passes.
    const double cy = u(rng) < 0.5 ? uni(-1.5, 1.5) : uni(s.lo.y() + 0.5, s.hi.y() - 0.5);
    const Eigen::Vector2d c(uni(s.lo.x() + 0.5, s.hi.x() - 0.5), cy);
    core::Obstacle ob;
    const double kind = u(rng);
    if (kind < 0.3) {
      ob = core::CircleObstacle{c, uni(0.2, 1.0)};
    } else if (kind < 0.6) {
      ob = core::BoxObstacle{c, {uni(0.1, 0.8), uni(0.1, 0.8)}, uni(-M_PI, M_PI)};
    } else if (kind < 0.8) {
      const double a = uni(-M_PI, M_PI), r = uni(0.3, 0.9);
      ob = core::PolygonObstacle{{c + r * Eigen::Vector2d(std::cos(a), std::sin(a)),
                                  c + r * Eigen::Vector2d(std::cos(a + 2.2), std::sin(a + 2.2)),
                                  c + r * Eigen::Vector2d(std::cos(a + 4.1), std::sin(a + 4.1))}};
    } else {
      const double a = uni(-M_PI, M_PI), half = uni(0.3, 1.2);
      const Eigen::Vector2d d(std::cos(a), std::sin(a));
      ob = core::SegmentObstacle{c - half * d, c + half * d, uni(0.0, 0.2)};
    }
    const double keep = o.robot.radius_m + 0.3;
    if (core::closestPoint(ob, s.start.position()).signed_distance_m < keep ||
        core::closestPoint(ob, s.goal.position_m).signed_distance_m < keep)
      continue;
    s.obstacles.push_back(ob);
  }
  return s;
}

/// The robot's path as re-integrated by the audit: knots every kKnotS on each step.
struct DensePath {
  std::vector<double> t;
  std::vector<Eigen::Vector2d> p;
};

/// What the audit found on one plan.
struct PlanAudit {
  std::vector<std::string> violations;
  double min_clearance_m = std::numeric_limits<double>::infinity();
  double exact_lower = 0.0;  ///< max over instants and pedestrians of the exact disc probability
  double mc_estimate = 0.0;
  double mc_tail = 1.0;  ///< Chernoff bound on P(this many collisions | risk_joint)
  std::size_t mc_samples = 0;
  double max_smooth_error_m = 0.0;         ///< steps that stay off the speed limits
  double max_saturated_error_ratio = 0.0;  ///< steps that reach one: error / tolerance
};

double angleDiff(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

/// Integrates one step of the model independently of planner::propagate. Unicycle: the speed in
/// closed form (v0 + a t, stopped at 0 and at v_max), heading theta0 + omega t, position by the
/// midpoint rule on h; double integrator: semi-implicit Euler on h with the velocity projected
/// back onto |v| <= v_max. Appends (t, p) every `every` sub-steps (and at the end) to *path. Sets
/// *saturated (when not null) when the speed reaches a limit (0 or v_max) during the step.
RobotState integrateStep(const RobotOptions& robot, const RobotState& s0, const RobotControl& u,
                         double duration_s, DensePath* path, bool* saturated = nullptr,
                         double h = 1e-4, int every = 10) {
  const int n = std::max(1, static_cast<int>(std::llround(duration_s / h)));
  const double dt = duration_s / n;
  RobotState s = s0;
  double x = s0.x_m, y = s0.y_m;
  double vx = s0.vx_mps, vy = s0.vy_mps;
  auto speedAt = [&](double tau) {
    return std::clamp(s0.v_mps + u.u0 * tau, 0.0, robot.max_speed_mps);
  };
  bool limit = false;
  for (int i = 1; i <= n; ++i) {
    if (robot.kind == RobotKind::kUnicycle) {
      const double tm = (i - 0.5) * dt;
      const double th = s0.theta_rad + u.u1 * tm;
      x += dt * speedAt(tm) * std::cos(th);
      y += dt * speedAt(tm) * std::sin(th);
    } else {
      const double px = vx, py = vy;
      vx += u.u0 * dt;
      vy += u.u1 * dt;
      const double sp = std::hypot(vx, vy);
      if (sp > robot.max_speed_mps) {
        vx *= robot.max_speed_mps / sp;
        vy *= robot.max_speed_mps / sp;
      }
      limit = limit || sp >= robot.max_speed_mps - 1e-9;
      x += 0.5 * dt * (px + vx);
      y += 0.5 * dt * (py + vy);
    }
    if (path && (i % every == 0 || i == n)) {
      path->t.push_back(s0.t_s + i * dt);
      path->p.emplace_back(x, y);
    }
  }
  if (robot.kind == RobotKind::kUnicycle) {
    const double v_free = s0.v_mps + u.u0 * duration_s;
    limit = v_free <= 1e-9 || v_free >= robot.max_speed_mps - 1e-9 || s0.v_mps <= 1e-9 ||
            s0.v_mps >= robot.max_speed_mps - 1e-9;
  }
  if (saturated) *saturated = limit;
  s.x_m = x;
  s.y_m = y;
  s.t_s = s0.t_s + duration_s;
  if (robot.kind == RobotKind::kUnicycle) {
    s.theta_rad = s0.theta_rad + u.u1 * duration_s;
    s.v_mps = speedAt(duration_s);
    s.vx_mps = s.v_mps * std::cos(s.theta_rad);
    s.vy_mps = s.v_mps * std::sin(s.theta_rad);
  } else {
    s.vx_mps = vx;
    s.vy_mps = vy;
    s.v_mps = std::hypot(vx, vy);
  }
  return s;
}

/// Re-checks one plan against its scene (see the file comment). `mc_samples` = 0 skips the Monte
/// Carlo check.
PlanAudit auditPlan(const RandomScene& scene, const PlanResult& r, std::size_t mc_samples,
                    std::uint64_t mc_seed) {
  PlanAudit a;
  const PlannerOptions& o = scene.options;
  const RobotOptions& robot = o.robot;
  auto fail = [&](const std::string& what) { a.violations.push_back(what); };
  if (r.trajectory.empty() || r.controls.size() + 1 != r.trajectory.size()) {
    fail("trajectory/controls sizes " + std::to_string(r.trajectory.size()) + "/" +
         std::to_string(r.controls.size()));
    return a;
  }
  const RobotState& s0 = r.trajectory.front();
  if ((s0.position() - scene.start.position()).norm() > 1e-9 ||
      std::abs(s0.t_s - scene.start.t_s) > 1e-9 ||
      std::abs(s0.speed() - scene.start.speed()) > 1e-9)
    fail("the plan does not begin at the start state");
  // Dynamics and the path.
  DensePath path;
  path.t.push_back(s0.t_s);
  path.p.push_back(s0.position());
  const double u1_max =
      robot.kind == RobotKind::kUnicycle ? robot.max_yaw_rate_rps : robot.max_accel_mps2;
  for (std::size_t i = 0; i < r.controls.size(); ++i) {
    const RobotState& from = r.trajectory[i];
    const RobotState& to = r.trajectory[i + 1];
    const RobotControl& u = r.controls[i];
    std::ostringstream at;
    at << "step " << i << " (t " << from.t_s << " s): ";
    if (!from.finite() || !to.finite()) fail(at.str() + "state not finite");
    if (!(std::abs(u.u0) <= robot.max_accel_mps2 + 1e-12) || !(std::abs(u.u1) <= u1_max + 1e-12))
      fail(at.str() + "control (" + std::to_string(u.u0) + ", " + std::to_string(u.u1) +
           ") beyond the limits");
    const double dur = to.t_s - from.t_s;
    if (!(dur > 1e-9 && dur <= o.propagation_step_s * o.max_control_steps + 1e-9)) {
      fail(at.str() + "step duration " + std::to_string(dur) + " s");
      return a;
    }
    if (!(to.speed() <= robot.max_speed_mps + 1e-9) ||
        (robot.kind == RobotKind::kUnicycle && !(to.v_mps >= -1e-12)))
      fail(at.str() + "speed " + std::to_string(to.speed()) + " m/s beyond the limit");
    bool saturated = false;
    const RobotState end = integrateStep(robot, from, u, dur, &path, &saturated);
    const double err = (end.position() - to.position()).norm();
    // The planner integrates with RK4 on sub-steps h: on a smooth step its error is far below
    // 1e-6 m; where the speed reaches a limit the acceleration jumps (by at most a_norm, the
    // largest |a|), and RK4 across that kink errs by up to about a_norm h^2 / 2 in position and
    // a_norm h in speed per sub-step (measured: up to 3.9 mm on 0.2 s double-integrator steps
    // at the speed limit, docs/results.md): the tolerance is that bound summed over the step's
    // sub-steps.
    const double h = o.integration_step_s;
    const double n_sub = std::ceil(dur / h - 1e-9);
    const double a_norm = robot.kind == RobotKind::kUnicycle
                              ? robot.max_accel_mps2
                              : std::sqrt(2.0) * robot.max_accel_mps2;
    const double tol_p = saturated ? 0.5 * a_norm * h * h * n_sub : 1e-6;
    const double tol_v = saturated ? a_norm * h : 1e-6;
    (saturated ? a.max_saturated_error_ratio : a.max_smooth_error_m) =
        std::max(saturated ? a.max_saturated_error_ratio : a.max_smooth_error_m,
                 saturated ? err / tol_p : err);
    const bool off =
        err > tol_p || std::abs(end.speed() - to.speed()) > tol_v ||
        (robot.kind == RobotKind::kUnicycle && angleDiff(end.theta_rad, to.theta_rad) > 1e-6);
    if (off) {
      std::ostringstream os;
      os << at.str() << "the next state is not where the control leads: position off by " << err
         << " m (tolerance " << tol_p << (saturated ? ", at a speed limit" : "") << "), speed "
         << to.speed() << " vs " << end.speed();
      fail(os.str());
    }
  }
  // Static obstacles and bounds on the dense path (knots every 1 ms: at most 1.5 mm apart).
  for (std::size_t k = 0; k < path.p.size(); ++k) {
    const Eigen::Vector2d& p = path.p[k];
    if ((p.array() < scene.lo.array() - 1e-3).any() ||
        (p.array() > scene.hi.array() + 1e-3).any()) {
      std::ostringstream os;
      os << "t " << path.t[k] << " s: centre (" << p.x() << ", " << p.y() << ") outside the map";
      fail(os.str());
      break;
    }
    for (std::size_t j = 0; j < scene.obstacles.size(); ++j) {
      const double c = core::closestPoint(scene.obstacles[j], p).signed_distance_m - robot.radius_m;
      a.min_clearance_m = std::min(a.min_clearance_m, c);
      if (c < -1e-3) {
        std::ostringstream os;
        os << "t " << path.t[k] << " s: the robot overlaps obstacle " << j << " by " << -c << " m";
        fail(os.str());
        k = path.p.size();
        break;
      }
    }
  }
  // The plan's horizon end: the options' horizon cut to where every prediction ends.
  double t_end = s0.t_s + o.horizon_s;
  for (const auto& p : scene.predictions) t_end = std::min(t_end, p.timeOf(p.horizon() - 1));
  // "solved": the plan ends in the goal region or at the horizon.
  const RobotState& last = r.trajectory.back();
  if (r.status == PlanStatus::kSolved &&
      (last.position() - scene.goal.position_m).norm() > scene.goal.tolerance_m + 1e-9 &&
      last.t_s < t_end - 1e-9) {
    std::ostringstream os;
    os << "solved, but the plan ends at t " << last.t_s << " s (horizon end " << t_end << " s), "
       << (last.position() - scene.goal.position_m).norm() << " m from the goal";
    fail(os.str());
  }
  // Risk: only probabilistic promises, over [start, horizon end].
  if (o.risk.kind != RiskModelKind::kChance || scene.predictions.empty()) return a;
  const double radius = robot.radius_m + o.risk.pedestrian_radius_m;
  DensePath window;
  for (std::size_t k = 0; k < path.t.size(); ++k) {
    if (path.t[k] > t_end + 1e-12) {
      // The last knot exactly at t_end (linear between knots 1 ms apart).
      const double f = (t_end - path.t[k - 1]) / (path.t[k] - path.t[k - 1]);
      window.t.push_back(t_end);
      window.p.push_back(path.p[k - 1] + f * (path.p[k] - path.p[k - 1]));
      break;
    }
    window.t.push_back(path.t[k]);
    window.p.push_back(path.p[k]);
  }
  for (std::size_t k = 0; k < window.t.size(); k += 10) {  // every 10 ms
    for (const auto& pred : scene.predictions) {
      const double pk = collision::discProbability(
          collision::interpolatePrediction(pred, window.t[k]), window.p[k], radius);
      a.exact_lower = std::max(a.exact_lower, pk);
    }
  }
  if (a.exact_lower > r.risk_joint + 1e-9 || a.exact_lower > o.delta + 1e-9) {
    std::ostringstream os;
    os << "an instant's exact collision probability " << a.exact_lower
       << " exceeds the plan's bound " << r.risk_joint << " (delta " << o.delta << ")";
    fail(os.str());
  }
  if (mc_samples == 0) return a;
  // Monte Carlo: knots every 20 ms for the closest approach (the path's bend between them is
  // under 0.1 mm).
  DensePath coarse;
  for (std::size_t k = 0; k < window.t.size(); k += 20) {
    coarse.t.push_back(window.t[k]);
    coarse.p.push_back(window.p[k]);
  }
  if (coarse.t.back() != window.t.back()) {
    coarse.t.push_back(window.t.back());
    coarse.p.push_back(window.p.back());
  }
  std::mt19937_64 rng(mc_seed);
  std::size_t hits = 0;
  for (std::size_t n = 0; n < mc_samples; ++n) {
    const auto crowd =
        scenarios::sampleCrowd(scene.predictions, scenarios::TemporalCorrelation::kShared, rng);
    for (std::size_t i = 0; i < crowd.size(); ++i) {
      if (scenarios::sampledCollision(coarse.t, coarse.p, scene.predictions[i], crowd[i], radius)) {
        ++hits;
        break;
      }
    }
  }
  const double nn = static_cast<double>(mc_samples);
  a.mc_samples = mc_samples;
  a.mc_estimate = static_cast<double>(hits) / nn;
  a.mc_tail = chernoffTail(nn * r.risk_joint, static_cast<double>(hits));
  if (a.mc_tail < kFalseAlarm) {
    std::ostringstream os;
    os << "Monte Carlo collision frequency " << a.mc_estimate << " (" << hits << "/" << mc_samples
       << ", probability at most " << a.mc_tail << " under the bound) exceeds the plan's bound "
       << r.risk_joint;
    fail(os.str());
  }
  return a;
}

PlanResult planScene(const RandomScene& s) {
  const PlanningWorld world(s.lo, s.hi, s.obstacles);
  return RiskAwarePlanner().plan(s.start, s.goal, s.predictions, world, s.options);
}

bool claimsWithinDelta(const PlanResult& r) {
  return r.safe() || r.status == PlanStatus::kFallback;
}

// The audit itself can fail: each kind of broken plan is caught.
TEST(PlanProperty, AuditCatchesBrokenPlans) {
  RandomScene s;
  s.lo = {-2.0, -3.0};
  s.hi = {12.0, 3.0};
  s.options.iterations = 800;
  s.options.delta = 0.05;
  s.options.horizon_s = 4.8;  // the audit's span: the 24 steps of the straight line below
  s.goal.position_m = {10.0, 0.0};
  s.start.t_s = 0.0;
  // A pedestrian standing still on the straight line at x = 5.
  core::PredictedTrajectory ped;
  ped.agent_id = 1;
  ped.dt_s = 0.4;
  for (int k = 1; k <= 12; ++k)
    ped.steps.emplace_back(core::Gaussian2({5.0, 0.0}, 0.04 * Eigen::Matrix2d::Identity()));
  s.predictions = {ped};
  s.obstacles = {core::CircleObstacle{{3.0, -2.0}, 0.5}};
  // A straight line at full speed: through the pedestrian.
  PlanResult straight;
  straight.delta = s.options.delta;
  RobotState st = s.start;
  straight.trajectory.push_back(st);
  for (int i = 0; i < 24; ++i) {
    const RobotControl u{i < 6 ? 1.0 : 0.0, 0.0};
    st = propagate(s.options.robot, st, u, 0.2);
    straight.controls.push_back(u);
    straight.trajectory.push_back(st);
  }
  straight.risk_joint = 0.01;  // a false claim
  const PlanAudit risky = auditPlan(s, straight, 500, 1);
  ASSERT_EQ(risky.violations.size(), 2u) << ::testing::PrintToString(risky.violations);
  EXPECT_NE(risky.violations[0].find("exact collision probability"), std::string::npos);
  EXPECT_NE(risky.violations[1].find("Monte Carlo"), std::string::npos);
  EXPECT_GT(risky.exact_lower, 0.9);
  // The same path with no pedestrian is clean; with an obstacle on it, it is not.
  s.predictions.clear();
  EXPECT_TRUE(auditPlan(s, straight, 0, 1).violations.empty());
  s.obstacles.push_back(core::BoxObstacle{{3.0, 0.35}, {0.2, 0.2}, 0.3});
  const PlanAudit hit = auditPlan(s, straight, 0, 1);
  ASSERT_EQ(hit.violations.size(), 1u);
  EXPECT_NE(hit.violations[0].find("overlaps obstacle 1"), std::string::npos);
  s.obstacles.pop_back();
  // A control over the limit, a state the control does not lead to, a speed over the limit.
  PlanResult bad = straight;
  bad.controls[3].u1 = 2.0 * s.options.robot.max_yaw_rate_rps;
  EXPECT_NE(auditPlan(s, bad, 0, 1).violations.at(0).find("beyond the limits"), std::string::npos);
  bad = straight;
  bad.trajectory[10].y_m += 0.01;
  EXPECT_NE(auditPlan(s, bad, 0, 1).violations.at(0).find("not where the control leads"),
            std::string::npos);
  bad = straight;
  bad.trajectory[12].v_mps = bad.trajectory[12].vx_mps = s.options.robot.max_speed_mps + 0.1;
  EXPECT_NE(auditPlan(s, bad, 0, 1).violations.at(0).find("speed"), std::string::npos);
  // A "solved" plan that stops short of goal and horizon.
  bad = straight;
  bad.status = PlanStatus::kSolved;
  bad.trajectory.resize(10);
  bad.controls.resize(9);
  EXPECT_NE(auditPlan(s, bad, 0, 1).violations.at(0).find("solved, but"), std::string::npos);
  // Leaving the map.
  s.hi.x() = 4.0;
  EXPECT_NE(auditPlan(s, straight, 0, 1).violations.at(0).find("outside the map"),
            std::string::npos);
}

// The integrator of the audit agrees with the planner's RK4 on smooth controls (below the speed
// limit) to 1e-6 m: the tolerance of the dynamics check is set by the speed-limit kink alone.
TEST(PlanProperty, AuditIntegratorMatchesThePlannerAwayFromLimits) {
  for (RobotKind kind : {RobotKind::kUnicycle, RobotKind::kDoubleIntegrator}) {
    RobotOptions robot;
    robot.kind = kind;
    RobotState s;
    s.theta_rad = 0.4;
    s.v_mps = 0.5;
    s.vx_mps = 0.5 * std::cos(0.4);
    s.vy_mps = 0.5 * std::sin(0.4);
    const RobotControl u{0.3, kind == RobotKind::kUnicycle ? 0.9 : -0.2};
    const RobotState a = propagate(robot, s, u, 1.0, 0.05);
    bool saturated = true;
    const RobotState b = integrateStep(robot, s, u, 1.0, nullptr, &saturated);
    EXPECT_FALSE(saturated);
    EXPECT_LT((a.position() - b.position()).norm(), 1e-6) << robotKindName(kind);
    EXPECT_NEAR(a.speed(), b.speed(), 1e-9) << robotKindName(kind);
  }
}

TEST(PlanProperty, NoPlanWithinDeltaViolatesItsConstraints) {
  const long scenes = envInt("COVNAV_PLAN_PROPERTY_SCENES", kDefaultScenes);
  const long first = envInt("COVNAV_PLAN_PROPERTY_FIRST_SEED", 1);
  const long mc = envInt("COVNAV_PLAN_PROPERTY_MC", kDefaultMonteCarlo);
  int claimed = 0, solved = 0, approximate = 0, fallback = 0, other = 0, violations = 0;
  int risk_checked = 0;
  double worst_exact_ratio = 0.0, min_mc_tail = 1.0, max_mc_ratio = 0.0, min_clearance = 1e9;
  double smooth_err = 0.0;
  double saturated_ratio = 0.0;
  std::size_t mc_hits_total = 0, mc_samples_total = 0;
  double bound_sum = 0.0;
  for (long seed = first; seed < first + scenes; ++seed) {
    if ((seed - first) % 250 == 249) std::cerr << "[plan property] seed " << seed << "\n";
    const RandomScene scene = makeRandomScene(static_cast<std::uint64_t>(seed));
    restartRandomSeed(static_cast<std::uint32_t>(seed));
    const PlanResult r = planScene(scene);
    if (r.status == PlanStatus::kSolved)
      ++solved;
    else if (r.status == PlanStatus::kApproximate)
      ++approximate;
    else if (r.status == PlanStatus::kFallback)
      ++fallback;
    else
      ++other;
    if (!claimsWithinDelta(r)) continue;
    ++claimed;
    EXPECT_LE(r.risk_joint, scene.options.delta + 1e-12) << scene.describe();
    const PlanAudit a = auditPlan(scene, r, static_cast<std::size_t>(mc), seed);
    for (const auto& v : a.violations) {
      ++violations;
      ADD_FAILURE() << scene.describe() << " [" << planStatusName(r.status) << "]: " << v;
    }
    min_clearance = std::min(min_clearance, a.min_clearance_m);
    smooth_err = std::max(smooth_err, a.max_smooth_error_m);
    saturated_ratio = std::max(saturated_ratio, a.max_saturated_error_ratio);
    if (scene.options.risk.kind == RiskModelKind::kChance && !scene.predictions.empty()) {
      ++risk_checked;
      worst_exact_ratio = std::max(worst_exact_ratio, a.exact_lower / scene.options.delta);
      min_mc_tail = std::min(min_mc_tail, a.mc_tail);
      if (r.risk_joint > 0.0) max_mc_ratio = std::max(max_mc_ratio, a.mc_estimate / r.risk_joint);
      mc_hits_total += static_cast<std::size_t>(std::llround(a.mc_estimate * a.mc_samples));
      mc_samples_total += a.mc_samples;
      bound_sum += r.risk_joint * static_cast<double>(a.mc_samples);
    }
  }
  std::cout << "[plan property] scenes " << scenes << " (seeds " << first << ".."
            << first + scenes - 1 << "): solved " << solved << ", approximate " << approximate
            << ", fallback " << fallback << ", other " << other << "; audited " << claimed
            << " (risk on " << risk_checked << "), violations " << violations
            << "; max exact instant / delta " << worst_exact_ratio
            << ", max MC frequency / risk_joint " << max_mc_ratio << " (smallest Chernoff tail "
            << min_mc_tail << ")"
            << "; Monte Carlo collisions " << mc_hits_total << " / " << mc_samples_total
            << " samples against " << bound_sum << " bounded; min static clearance "
            << min_clearance << " m; re-integration: largest error " << smooth_err
            << " m off the speed limits, largest error / tolerance " << saturated_ratio
            << " at them\n";
  EXPECT_EQ(violations, 0);
  // In aggregate: each plan's collision probability is at most its risk_joint, so the total count
  // of sampled collisions is dominated by a sum of independent Bernoullis of total mean bound_sum.
  EXPECT_GE(chernoffTail(bound_sum, static_cast<double>(mc_hits_total)), kFalseAlarm)
      << mc_hits_total << " sampled collisions against a bounded " << bound_sum;
  // The scenes are solvable in the main: at least half get a plan within delta.
  EXPECT_GE(2 * (solved + approximate), scenes);
}

/// The robot at a seeded crowd's start, heading for its goal, at 0 to 1.2 m/s by the seed, at the
/// predictions' t0.
RobotState seededStart(const scenarios::SyntheticCrowd& crowd, std::uint64_t seed) {
  RobotState start;
  start.x_m = crowd.start_m.x();
  start.y_m = crowd.start_m.y();
  start.theta_rad =
      std::atan2(crowd.goal_m.y() - crowd.start_m.y(), crowd.goal_m.x() - crowd.start_m.x());
  start.v_mps = 0.3 * static_cast<double>(seed % 5);
  start.t_s = crowd.predictions.empty() ? 0.0 : crowd.predictions.front().t0_s;
  return start;
}

// Risk bounded where the robot commits (PlannerOptions::commit_s): over seeded crowds, every plan
// within delta ends its committed segment where a contingency within budget exists: the bounds of
// the committed steps plus braking at full deceleration from the segment's end (integrated here
// apart from the planner: closed-form braking steps, CrowdRisk::intervalRisk over each 0.2 s step
// with the robot's travel from the step's midpoint) stay within delta, or the plan's own rest
// does (its whole bound within delta), and risk_joint, the plan's promise, is at least the
// committed steps' bound. So the next cycle, under the same predictions, can always brake or go
// on within its budget (recursive feasibility).
TEST(PlanProperty, EveryCommittedSegmentEndsWhereAContingencyStaysWithinBudget) {
  int checked = 0, by_braking = 0, by_rest = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    scenarios::SyntheticCrowdOptions so;
    so.seed = seed;
    so.pedestrians = 4 + static_cast<int>(seed % 9);
    const auto crowd = scenarios::makeSyntheticCrowd(so);
    const PlanningWorld world(crowd.lo_m, crowd.hi_m, {});
    PlannerOptions o;
    o.iterations = 300;
    o.refine_iterations = 5;
    o.commit_s = 0.4;
    o.delta = seed % 2 == 0 ? 0.05 : 0.01;
    o.seed = static_cast<std::uint32_t>(seed);
    restartRandomSeed(static_cast<std::uint32_t>(seed));
    const RobotState start = seededStart(crowd, seed);
    const PlanResult r =
        RiskAwarePlanner().plan(start, {crowd.goal_m, 0.3}, crowd.predictions, world, o);
    if (!r.safe() || r.trajectory.size() < 3) continue;
    CrowdRiskOptions ro = o.risk;
    ro.robot_radius_m = o.robot.radius_m;
    const CrowdRisk risk(crowd.predictions, ro);
    // The committed segment: the first two 0.2 s steps.
    const double committed = r.risk_per_step[0] + r.risk_per_step[1];
    // Braking from the state at 0.4 s, step by step until the robot stands.
    RobotState x = r.trajectory[2];
    double braking = 0.0;
    for (int k = 0; k < 40 && x.speed() > 1e-6; ++k) {
      std::vector<RobotState> samples;
      const RobotState next =
          propagate(o.robot, x, brakingControl(o.robot, x), 0.2, 0.05, &samples);
      // The midpoint position (linear between sub-steps) and the largest distance from it, plus
      // half a sub-step's travel at full speed (the planner's sub-step inflation).
      const double tm = x.t_s + 0.1;
      std::vector<RobotState> knots = {x};
      knots.insert(knots.end(), samples.begin(), samples.end());
      Eigen::Vector2d mid = knots.back().position();
      for (std::size_t i = 1; i < knots.size(); ++i)
        if (knots[i].t_s >= tm - 1e-12) {
          const double a = (tm - knots[i - 1].t_s) / (knots[i].t_s - knots[i - 1].t_s);
          mid = knots[i - 1].position() + a * (knots[i].position() - knots[i - 1].position());
          break;
        }
      double travel = 0.0;
      for (const auto& q : knots) travel = std::max(travel, (q.position() - mid).norm());
      braking += risk.intervalRisk(x.t_s, x.t_s + 0.2, mid, travel + 0.5 * 1.2 * 0.05);
      x = next;
    }
    // Or the plan's own rest: its whole bound within delta.
    double whole = 0.0;
    for (double q : r.risk_per_step) whole += q;
    const bool brakes = committed + braking <= o.delta + 1e-9;
    const bool continues = whole <= o.delta + 1e-9;
    EXPECT_TRUE(brakes || continues) << "seed " << seed << ": committed " << committed
                                     << ", braking " << braking << ", whole plan " << whole;
    by_braking += brakes ? 1 : 0;
    by_rest += !brakes && continues ? 1 : 0;
    EXPECT_GE(r.risk_joint + 1e-9, std::min(1.0, committed)) << "seed " << seed;
    ++checked;
  }
  std::cout << "[commit] " << checked << " plans: " << by_braking << " can brake within delta, "
            << by_rest << " more only continue within it\n";
  EXPECT_GE(checked, 20);
}

// The executed part's own delta (PlannerOptions::executed_delta, what the navigation loop charges
// against its allocation): over seeded crowds, every plan within delta keeps its first 0.4 s (two
// 0.2 s steps) within executed_delta and its whole horizon within delta, and the same scenes
// planned without it give plans whose executed part exceeds executed_delta (the constraint binds).
TEST(PlanProperty, TheExecutedPartStaysWithinItsOwnDeltaAndTheWholePlanWithinDelta) {
  int checked = 0, unconstrained_over = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    scenarios::SyntheticCrowdOptions so;
    so.seed = seed;
    so.pedestrians = 6 + static_cast<int>(seed % 9);
    const auto crowd = scenarios::makeSyntheticCrowd(so);
    const PlanningWorld world(crowd.lo_m, crowd.hi_m, {});
    const RobotState start = seededStart(crowd, seed);
    // Someone walking at the robot from 1.8 m ahead (off its line by -0.4, 0 or 0.4 m): the
    // plan's first 0.4 s carries risk unless it keeps clear of them from the start.
    const Eigen::Vector2d heading(std::cos(start.theta_rad), std::sin(start.theta_rad));
    const Eigen::Vector2d side(-heading.y(), heading.x());
    const Eigen::Vector2d p0 =
        crowd.start_m + 1.8 * heading + 0.4 * (static_cast<double>(seed % 3) - 1.0) * side;
    std::vector<core::PredictedTrajectory> predictions = crowd.predictions;
    core::PredictedTrajectory oncoming;
    oncoming.agent_id = 10000;
    oncoming.t0_s = start.t_s;
    oncoming.dt_s = 0.4;
    for (int k = 1; k <= 12; ++k) {
      const double sd = 0.15 * (1.0 + 0.2 * k);
      oncoming.steps.emplace_back(
          core::Gaussian2(p0 - 0.4 * k * heading, sd * sd * Eigen::Matrix2d::Identity()));
    }
    predictions.push_back(oncoming);
    for (const bool constrained : {true, false}) {
      PlannerOptions o;
      o.iterations = 300;
      o.refine_iterations = 5;
      o.delta = 0.3;
      o.executed_delta = constrained ? 1e-3 : 0.0;
      o.executed_s = 0.4;
      o.seed = static_cast<std::uint32_t>(seed);
      restartRandomSeed(static_cast<std::uint32_t>(seed));
      const PlanResult r =
          RiskAwarePlanner().plan(start, {crowd.goal_m, 0.3}, predictions, world, o);
      if (!r.safe() || r.risk_per_step.size() < 2) continue;
      ASSERT_GE(r.trajectory.size(), 3u);
      EXPECT_NEAR(r.trajectory[2].t_s - start.t_s, 0.4, 1e-9);
      const double executed = r.risk_per_step[0] + r.risk_per_step[1];
      double whole = 0.0;
      for (double q : r.risk_per_step) whole += q;
      EXPECT_LE(whole, o.delta * (1.0 + 1e-9)) << "seed " << seed;
      if (constrained) {
        EXPECT_LE(executed, o.executed_delta * (1.0 + 1e-9)) << "seed " << seed;
        ++checked;
      } else {
        unconstrained_over += executed > 1e-3 ? 1 : 0;
      }
    }
  }
  std::cout << "[executed] " << checked << " plans checked; " << unconstrained_over
            << " plans made without the executed part's delta exceed it\n";
  EXPECT_GE(checked, 20);
  EXPECT_GE(unconstrained_over, 3);
}

TEST(PlanProperty, TheExecutedPartsDeltaIsValidated) {
  PlannerOptions o;
  o.executed_delta = 0.06;  // above delta 0.05
  EXPECT_NE(o.validate().find("executed"), std::string::npos);
  o.executed_delta = 0.01;
  EXPECT_EQ(o.validate(), "");
  o.executed_s = 0.0;
  EXPECT_NE(o.validate().find("executed"), std::string::npos);
  o.executed_s = 3.0;  // past the 2.4 s horizon
  EXPECT_NE(o.validate().find("executed"), std::string::npos);
}

}  // namespace
}  // namespace covnav::planner
