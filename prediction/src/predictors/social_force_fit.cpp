#include "covnav/prediction/social_force_fit.h"

#include <ceres/ceres.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>

#include "covnav/core/error.h"
#include "lbfgs_options.h"

namespace covnav::prediction {

namespace {

constexpr double kLog2Pi = 1.8378770664093453;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// One window ready for rollouts: the scene toward its goals and the targets' true positions.
struct FitWindow {
  SfmScene scene;
  double dt_s = 0.4;
  int steps = 12;
  std::vector<std::size_t> targets;                   // indices into scene.agents
  std::vector<std::vector<Eigen::Vector2d>> truth_m;  // [target][step]
};

FitWindow prepareWindow(const SocialForceParams& params, const Window& w,
                        const GoalPredictor* goals) {
  FitWindow f;
  f.scene = makeSfmScene(params, w.observation, windowGoals(w, goals));
  f.dt_s = w.observation.dt_s;
  f.steps = w.observation.horizon_steps;
  for (std::size_t idx : w.targets) {
    const auto& fut = w.future[idx];
    if (static_cast<int>(fut.size()) != f.steps) continue;
    f.targets.push_back(idx);
    f.truth_m.push_back(fut.p_world);
  }
  return f;
}

/// Residuals of one window: every target's 2-D position error at every step, scaled so that the
/// squared norm of each pair is the pseudo-Huber loss of the error. Parameters: log tau, log A,
/// log B, logit lambda.
class WindowRolloutCost final {
 public:
  WindowRolloutCost(const SocialForceParams* fixed, const FitWindow* window, double huber_m)
      : fixed_(fixed), window_(window), huber2_(huber_m * huber_m) {}

  static ceres::CostFunction* Create(const SocialForceParams* fixed, const FitWindow* window,
                                     double huber_m) {
    const int residuals = static_cast<int>(2 * window->targets.size() * window->steps);
    return new ceres::AutoDiffCostFunction<WindowRolloutCost, ceres::DYNAMIC, 4>(
        new WindowRolloutCost(fixed, window, huber_m), residuals);
  }

  template <typename T>
  bool operator()(const T* x, T* residuals) const {
    using std::exp;
    using std::sqrt;
    SfmCoefficients<T> c{exp(x[0]), exp(x[1]), exp(x[2]), T(1.0) / (T(1.0) + exp(-x[3]))};
    const FitWindow& w = *window_;
    std::vector<SfmState<T>> s(w.scene.initial.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      s[i].p_m = w.scene.initial[i].p_m.cast<T>();
      s[i].v_mps = w.scene.initial[i].v_mps.cast<T>();
    }
    const std::vector<SfmObstacle> no_obstacles;
    const std::size_t nt = w.targets.size();
    for (int k = 0; k < w.steps; ++k) {
      socialForceStep(*fixed_, c, w.scene.agents, no_obstacles, w.dt_s, &s);
      for (std::size_t t = 0; t < nt; ++t) {
        const Vec2<T> e = s[w.targets[t]].p_m - w.truth_m[t][k].cast<T>();
        // sqrt(rho(|e|^2) / |e|^2), smooth at e = 0.
        const T scale = sqrt(T(2.0) / (sqrt(T(1.0) + e.squaredNorm() / T(huber2_)) + T(1.0)));
        residuals[2 * (k * nt + t)] = scale * e.x();
        residuals[2 * (k * nt + t) + 1] = scale * e.y();
      }
    }
    return true;
  }

 private:
  const SocialForceParams* fixed_;
  const FitWindow* window_;
  double huber2_;
};

/// ADE and FDE of the SFM mean over fit windows.
void displacementErrors(const SocialForceParams& params, const std::vector<FitWindow>& windows,
                        double* ade, double* fde) {
  double sum_ade = 0.0, sum_fde = 0.0;
  std::size_t n = 0;
  for (const auto& w : windows) {
    const auto pos = rolloutSocialForce(params, w.scene, {}, w.dt_s, w.steps);
    for (std::size_t t = 0; t < w.targets.size(); ++t) {
      double a = 0.0;
      for (int k = 0; k < w.steps; ++k) a += (pos[w.targets[t]][k] - w.truth_m[t][k]).norm();
      sum_ade += a / w.steps;
      sum_fde += (pos[w.targets[t]].back() - w.truth_m[t].back()).norm();
      ++n;
    }
  }
  *ade = n ? sum_ade / n : 0.0;
  *fde = n ? sum_fde / n : 0.0;
}

class ProgressLines final : public ceres::IterationCallback {
 public:
  explicit ProgressLines(const double* x, int max_iterations)
      : x_(x), max_(max_iterations), start_(std::chrono::steady_clock::now()) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    std::fprintf(stderr,
                 "sfm fit: iteration %3d/%d  cost %.6g  tau %.3f s  A %.3f m/s^2  B %.3f m  "
                 "lambda %.3f  %.0f s\n",
                 s.iteration, max_, s.cost, std::exp(x_[0]), std::exp(x_[1]), std::exp(x_[2]),
                 1.0 / (1.0 + std::exp(-x_[3])), secondsSince(start_));
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const double* x_;
  int max_;
  std::chrono::steady_clock::time_point start_;
};

/// The FP likelihood terms of one target step: error and the three covariance parts.
struct NoiseTerm {
  Eigen::Vector2d e;
  Eigen::Matrix2d obs, q_long, q_lat;
};

/// Mean NLL (without log 2 pi) of the terms. obs_noise^2 = floor^2 + exp(2 x[0]); kParams = 3
/// adds psd_long = exp(x[1]), psd_lat = exp(x[2]); kParams = 1 is plain FP.
template <int kParams>
class FpNoiseNll final {
 public:
  FpNoiseNll(const std::vector<NoiseTerm>* terms, double floor_m)
      : terms_(terms), floor2_(floor_m * floor_m) {}
  template <typename T>
  bool operator()(const T* x, T* cost) const {
    using std::exp;
    using std::log;
    const T a = T(floor2_) + exp(T(2.0) * x[0]);
    const T b = kParams == 3 ? exp(x[1]) : T(0.0);
    const T c = kParams == 3 ? exp(x[2]) : T(0.0);
    T f(0.0);
    for (const auto& t : *terms_) {
      const T s00 = a * t.obs(0, 0) + b * t.q_long(0, 0) + c * t.q_lat(0, 0);
      const T s01 = a * t.obs(0, 1) + b * t.q_long(0, 1) + c * t.q_lat(0, 1);
      const T s11 = a * t.obs(1, 1) + b * t.q_long(1, 1) + c * t.q_lat(1, 1);
      const T det = s00 * s11 - s01 * s01;
      const T maha =
          (s11 * t.e.x() * t.e.x() - T(2.0) * s01 * t.e.x() * t.e.y() + s00 * t.e.y() * t.e.y()) /
          det;
      f += T(0.5) * (maha + log(det));
    }
    *cost = f / T(static_cast<double>(terms_->size()));
    return true;
  }

 private:
  const std::vector<NoiseTerm>* terms_;
  double floor2_;
};

template <int kParams>
ceres::GradientProblemSolver::Summary minimizeNll(const std::vector<NoiseTerm>& terms,
                                                  double floor_m, double* x) {
  ceres::GradientProblem problem(
      new ceres::AutoDiffFirstOrderFunction<FpNoiseNll<kParams>, kParams>(
          new FpNoiseNll<kParams>(&terms, floor_m)));
  const ceres::GradientProblemSolver::Options opts = detail::lbfgsOptions();
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(opts, problem, x, &summary);
  return summary;
}

}  // namespace

std::vector<std::size_t> evenlySpaced(std::size_t total, std::size_t max_count) {
  std::vector<std::size_t> out;
  if (max_count == 0 || max_count >= total) {
    out.resize(total);
    for (std::size_t i = 0; i < total; ++i) out[i] = i;
    return out;
  }
  out.reserve(max_count);
  for (std::size_t i = 0; i < max_count; ++i) out.push_back(i * total / max_count);
  return out;
}

std::vector<Eigen::Vector2d> windowGoals(const Window& window, const GoalPredictor* goals) {
  if (!goals) return trueEndpointGoals(window.observation, window.future);
  auto g = goals->predictGoals(window.observation);
  if (g.size() != window.observation.agents.size()) {
    throw Error("goal predictor '" + goals->name() + "' returned " + std::to_string(g.size()) +
                " goals for " + std::to_string(window.observation.agents.size()) + " agents");
  }
  return g;
}

std::string SocialForceFitOptions::validate() const {
  if (const std::string p = initial.validate(); !p.empty()) return "initial parameters: " + p;
  if (!(std::isfinite(huber_m) && huber_m > 0.0)) return "huber_m must be finite and > 0";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (num_threads < 1) return "num_threads must be >= 1";
  if (initial.repulsion_mps2 <= 0.0) return "initial repulsion_mps2 must be > 0 (fitted in log)";
  if (initial.anisotropy <= 0.0 || initial.anisotropy >= 1.0) {
    return "initial anisotropy must be in (0, 1) (fitted as a logit)";
  }
  for (const auto& c : extra_starts) {
    if (!(c[0] > 0.0 && c[1] > 0.0 && c[2] > 0.0 && c[3] > 0.0 && c[3] < 1.0)) {
      return "extra_starts need tau, A, B > 0 and lambda in (0, 1)";
    }
  }
  return {};
}

namespace {

/// The windows to fit on (at most options.max_windows, evenly spaced), each with at least one
/// target; counts them into report.
std::vector<FitWindow> prepareFitWindows(const std::vector<Window>& windows,
                                         const GoalPredictor* goals,
                                         const SocialForceFitOptions& options,
                                         SocialForceFitReport& report) {
  report.windows_available = windows.size();
  std::vector<FitWindow> prepared;
  for (std::size_t i : evenlySpaced(windows.size(), options.max_windows)) {
    FitWindow f = prepareWindow(options.initial, windows[i], goals);
    if (f.targets.empty()) continue;
    report.targets += f.targets.size();
    prepared.push_back(std::move(f));
  }
  if (prepared.empty()) throw Error("fitSocialForce: the windows hold no target agent to fit on");
  report.windows_used = prepared.size();
  return prepared;
}

/// The search vector of parameters c (tau, A, B, lambda): log tau, log A, log B, logit lambda.
void toSearchVector(const std::array<double, 4>& c, double* x) {
  x[0] = std::log(c[0]);
  x[1] = std::log(c[1]);
  x[2] = std::log(c[2]);
  x[3] = std::log(c[3] / (1.0 - c[3]));
}

/// Adds one rollout residual per window on x and the search's physical bounds; returns the
/// number of target steps (the residuals' count of squared errors).
std::size_t buildFitProblem(const std::vector<FitWindow>& prepared,
                            const SocialForceFitOptions& options, double* x,
                            ceres::Problem& problem) {
  std::size_t residual_steps = 0;
  for (const auto& w : prepared) {
    problem.AddResidualBlock(WindowRolloutCost::Create(&options.initial, &w, options.huber_m),
                             nullptr, x);
    residual_steps += w.targets.size() * w.steps;
  }
  // Keep the search in a physical range: tau in [0.05, 100] s, A in [1e-3, 100] m/s^2,
  // B in [0.02, 5] m, lambda in [6e-6, 1 - 6e-6].
  problem.SetParameterLowerBound(x, 0, std::log(0.05));
  problem.SetParameterUpperBound(x, 0, std::log(100.0));
  problem.SetParameterLowerBound(x, 1, std::log(1e-3));
  problem.SetParameterUpperBound(x, 1, std::log(100.0));
  problem.SetParameterLowerBound(x, 2, std::log(0.02));
  problem.SetParameterUpperBound(x, 2, std::log(5.0));
  problem.SetParameterLowerBound(x, 3, -12.0);
  problem.SetParameterUpperBound(x, 3, 12.0);
  return residual_steps;
}

/// The fit's solver options (dense QR, silent, the options' iterations and threads).
ceres::Solver::Options fitSolverOptions(const SocialForceFitOptions& options) {
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = options.num_threads;
  so.function_tolerance = 1e-7;
  so.parameter_tolerance = 1e-6;
  so.logging_type = ceres::SILENT;
  return so;
}

/// Solves from every start in turn and leaves the lowest-cost end in best_x, its figures in
/// report; per_step turns Ceres costs into mean squared errors per target step.
void solveFromStarts(const std::vector<std::array<double, 4>>& starts,
                     const ceres::Solver::Options& so, bool progress, double per_step, double* x,
                     ceres::Problem& problem, double* best_x, SocialForceFitReport& report) {
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t si = 0; si < starts.size(); ++si) {
    toSearchVector(starts[si], x);
    if (progress) {
      std::fprintf(stderr, "sfm fit: start %zu/%zu\n", si + 1, starts.size());
    }
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    if (si == 0) report.initial_cost = per_step * summary.initial_cost;
    const double cost = per_step * summary.final_cost;
    report.start_costs.push_back(cost);
    if (cost < best_cost) {
      best_cost = cost;
      std::copy(x, x + 4, best_x);
      report.best_start = static_cast<int>(si);
      report.final_cost = cost;
      report.iterations = static_cast<int>(summary.iterations.size()) - 1;
      report.converged = summary.termination_type == ceres::CONVERGENCE;
      report.summary = summary.BriefReport();
    }
  }
}

}  // namespace

SocialForceFit fitSocialForce(const std::vector<Window>& windows, const GoalPredictor* goals,
                              const SocialForceFitOptions& options) {
  if (const std::string p = options.validate(); !p.empty()) {
    throw Error("fitSocialForce: " + p);
  }
  const auto start = std::chrono::steady_clock::now();
  SocialForceFit fit;
  fit.params = options.initial;
  const std::vector<FitWindow> prepared = prepareFitWindows(windows, goals, options, fit.report);
  displacementErrors(options.initial, prepared, &fit.report.ade_initial_m,
                     &fit.report.fde_initial_m);

  std::vector<std::array<double, 4>> starts = {
      {options.initial.relaxation_time_s, options.initial.repulsion_mps2,
       options.initial.repulsion_range_m, options.initial.anisotropy}};
  starts.insert(starts.end(), options.extra_starts.begin(), options.extra_starts.end());
  double x[4];
  toSearchVector(starts[0], x);
  ceres::Problem problem;
  const std::size_t residual_steps = buildFitProblem(prepared, options, x, problem);
  ceres::Solver::Options so = fitSolverOptions(options);
  ProgressLines progress(x, options.max_iterations);
  if (options.progress) {
    so.callbacks.push_back(&progress);
    so.update_state_every_iteration = true;
  }
  const double per_step = 2.0 / static_cast<double>(residual_steps);
  double best_x[4] = {x[0], x[1], x[2], x[3]};
  solveFromStarts(starts, so, options.progress, per_step, x, problem, best_x, fit.report);
  fit.params.relaxation_time_s = std::exp(best_x[0]);
  fit.params.repulsion_mps2 = std::exp(best_x[1]);
  fit.params.repulsion_range_m = std::exp(best_x[2]);
  fit.params.anisotropy = 1.0 / (1.0 + std::exp(-best_x[3]));
  if (const std::string p = fit.params.validate(); !p.empty()) {
    throw Error("fitSocialForce: the fit ended at invalid parameters: " + p);
  }
  displacementErrors(fit.params, prepared, &fit.report.ade_fitted_m, &fit.report.fde_fitted_m);
  fit.report.seconds = secondsSince(start);
  return fit;
}

GrowthParams fitSocialForceGrowth(const SocialForceParams& params,
                                  const std::vector<Window>& windows, const GoalPredictor* goals,
                                  std::size_t max_windows, GrowthFitReport* report) {
  std::vector<Window> used;
  const std::vector<Window>* fit_windows = &windows;
  if (max_windows != 0 && max_windows < windows.size()) {
    for (std::size_t i : evenlySpaced(windows.size(), max_windows)) used.push_back(windows[i]);
    fit_windows = &used;
  }
  const GrowthMeanFunction means = [&](const Window& w) {
    const SfmScene scene = makeSfmScene(params, w.observation, windowGoals(w, goals));
    const auto pos =
        rolloutSocialForce(params, scene, {}, w.observation.dt_s, w.observation.horizon_steps);
    std::vector<std::vector<Eigen::Vector2d>> out;
    for (std::size_t idx : w.targets) {
      // Targets have a full future on the step grid: sample k is step k.
      std::vector<Eigen::Vector2d> m(pos[idx].begin(),
                                     pos[idx].begin() + static_cast<long>(w.future[idx].size()));
      out.push_back(std::move(m));
    }
    return out;
  };
  return fitGrowthParams(KinematicMean::kConstantVelocity, *fit_windows, means, report);
}

FpNoiseFit fitFpNoise(const SocialForceParams& params, const std::vector<Window>& windows,
                      const GoalPredictor* goals, std::size_t max_windows) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<NoiseTerm> terms;
  FpNoiseFit fit;
  for (std::size_t wi : evenlySpaced(windows.size(), max_windows)) {
    const FitWindow f = prepareWindow(params, windows[wi], goals);
    if (f.targets.empty()) continue;
    ++fit.report.windows_used;
    const auto basis = detail::forwardPropagationBasis(params, f.scene, {}, f.dt_s, f.steps);
    for (std::size_t t = 0; t < f.targets.size(); ++t) {
      const std::size_t i = f.targets[t];
      ++fit.report.targets;
      for (int k = 0; k < f.steps; ++k) {
        terms.push_back({f.truth_m[t][k] - basis.mean_m[i][k], basis.obs[i][k], basis.q_long[i][k],
                         basis.q_lat[i][k]});
      }
    }
  }
  if (terms.empty()) throw Error("fitFpNoise: the windows hold no target agent to fit on");
  double x_q[3] = {std::log(0.05), std::log(0.1), std::log(0.1)};
  const auto with_q = minimizeNll<3>(terms, kMinObsNoiseM, x_q);
  fit.with_q.obs_noise_m = std::sqrt(kMinObsNoiseM * kMinObsNoiseM + std::exp(2.0 * x_q[0]));
  fit.with_q.accel_psd_long = std::exp(x_q[1]);
  fit.with_q.accel_psd_lat = std::exp(x_q[2]);
  fit.plain.obs_noise_m = fit.with_q.obs_noise_m;
  auto& r = fit.report;
  r.mean_nll_q = with_q.final_cost + kLog2Pi;
  double plain_cost = 0.0;
  const double x_plain[1] = {x_q[0]};
  const FpNoiseNll<1> plain_nll(&terms, kMinObsNoiseM);
  plain_nll(x_plain, &plain_cost);
  r.mean_nll_plain = plain_cost + kLog2Pi;
  double x_ml[1] = {std::log(0.05)};
  const auto plain_ml = minimizeNll<1>(terms, 0.0, x_ml);
  r.plain_ml_obs_noise_m = std::exp(x_ml[0]);
  r.mean_nll_plain_ml = plain_ml.final_cost + kLog2Pi;
  r.iterations = static_cast<int>(with_q.iterations.size());
  r.converged = with_q.termination_type == ceres::CONVERGENCE;
  r.summary = with_q.BriefReport();
  r.seconds = secondsSince(start);
  for (const FpNoise* n : {&fit.plain, &fit.with_q}) {
    if (const std::string p = n->validate(); !p.empty()) {
      throw Error("fitFpNoise: the fit ended at invalid noise: " + p);
    }
  }
  return fit;
}

}  // namespace covnav::prediction
