#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <map>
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
  /// The sum of predicted P over the bin's probes: the hits a calibrated predictor expects.
  double expected_hits = 0.0;
  /// RiskCalibrationTally only: pedestrians with a probe in the bin, and the 95 % percentile
  /// interval of hits / expected_hits from a cluster bootstrap over pedestrians (NaN when not
  /// bootstrapped or empty).
  std::size_t pedestrians = 0;
  Interval ci95_ratio_cluster{std::numeric_limits<double>::quiet_NaN(),
                              std::numeric_limits<double>::quiet_NaN()};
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

/// The predictor-independent probe rule of `covnav evaluate --risk-calibration`
/// (docs/collision.md): around an anchor known before any predictor runs (the constant-velocity
/// extrapolation of the observed track), probe centres at anchor + rho (cos a, sin a) with rho
/// uniform in [0, reach_m] and a uniform, reach_m = reach_base_m + reach_per_s * lead time, from
/// a generator seeded by (seed, key, step) alone: every predictor meets the same discs.
struct ProbeRule {
  double radius_m = 0.6;  ///< R of the probe discs (robot + pedestrian radius)
  int probes_per_step = 4;
  double reach_base_m = 0.4;  ///< 4 x (0.1 m + 0.25 m/s x lead): four "typical sigmas"
  double reach_per_s = 1.0;
  std::uint64_t seed = 1;
  std::string validate() const;  ///< empty when valid
};

/// The probe centres of one target (key: e.g. a hash of scene, window and agent) at one step
/// whose truth lies lead_s after t0.
std::vector<Eigen::Vector2d> probeCentres(const Eigen::Vector2d& anchor, double lead_s,
                                          std::uint64_t key, int step, const ProbeRule& rule);

/// Risk calibration accumulated probe by probe with the pedestrian each probe belongs to, so
/// its intervals can resample pedestrians (windows sliding with stride 1 give one pedestrian
/// many correlated probes). Tallies of different splits merge into a pooled one.
class RiskCalibrationTally final {
 public:
  /// Bin edges as RiskCalibrationOptions::bin_edges (validated the same way).
  explicit RiskCalibrationTally(std::vector<double> bin_edges = RiskCalibrationOptions{}.bin_edges);
  /// One probe disc: the exact collision probability of `mixture` with the disc (centre,
  /// radius_m), whether `truth` lies in it, and the pedestrian (cluster) it belongs to.
  /// Returns that probability.
  double add(const core::GaussianMixture2& mixture, const Eigen::Vector2d& truth,
             const Eigen::Vector2d& centre, double radius_m, std::uint64_t cluster);
  /// One probe whose predicted probability `p` and hit are already known (e.g. the same probe
  /// tallied again in a subset, binned as add() bins it). Throws covnav::Error for a NaN p.
  void addProbability(double p, bool hit, std::uint64_t cluster);
  /// Adds another tally's probes (same edges; its clusters are taken as distinct from this
  /// one's only if their keys differ). Throws covnav::Error when the edges differ.
  void merge(const RiskCalibrationTally& other);
  /// The bins with Wilson intervals and, for replicates > 0, cluster-bootstrap intervals of the
  /// ratio (percentile, `replicates` draws of as many pedestrians as there are, with
  /// replacement, from `seed`).
  std::vector<RiskCalibrationBin> bins(int replicates = 1000, std::uint64_t seed = 12345) const;
  std::size_t clusters() const { return cells_.size(); }

 private:
  struct Cell {
    std::size_t probes = 0, hits = 0;
    double predicted = 0.0;
  };
  std::vector<double> edges_;
  std::map<std::uint64_t, std::vector<Cell>> cells_;  ///< per cluster, per bin
};

}  // namespace covnav::collision
