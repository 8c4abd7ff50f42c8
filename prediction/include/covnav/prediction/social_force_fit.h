#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/social_force.h"
#include "covnav/prediction/social_force_fp.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// The goals of a window's agents for a rollout: `goals->predictGoals(observation)`, or, when
/// `goals` is null, the true endpoints (trueEndpointGoals: an oracle, for the "gt" fit).
std::vector<Eigen::Vector2d> windowGoals(const Window& window, const GoalPredictor* goals);

/// How fitSocialForce fits the four SFM coefficients.
struct SocialForceFitOptions {
  /// Starting point (literature values by default); its other fields are kept fixed.
  SocialForceParams initial;
  /// At most this many windows, evenly spaced over the given ones (0 = all): consecutive
  /// windows overlap by 19 of 20 frames, so a spaced subsample loses little and keeps a fit to
  /// minutes.
  std::size_t max_windows = 1000;
  /// Scale of the pseudo-Huber loss on each 2-D position error, rho(e) = 2 d^2 (sqrt(1 + |e|^2 /
  /// d^2) - 1): quadratic below d, linear above (m).
  double huber_m = 0.5;
  /// Further starting points (tau s, A m/s^2, B m, lambda) besides `initial`: the loss is not
  /// convex (a short tau with some repulsion and a long tau without it are separate basins), so
  /// the fit runs from each and keeps the lowest final cost.
  std::vector<std::array<double, 4>> extra_starts = {{2.0, 0.5, 0.3, 0.35}, {8.0, 0.1, 0.3, 0.35}};
  int max_iterations = 100;  ///< Levenberg-Marquardt iterations per start
  int num_threads = 2;       ///< Ceres residual evaluation threads
  bool progress = true;      ///< one line per iteration on stderr
  /// Windows used by the forward-propagation noise fit (evenly spaced, 0 = all).
  std::size_t noise_max_windows = 400;
  /// Windows used by the growth-covariance fit (evenly spaced, 0 = all).
  std::size_t growth_max_windows = 0;
  /// Empty when valid, else what is wrong.
  std::string validate() const;
};

/// What fitSocialForce reports. Costs are the mean pseudo-Huber loss per (target, step), m^2.
struct SocialForceFitReport {
  std::size_t windows_available = 0, windows_used = 0, targets = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  /// ADE / FDE of the SFM mean on the fit windows, at the starting and the fitted coefficients.
  double ade_initial_m = 0.0, fde_initial_m = 0.0, ade_fitted_m = 0.0, fde_fitted_m = 0.0;
  std::vector<double> start_costs;  ///< final cost from each start (initial first)
  int best_start = 0;               ///< index of the start that won
  int iterations = 0;               ///< of the winning start
  bool converged = false;           ///< the winning start
  double seconds = 0.0;
  std::string summary;  ///< Ceres' brief report of the winning start
};

struct SocialForceFit {
  SocialForceParams params;
  SocialForceFitReport report;
};

/// Fits tau, A, B and lambda with Ceres (Levenberg-Marquardt on log tau, log A, log B and
/// logit lambda) by rolling out all agents of each window jointly over its horizon toward the
/// goals (windowGoals) and minimizing the pseudo-Huber loss of the targets' position errors at
/// every step. Derivatives are exact (Jets through the whole rollout). Throws covnav::Error on bad
/// options or when the windows hold no target.
SocialForceFit fitSocialForce(const std::vector<Window>& windows, const GoalPredictor* goals,
                              const SocialForceFitOptions& options = {});

/// Fits the Kalman-style growth covariance (fitGrowthParams, cv heading frame) to the errors of
/// the SFM mean with these parameters and goals.
GrowthParams fitSocialForceGrowth(const SocialForceParams& params,
                                  const std::vector<Window>& windows, const GoalPredictor* goals,
                                  std::size_t max_windows = 0, GrowthFitReport* report = nullptr);

/// What fitFpNoise reports. NLL in nats per 2-D point on the fit windows' targets' steps.
struct FpNoiseFitReport {
  std::size_t windows_used = 0, targets = 0;
  double mean_nll_q = 0.0;      ///< FP + Q at its fitted noise
  double mean_nll_plain = 0.0;  ///< plain FP at the same observation noise
  /// Diagnostic: the observation noise plain FP would need to maximise its own likelihood (it
  /// inflates the initial covariance to cover the motion noise it lacks), and that NLL.
  double plain_ml_obs_noise_m = 0.0, mean_nll_plain_ml = 0.0;
  int iterations = 0;
  bool converged = false;
  double seconds = 0.0;
  std::string summary;  ///< Ceres' brief report of the FP + Q fit
};

/// The two forward-propagation noise models.
struct FpNoiseFit {
  FpNoise plain;   ///< the paper's FP: the observation noise of with_q, Q = 0
  FpNoise with_q;  ///< FP + Q: observation noise and the two process-noise PSDs
  FpNoiseFitReport report;
};

/// Floor of the fitted observation noise (m): 1 cm, the rounding of the ETH files; UCY tracks
/// are spline-interpolated and would otherwise drive the estimate to zero.
constexpr double kMinObsNoiseM = 0.01;

/// Maximum-likelihood fit of the forward-propagation noise on the targets' marginal Gaussian
/// likelihood over the horizon: FP + Q fits the observation noise (at least kMinObsNoiseM) and
/// the two white-acceleration PSDs jointly; plain FP keeps that observation noise, the estimate
/// of the actual sensor noise, without Q. The FP covariance is linear in (obs_noise^2, psd_long,
/// psd_lat) (detail::FpBasis), so one propagation per window serves every evaluation. Ceres'
/// line-search solver on log parameters. Throws covnav::Error when the windows hold no target.
FpNoiseFit fitFpNoise(const SocialForceParams& params, const std::vector<Window>& windows,
                      const GoalPredictor* goals, std::size_t max_windows = 400);

/// Evenly spaced indices of at most max_count of `total` items (all when max_count is 0 or
/// covers them).
std::vector<std::size_t> evenlySpaced(std::size_t total, std::size_t max_count);

}  // namespace covnav::prediction
