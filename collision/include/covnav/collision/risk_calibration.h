#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "covnav/core/predicted_trajectory.h"

namespace covnav::collision {

/// One predicted agent and where it really went: truth[k] is the true world position at
/// prediction step k (truth may be shorter than the prediction; missing steps are skipped).
struct CalibrationSample {
  core::PredictedTrajectory prediction;
  std::vector<Eigen::Vector2d> truth;
};

/// Configuration of computeRiskCalibration().
struct RiskCalibrationOptions {
  double probe_radius_m = 0.6;  ///< R of the probe discs (robot + pedestrian radius)
  int probes_per_step = 8;      ///< probe discs per prediction step
  /// Probe centres are mean + L (rho u), L L' the step's covariance (moment-matched for a
  /// mixture), rho uniform in [0, max_offset_sigma], u a uniform direction.
  double max_offset_sigma = 4.0;
  std::uint64_t seed = 1;  ///< probes are drawn in sample, step, probe order from this seed
  /// Bin edges of the predicted probability, increasing from 0 to 1; the default is dense in
  /// [0.001, 0.1], where a planner's chance constraints live.
  std::vector<double> bin_edges = {0.0,  1e-4, 1e-3, 2e-3, 5e-3, 1e-2,
                                   2e-2, 5e-2, 0.1,  0.2,  0.5,  1.0};
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// A closed interval.
struct Interval {
  double lo = 0.0, hi = 0.0;  ///< bounds, lo <= hi
};

/// One bin of the reliability diagram: probes whose exact predicted P fell in [p_lo, p_hi)
/// (the last bin includes 1).
struct RiskCalibrationBin {
  double p_lo = 0.0, p_hi = 0.0;  ///< the bin's range of predicted P
  std::size_t probes = 0;         ///< probes whose predicted P fell in the bin
  std::size_t hits = 0;           ///< probes whose disc contained the true position
  double predicted = 0.0;         ///< mean predicted P (NaN when the bin is empty)
  double observed = 0.0;          ///< hits / probes (NaN when empty)
  Interval ci95_observed;         ///< Wilson score interval of observed
  double ratio = 0.0;             ///< observed / predicted (NaN when empty or predicted is 0)
  Interval ci95_ratio;            ///< ci95_observed / predicted
};

/// Risk calibration of a predictor (the direct test that "the promised risk holds"): for every
/// step with a true position, probe discs are placed around the predicted mean, the predictor's
/// exact collision probability (discProbability, mixtures as weighted sums) is compared with
/// whether the true position fell in the disc, and probes are binned by predicted P. Probes of
/// one step share a truth, so the Wilson intervals (which assume independent probes) are
/// somewhat narrow; docs/collision.md. Throws covnav::Error for invalid options.
std::vector<RiskCalibrationBin> computeRiskCalibration(
    const std::vector<CalibrationSample>& samples, const RiskCalibrationOptions& options = {});

/// Pools bins computed with the same edges (probes and hits add; predicted is probe-weighted).
/// Throws covnav::Error when the edges differ.
std::vector<RiskCalibrationBin> mergeRiskCalibration(
    const std::vector<std::vector<RiskCalibrationBin>>& parts);

/// Wilson score interval for hits out of n at 95 % (z = 1.96); [0, 1] when n = 0.
Interval wilsonInterval(std::size_t hits, std::size_t n);

}  // namespace covnav::collision
