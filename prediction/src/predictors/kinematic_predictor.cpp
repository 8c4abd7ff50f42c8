#include "covnav/prediction/kinematic_predictor.h"

#include <ceres/ceres.h>

#include <cmath>
#include <sstream>

#include "covnav/core/error.h"
#include "lbfgs_options.h"

namespace covnav::prediction {

std::string GrowthParams::validate() const {
  const double v[] = {
      obs_noise_long_m,         obs_noise_lat_m,         vel_noise_long_mps, vel_noise_lat_mps,
      vel_noise_per_speed_long, vel_noise_per_speed_lat, accel_psd_long,     accel_psd_lat};
  for (double x : v) {
    if (!(x >= 0.0) || !std::isfinite(x)) return "growth parameters must be finite and >= 0";
  }
  if (obs_noise_long_m <= 0.0 || obs_noise_lat_m <= 0.0) return "observation noise must be > 0";
  return {};
}

std::string KinematicOptions::validate() const {
  if (auto p = growth.validate(); !p.empty()) return p;
  if (!(standing_speed_mps >= 0.0)) return "standing_speed_mps must be >= 0";
  if (!(unknown_speed_std_mps > 0.0)) return "unknown_speed_std_mps must be > 0";
  return {};
}

namespace detail {

double KinematicEstimate::noiseFactor(double t_s) const {
  if (!has_velocity) return 1.0;
  if (kind == KinematicMean::kConstantVelocity) {
    const double r = (t_s - last_t_s) / spacing_s;
    return (1.0 + r) * (1.0 + r) + r * r;
  }
  const double d = t_s - t_mean_s;
  return 1.0 / static_cast<double>(n) + d * d / sxx_s2;
}

KinematicEstimate estimateMotion(const core::AgentTrack& track, KinematicMean kind) {
  if (track.empty()) throw Error("estimateMotion: empty track " + std::to_string(track.id));
  KinematicEstimate e;
  e.kind = kind;
  e.n = track.size();
  e.last_t_s = track.t_s.back();
  e.anchor_t_s = track.t_s.back();
  e.anchor_m = track.p_world.back();
  if (track.size() < 2) return e;
  e.has_velocity = true;
  const std::size_t n = track.size();
  if (kind == KinematicMean::kConstantVelocity || n == 2) {
    e.spacing_s = track.t_s[n - 1] - track.t_s[n - 2];
    e.velocity_mps = (track.p_world[n - 1] - track.p_world[n - 2]) / e.spacing_s;
    // A 2-sample least-squares line is the same line; keep the linear bookkeeping consistent.
    e.t_mean_s = 0.5 * (track.t_s[n - 1] + track.t_s[n - 2]);
    e.sxx_s2 = 0.5 * e.spacing_s * e.spacing_s;
    if (kind == KinematicMean::kLinearFit) {
      e.anchor_t_s = e.t_mean_s;
      e.anchor_m = 0.5 * (track.p_world[n - 1] + track.p_world[n - 2]);
    }
    return e;
  }
  double tm = 0.0;
  Eigen::Vector2d pm = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    tm += track.t_s[i];
    pm += track.p_world[i];
  }
  tm /= static_cast<double>(n);
  pm /= static_cast<double>(n);
  double sxx = 0.0;
  Eigen::Vector2d sxp = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double d = track.t_s[i] - tm;
    sxx += d * d;
    sxp += d * (track.p_world[i] - pm);
  }
  e.t_mean_s = tm;
  e.sxx_s2 = sxx;
  e.anchor_t_s = tm;
  e.anchor_m = pm;
  e.velocity_mps = sxp / sxx;
  return e;
}

Eigen::Vector2d growthVariances(const GrowthParams& p, const KinematicEstimate& e, double t_s) {
  const double h = t_s - e.last_t_s;
  const double g = e.noiseFactor(t_s);
  const double h2 = h * h, h3 = h2 * h;
  const double s2 = e.velocity_mps.squaredNorm();
  const double bl = p.vel_noise_long_mps * p.vel_noise_long_mps +
                    p.vel_noise_per_speed_long * p.vel_noise_per_speed_long * s2;
  const double bt = p.vel_noise_lat_mps * p.vel_noise_lat_mps +
                    p.vel_noise_per_speed_lat * p.vel_noise_per_speed_lat * s2;
  return {p.obs_noise_long_m * p.obs_noise_long_m * g + bl * h2 + p.accel_psd_long * h3 / 3.0,
          p.obs_noise_lat_m * p.obs_noise_lat_m * g + bt * h2 + p.accel_psd_lat * h3 / 3.0};
}

}  // namespace detail

namespace {

/// Rotation whose first column is the heading (unit velocity); identity when standing.
Eigen::Matrix2d headingFrame(const Eigen::Vector2d& v, double standing_speed, bool* standing) {
  const double s = v.norm();
  *standing = !(s > standing_speed) || s == 0.0;
  Eigen::Matrix2d r = Eigen::Matrix2d::Identity();
  if (!*standing) {
    const Eigen::Vector2d u = v / s;
    r << u.x(), -u.y(), u.y(), u.x();
  }
  return r;
}

/// One (sample, step) term of the likelihood: the error in the heading frame and the regressors
/// of the variance model.
struct FitTerm {
  double e_long2, e_lat2;  // squared errors (m^2); for standing agents both hold the mean
  double g, h2, h3, s2h2;  // regressors: g(h), h^2, h^3, speed^2 h^2
};

/// Negative log-likelihood (per term, nats, without the constant) of the growth model in
/// log-parameters x = [log s_obs_l, log s_obs_t, log s_vel_l, log s_vel_t, log q_l, log q_t,
/// log c_vel_l, log c_vel_t].
class GrowthNll final : public ceres::FirstOrderFunction {
 public:
  explicit GrowthNll(const std::vector<FitTerm>* terms) : terms_(terms) {}
  int NumParameters() const override { return 8; }
  bool Evaluate(const double* x, double* cost, double* grad) const override {
    const double a[2] = {std::exp(2 * x[0]), std::exp(2 * x[1])};
    const double b[2] = {std::exp(2 * x[2]), std::exp(2 * x[3])};
    const double c[2] = {std::exp(x[4]) / 3.0, std::exp(x[5]) / 3.0};
    const double s[2] = {std::exp(2 * x[6]), std::exp(2 * x[7])};
    double f = 0.0;
    double gr[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (const auto& t : *terms_) {
      const double e2[2] = {t.e_long2, t.e_lat2};
      for (int k = 0; k < 2; ++k) {
        const double v = a[k] * t.g + b[k] * t.h2 + c[k] * t.h3 + s[k] * t.s2h2;
        f += 0.5 * (e2[k] / v + std::log(v));
        const double dv = 0.5 * (1.0 / v - e2[k] / (v * v));
        gr[k] += dv * 2.0 * a[k] * t.g;
        gr[2 + k] += dv * 2.0 * b[k] * t.h2;
        gr[4 + k] += dv * c[k] * t.h3;
        gr[6 + k] += dv * 2.0 * s[k] * t.s2h2;
      }
    }
    const double inv_n = 1.0 / static_cast<double>(terms_->size());
    *cost = f * inv_n;
    if (grad) {
      for (int i = 0; i < 8; ++i) grad[i] = gr[i] * inv_n;
    }
    return std::isfinite(*cost);
  }

 private:
  const std::vector<FitTerm>* terms_;
};

/// Builds the likelihood terms of the targets of `windows`: the errors of the mean (the
/// estimator's own extrapolation when `means` is null) in the estimator's heading frame.
std::vector<FitTerm> growthTerms(KinematicMean mean, const std::vector<Window>& windows,
                                 const GrowthMeanFunction* means, std::size_t* samples) {
  KinematicOptions defaults;
  std::vector<FitTerm> terms;
  *samples = 0;
  for (const auto& w : windows) {
    std::vector<std::vector<Eigen::Vector2d>> given;
    if (means) {
      given = (*means)(w);
      if (given.size() != w.targets.size()) {
        throw Error("fitGrowthParams: the mean function returned " + std::to_string(given.size()) +
                    " trajectories for " + std::to_string(w.targets.size()) + " targets");
      }
    }
    for (std::size_t ti = 0; ti < w.targets.size(); ++ti) {
      const std::size_t idx = w.targets[ti];
      const auto& obs = w.observation.agents[idx];
      const auto& fut = w.future[idx];
      const auto est = detail::estimateMotion(obs, mean);
      if (!est.has_velocity) continue;
      if (means && given[ti].size() != fut.size()) {
        throw Error("fitGrowthParams: the mean function returned " +
                    std::to_string(given[ti].size()) + " positions for a future of " +
                    std::to_string(fut.size()) + " samples");
      }
      bool standing = false;
      const Eigen::Matrix2d r =
          headingFrame(est.velocity_mps, defaults.standing_speed_mps, &standing);
      ++*samples;
      for (std::size_t k = 0; k < fut.size(); ++k) {
        const double t = fut.t_s[k];
        const Eigen::Vector2d m = means ? given[ti][k] : est.meanAt(t);
        const Eigen::Vector2d e = r.transpose() * (fut.p_world[k] - m);
        const double h = t - est.last_t_s;
        FitTerm term{e.x() * e.x(), e.y() * e.y(), est.noiseFactor(t),
                     h * h,         h * h * h,     est.velocity_mps.squaredNorm() * h * h};
        if (standing) term.e_long2 = term.e_lat2 = 0.5 * e.squaredNorm();
        terms.push_back(term);
      }
    }
  }
  return terms;
}

GrowthParams solveGrowth(const std::vector<FitTerm>& terms, std::size_t samples,
                         GrowthFitReport* report) {
  if (terms.empty()) throw Error("fitGrowthParams: the windows hold no target agent to fit on");
  double x[8] = {std::log(0.05), std::log(0.05), std::log(0.2), std::log(0.2),
                 std::log(0.1),  std::log(0.1),  std::log(0.1), std::log(0.1)};
  ceres::GradientProblem problem(new GrowthNll(&terms));
  const ceres::GradientProblemSolver::Options opts = detail::lbfgsOptions();
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(opts, problem, x, &summary);
  GrowthParams p;
  p.obs_noise_long_m = std::exp(x[0]);
  p.obs_noise_lat_m = std::exp(x[1]);
  p.vel_noise_long_mps = std::exp(x[2]);
  p.vel_noise_lat_mps = std::exp(x[3]);
  p.accel_psd_long = std::exp(x[4]);
  p.accel_psd_lat = std::exp(x[5]);
  p.vel_noise_per_speed_long = std::exp(x[6]);
  p.vel_noise_per_speed_lat = std::exp(x[7]);
  if (report) {
    report->samples = samples;
    // Per step and per 2-D point, including the constant log(2 pi).
    report->mean_nll = 2.0 * summary.final_cost + 1.8378770664093453;
    report->iterations = static_cast<int>(summary.iterations.size());
    report->converged = summary.termination_type == ceres::CONVERGENCE;
    report->summary = summary.BriefReport();
  }
  return p;
}

}  // namespace

GrowthParams fitGrowthParams(KinematicMean mean, const std::vector<Window>& windows,
                             GrowthFitReport* report) {
  std::size_t samples = 0;
  const auto terms = growthTerms(mean, windows, nullptr, &samples);
  return solveGrowth(terms, samples, report);
}

GrowthParams fitGrowthParams(KinematicMean frame, const std::vector<Window>& windows,
                             const GrowthMeanFunction& means, GrowthFitReport* report) {
  if (!means) throw Error("fitGrowthParams: no mean function given");
  std::size_t samples = 0;
  const auto terms = growthTerms(frame, windows, &means, &samples);
  return solveGrowth(terms, samples, report);
}

KinematicPredictor::KinematicPredictor(const KinematicOptions& options) : options_(options) {
  if (auto p = options_.validate(); !p.empty()) throw Error("KinematicPredictor: " + p);
}

std::string KinematicPredictor::name() const {
  return options_.mean == KinematicMean::kConstantVelocity ? "cv" : "linear";
}

std::vector<core::PredictedTrajectory> KinematicPredictor::predict(
    const Observation& observation) const {
  std::vector<core::PredictedTrajectory> out;
  out.reserve(observation.agents.size());
  const double unknown_var = options_.unknown_speed_std_mps * options_.unknown_speed_std_mps;
  for (const auto& track : observation.agents) {
    const auto est = detail::estimateMotion(track, options_.mean);
    bool standing = false;
    const Eigen::Matrix2d r =
        headingFrame(est.velocity_mps, options_.standing_speed_mps, &standing);
    core::PredictedTrajectory traj;
    traj.agent_id = track.id;
    traj.t0_s = observation.t0_s;
    traj.dt_s = observation.dt_s;
    traj.steps.reserve(observation.horizon_steps);
    for (int k = 0; k < observation.horizon_steps; ++k) {
      const double t = observation.t0_s + (k + 1) * observation.dt_s;
      Eigen::Vector2d var = detail::growthVariances(options_.growth, est, t);
      if (standing) var.setConstant(0.5 * (var.x() + var.y()));
      if (!est.has_velocity) {
        const double h = t - est.last_t_s;
        var.array() += unknown_var * h * h;
      }
      const Eigen::Matrix2d cov = r * var.asDiagonal() * r.transpose();
      traj.steps.emplace_back(core::Gaussian2(est.meanAt(t), cov));
    }
    out.push_back(std::move(traj));
  }
  return out;
}

}  // namespace covnav::prediction
