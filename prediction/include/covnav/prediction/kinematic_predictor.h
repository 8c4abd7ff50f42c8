#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "covnav/prediction/predictor.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// How a kinematic predictor estimates an agent's motion from its observed track.
enum class KinematicMean {
  kConstantVelocity,  ///< `cv`: last displacement extrapolated (velocity from the last 2 samples)
  kLinearFit,         ///< `linear`: least-squares line through all observed samples vs time
};

/// Kalman-style covariance growth along (long) and across (lat) the estimated heading:
///   var(h) = sigma_obs^2 * g(h) + (sigma_vel^2 + (c_vel * speed)^2) * h^2 + q * h^3 / 3,
/// h the time since the last observation (s), speed the estimated speed (m/s). g(h) is the
/// estimator's own propagation of independent observation noise (cv: (1 + h/D)^2 + (h/D)^2 with D
/// the last sample spacing; linear: 1/n + (t - tbar)^2 / Sxx), sigma_vel the velocity random walk
/// between the estimate and the future (m/s), c_vel the part of it that grows with speed
/// (dimensionless: walkers change speed and heading in proportion to their speed, standing people
/// stay put), q the white-acceleration power spectral density (m^2/s^3). Agents slower than
/// standing_speed_mps get the isotropic mean of the two axes. See docs/baselines.md.
struct GrowthParams {
  double obs_noise_long_m = 0.05;
  double obs_noise_lat_m = 0.05;
  double vel_noise_long_mps = 0.2;
  double vel_noise_lat_mps = 0.2;
  double vel_noise_per_speed_long = 0.1;
  double vel_noise_per_speed_lat = 0.1;
  double accel_psd_long = 0.1;
  double accel_psd_lat = 0.1;
  std::string validate() const;
};

struct KinematicOptions {
  KinematicMean mean = KinematicMean::kConstantVelocity;
  GrowthParams growth;
  double standing_speed_mps = 0.05;  ///< below it the heading is undefined: isotropic covariance
  /// Speed standard deviation assumed for an agent seen only once (no velocity estimate), m/s.
  double unknown_speed_std_mps = 1.0;
  std::string validate() const;
};

/// What the fit reports.
struct GrowthFitReport {
  std::size_t samples = 0;  ///< target agents used
  double mean_nll = 0.0;    ///< per step, nats, at the optimum
  int iterations = 0;
  bool converged = false;
  std::string summary;
};

/// Maximum-likelihood fit of GrowthParams on the target agents of the given windows (per-step
/// marginal Gaussian likelihood of the true positions), with Ceres' line-search solver on
/// log-parameters. Throws covnav::Error when the windows hold no target agent.
GrowthParams fitGrowthParams(KinematicMean mean, const std::vector<Window>& windows,
                             GrowthFitReport* report = nullptr);

/// For each target of a window (in window.targets order), the predicted mean position at each
/// of its future sample times (m, world frame).
using GrowthMeanFunction =
    std::function<std::vector<std::vector<Eigen::Vector2d>>(const Window& window)>;

/// The same maximum-likelihood fit around an arbitrary mean (the Social Force Model's): the
/// variance model keeps the `frame` estimator's noise factor, heading frame and speed, so a
/// KinematicPredictor with the result gives the fitted covariance, to be centred on that mean.
/// Throws covnav::Error when the function returns the wrong number of trajectories or positions,
/// or when the windows hold no target agent.
GrowthParams fitGrowthParams(KinematicMean frame, const std::vector<Window>& windows,
                             const GrowthMeanFunction& means, GrowthFitReport* report = nullptr);

/// Constant-velocity or least-squares-linear extrapolation with a fitted Gaussian per step.
/// Velocities come from observed samples only.
class KinematicPredictor final : public Predictor {
 public:
  explicit KinematicPredictor(const KinematicOptions& options);
  std::string name() const override;
  std::vector<core::PredictedTrajectory> predict(const Observation& observation) const override;
  const KinematicOptions& options() const { return options_; }

 private:
  KinematicOptions options_;
};

namespace detail {
/// The motion estimate of one track at time t0: extrapolated mean at a time, the heading frame and
/// the noise-propagation factor g. Exposed for tests and for the fit.
struct KinematicEstimate {
  Eigen::Vector2d anchor_m;  ///< position at anchor_t_s
  double anchor_t_s = 0.0;
  Eigen::Vector2d velocity_mps = Eigen::Vector2d::Zero();
  bool has_velocity = false;
  double last_t_s = 0.0;   ///< time of the last observed sample
  double spacing_s = 0.0;  ///< cv: spacing of the last two samples
  double t_mean_s = 0.0;   ///< linear: mean observed time
  double sxx_s2 = 0.0;     ///< linear: sum of squared time deviations
  std::size_t n = 0;
  KinematicMean kind = KinematicMean::kConstantVelocity;

  Eigen::Vector2d meanAt(double t_s) const { return anchor_m + (t_s - anchor_t_s) * velocity_mps; }
  double noiseFactor(double t_s) const;
};
KinematicEstimate estimateMotion(const core::AgentTrack& track, KinematicMean kind);
/// Variances (long, lat) at time t for a given estimate.
Eigen::Vector2d growthVariances(const GrowthParams& p, const KinematicEstimate& e, double t_s);
}  // namespace detail

}  // namespace covnav::prediction
