#include "refinement.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "covnav/collision/risk_costs.h"

namespace covnav::planner::detail {

namespace {

/// Weights of the refinement's residual groups (relative to the objective's seconds).
constexpr double kSmoothWeight = 0.05;
constexpr double kSpeedHingeWeight = 100.0;
constexpr double kClearanceWeight = 50.0;
constexpr double kBarrierWeight = 0.5;
constexpr double kBarrierSafeDistance = 3.0;
/// Components farther than this (inflated Mahalanobis distance) from the initial position at
/// a step get no barrier residual.
constexpr double kBarrierActiveDistance = 6.0;

struct Barrier {
  int step;  // the barrier acts on the position after control `step`
  collision::MahalanobisBarrierCost cost;
  // The risk term of the objective for this component: 0.5 r^2 = w * weight * P_halfplane(p),
  // the half-plane bound of the interval's inflated disc (collision::logHalfPlaneBound).
  double risk_scale;  // 2 w weight
  Eigen::Vector2d mean;
  Eigen::Matrix2d cov;
  double inflated_radius_m;
};

class RolloutCost {
 public:
  RolloutCost(const RefineRequest& request, std::vector<Barrier> barriers)
      : request_(request),
        barriers_(std::move(barriers)),
        clearance_(&request.world->field(), request.options->robot.radius_m, 0.1,
                   {kClearanceWeight, 8.0}) {}

  int residualCount() const {
    const int n = static_cast<int>(request_.controls.size());
    return 2 * n + 2 * std::max(0, n - 1) + 2 * n + n + 2 * static_cast<int>(barriers_.size()) + 1;
  }

  template <typename T>
  bool operator()(T const* const* u, T* residual) const {
    using std::sqrt;
    const PlannerOptions& opt = *request_.options;
    const RobotOptions& robot = opt.robot;
    const bool unicycle = robot.kind == RobotKind::kUnicycle;
    const int n = static_cast<int>(request_.controls.size());
    const double dt = opt.propagation_step_s;
    const int sub = std::max(1, static_cast<int>(std::ceil(dt / opt.integration_step_s - 1e-9)));
    const double h = dt / sub;
    const double u1_max = unicycle ? robot.max_yaw_rate_rps : robot.max_accel_mps2;
    T s[4];
    const RobotState& st = request_.start;
    s[0] = T(st.x_m);
    s[1] = T(st.y_m);
    s[2] = T(unicycle ? st.theta_rad : st.vx_mps);
    s[3] = T(unicycle ? st.v_mps : st.vy_mps);
    int r = 0;
    std::vector<T> px(n), py(n);
    for (int k = 0; k < n; ++k) {
      const T a = u[k][0], b = u[k][1];
      integrateControl(unicycle, a, b, sub, h, s);
      px[k] = s[0];
      py[k] = s[1];
      stepResiduals(s, a, b, residual, r);
    }
    for (int k = 1; k < n; ++k) {
      residual[r++] = T(sqrt(kSmoothWeight)) * (u[k][0] - u[k - 1][0]) / T(robot.max_accel_mps2);
      residual[r++] = T(sqrt(kSmoothWeight)) * (u[k][1] - u[k - 1][1]) / T(u1_max);
    }
    barrierResiduals(px, py, residual, r);
    // Progress: the cost-to-go at the end, |p_N - goal| / v_max (0.5 r^2 of one residual).
    const T gx = px[n - 1] - T(request_.goal.position_m.x());
    const T gy = py[n - 1] - T(request_.goal.position_m.y());
    residual[r++] = sqrt(T(2.0 / robot.max_speed_mps) * sqrt(gx * gx + gy * gy + T(1e-6)));
    return true;
  }

 private:
  /// Advances the state s (x, y and theta, v or vx, vy) by one control (a, b): sub classic
  /// Runge-Kutta steps of h seconds.
  template <typename T>
  static void integrateControl(bool unicycle, const T& a, const T& b, int sub, double h, T* s) {
    using std::cos;
    using std::sin;
    auto deriv = [&](const T* x, T* d) {
      if (unicycle) {
        d[0] = x[3] * cos(x[2]);
        d[1] = x[3] * sin(x[2]);
        d[2] = b;
        d[3] = a;
      } else {
        d[0] = x[2];
        d[1] = x[3];
        d[2] = a;
        d[3] = b;
      }
    };
    for (int i = 0; i < sub; ++i) {
      T k1[4], k2[4], k3[4], k4[4], tmp[4];
      deriv(s, k1);
      for (int j = 0; j < 4; ++j) tmp[j] = s[j] + T(0.5 * h) * k1[j];
      deriv(tmp, k2);
      for (int j = 0; j < 4; ++j) tmp[j] = s[j] + T(0.5 * h) * k2[j];
      deriv(tmp, k3);
      for (int j = 0; j < 4; ++j) tmp[j] = s[j] + T(h) * k3[j];
      deriv(tmp, k4);
      for (int j = 0; j < 4; ++j)
        s[j] += T(h / 6.0) * (k1[j] + T(2.0) * k2[j] + T(2.0) * k3[j] + k4[j]);
    }
  }

  /// The five residuals of one step at r (advanced past them): the effort of control (a, b),
  /// the speed limits and the static clearance of the state s after it.
  template <typename T>
  void stepResiduals(const T* s, const T& a, const T& b, T* residual, int& r) const {
    using std::sqrt;
    const PlannerOptions& opt = *request_.options;
    const RobotOptions& robot = opt.robot;
    const bool unicycle = robot.kind == RobotKind::kUnicycle;
    const double dt = opt.propagation_step_s;
    const double u1_max = unicycle ? robot.max_yaw_rate_rps : robot.max_accel_mps2;
    const T k_hinge(8.0);
    // Effort, as in the objective (Ceres minimizes half the sum of squares).
    residual[r++] = T(sqrt(2.0 * opt.effort_weight * dt)) * a / T(robot.max_accel_mps2);
    residual[r++] = T(sqrt(2.0 * opt.effort_weight * dt)) * b / T(u1_max);
    // Speed limits.
    const T speed = unicycle ? s[3] : sqrt(s[2] * s[2] + s[3] * s[3] + T(1e-12));
    residual[r++] = T(sqrt(kSpeedHingeWeight)) *
                    collision::softplus(k_hinge * (speed - T(robot.max_speed_mps))) / k_hinge;
    residual[r++] =
        unicycle ? T(sqrt(kSpeedHingeWeight)) * collision::softplus(k_hinge * (-speed)) / k_hinge
                 : T(0.0);
    // Static clearance.
    const T p[2] = {s[0], s[1]};
    clearance_(p, &residual[r++]);
  }

  /// The two residuals of each barrier at r (advanced past them): its Mahalanobis barrier and
  /// its share of the objective's risk term at the barrier's step position.
  template <typename T>
  void barrierResiduals(const std::vector<T>& px, const std::vector<T>& py, T* residual,
                        int& r) const {
    using std::exp;
    using std::sqrt;
    for (const Barrier& bar : barriers_) {
      const T p[2] = {px[bar.step], py[bar.step]};
      bar.cost(p, &residual[r++]);
      const T log_p =
          collision::logHalfPlaneBound(p[0], p[1], bar.mean, bar.cov, bar.inflated_radius_m);
      residual[r++] = sqrt(T(bar.risk_scale) * exp(log_p) + T(1e-300));
    }
  }

  const RefineRequest& request_;
  std::vector<Barrier> barriers_;
  collision::StaticClearanceCost clearance_;
};

}  // namespace

namespace {

std::vector<Barrier> nearBarriers(const RefineRequest& request) {
  const PlannerOptions& opt = *request.options;
  const RobotOptions& robot = opt.robot;
  const int n = static_cast<int>(request.controls.size());
  // Barriers against the components near the initial trajectory.
  std::vector<Barrier> barriers;
  const double radius = opt.risk.robot_radius_m + opt.risk.pedestrian_radius_m;
  // The interval inflation of CrowdRisk::intervalRisk at full speed.
  const double inflated = radius + 0.5 * opt.propagation_step_s *
                                       (robot.max_speed_mps + opt.risk.max_pedestrian_speed_mps);
  RobotState s = request.start;
  for (int k = 0; k < n; ++k) {
    s = propagate(robot, s, request.controls[k], opt.propagation_step_s, opt.integration_step_s);
    const double t = std::min(s.t_s, request.risk->horizonEnd());
    for (std::size_t a = 0; a < request.risk->size(); ++a) {
      const core::GaussianMixture2 m = request.risk->distributionAt(a, t);
      for (const auto& c : m.components()) {
        const Eigen::Matrix2d sigma_r =
            c.gaussian.cov() + radius * radius * Eigen::Matrix2d::Identity();
        const Eigen::Vector2d d = s.position() - c.gaussian.mean();
        if (std::sqrt(d.dot(sigma_r.inverse() * d)) > kBarrierActiveDistance) continue;
        barriers.push_back(
            {k,
             collision::MahalanobisBarrierCost(c.gaussian, radius, kBarrierSafeDistance,
                                               {kBarrierWeight * c.weight, 4.0}),
             2.0 * opt.risk_weight * c.weight, c.gaussian.mean(), c.gaussian.cov(), inflated});
      }
    }
  }

  return barriers;
}

}  // namespace

ceres::CostFunction* makeRefinementCost(const RefineRequest& request) {
  auto* functor = new RolloutCost(request, nearBarriers(request));
  auto* cost = new ceres::DynamicAutoDiffCostFunction<RolloutCost, 8>(functor);
  for (std::size_t k = 0; k < request.controls.size(); ++k) cost->AddParameterBlock(2);
  cost->SetNumResiduals(functor->residualCount());
  return cost;
}

std::vector<RobotControl> refineControls(const RefineRequest& request, int* iterations) {
  const PlannerOptions& opt = *request.options;
  const RobotOptions& robot = opt.robot;
  const int n = static_cast<int>(request.controls.size());
  if (iterations) *iterations = 0;
  if (n == 0) return request.controls;

  std::vector<double> params(2 * n);
  for (int k = 0; k < n; ++k) {
    const RobotControl c = clampControl(robot, request.controls[k]);
    params[2 * k] = c.u0;
    params[2 * k + 1] = c.u1;
  }
  ceres::CostFunction* cost = makeRefinementCost(request);
  std::vector<double*> blocks;
  for (int k = 0; k < n; ++k) blocks.push_back(&params[2 * k]);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, blocks);
  const double u1_max =
      robot.kind == RobotKind::kUnicycle ? robot.max_yaw_rate_rps : robot.max_accel_mps2;
  for (double* b : blocks) {
    problem.SetParameterLowerBound(b, 0, -robot.max_accel_mps2);
    problem.SetParameterUpperBound(b, 0, robot.max_accel_mps2);
    problem.SetParameterLowerBound(b, 1, -u1_max);
    problem.SetParameterUpperBound(b, 1, u1_max);
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = std::max(1, opt.refine_iterations);
  if (request.max_seconds > 0.0 && request.clock != nullptr) {
    // Ceres checks its own (wall-clock) limit only between iterations, and one iteration can
    // take milliseconds in a crowd: time one residual-and-Jacobian evaluation on the plan's
    // clock and allow as many iterations as fit (see below), none if
    // not even one fits.
    const double t0 = request.clock->elapsedMs();
    std::vector<double> residuals(cost->num_residuals());
    std::vector<std::vector<double>> jac(n, std::vector<double>(2 * cost->num_residuals()));
    std::vector<double*> jac_ptr;
    for (auto& j : jac) jac_ptr.push_back(j.data());
    cost->Evaluate(blocks.data(), residuals.data(), jac_ptr.data());
    const double eval_ms = std::max(1e-3, request.clock->elapsedMs() - t0);
    const double left_ms = request.max_seconds * 1e3 - eval_ms;
    // Three evaluations per iteration: a Jacobian, a trial step's residuals and a rejected step
    // now and then (a margin against the deadline's overrun).
    const int fit = static_cast<int>(std::floor(left_ms / (3.0 * eval_ms)));
    if (fit < 1) {
      if (iterations) *iterations = 0;
      return request.controls;
    }
    so.max_num_iterations = std::min(so.max_num_iterations, fit);
    so.max_solver_time_in_seconds = std::max(1e-4, left_ms / 1e3);
  }
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (iterations) *iterations = static_cast<int>(summary.iterations.size());
  std::vector<RobotControl> out(n);
  for (int k = 0; k < n; ++k) out[k] = {params[2 * k], params[2 * k + 1]};
  return out;
}

}  // namespace covnav::planner::detail
