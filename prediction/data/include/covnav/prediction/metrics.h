#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "covnav/core/predicted_trajectory.h"

namespace covnav::prediction {

/// The ideal fractions of a 2-D Gaussian inside Mahalanobis radius a: 1 - exp(-a^2 / 2).
constexpr double kIdealPpei1 = 0.39346934028736658;
constexpr double kIdealPpei3 = 0.98889100346175773;
/// The ideal median Mahalanobis distance of a 2-D Gaussian: sqrt(2 ln 2).
constexpr double kIdealMedianMahalanobis = 1.1774100225154747;
/// An agent whose observed net speed (straight-line distance between its first and last observed
/// positions over the time between them) is below this stands; the rest move (docs/metrics.md;
/// the threshold of scripts/error-profile.py and KinematicOptions::standing_speed_mps).
constexpr double kStandingSpeedMps = 0.05;

/// Which agents a report covers.
enum class AgentMotion { kAll, kMoving, kStanding };
/// "all", "moving" or "standing".
std::string agentMotionName(AgentMotion motion);

/// Per-step scores of one target agent in one window. The bootstrap resamples pedestrians
/// (all windows of one (scene, agent_id)), not these samples: windows slide with stride 1, so one
/// pedestrian gives many correlated samples.
struct SampleScores {
  std::string scene;
  std::int64_t first_frame = 0;
  int agent_id = -1;
  /// Net observed speed (m/s) of the agent: |last - first observed position| / elapsed time,
  /// 0 for a single observation; set by scoreWindows (NaN when unknown).
  double observed_speed_mps = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> displacement_m;  ///< |truth - mean|, the mean of the whole mixture
  std::vector<double> mahalanobis;     ///< of the top (highest-weight) component
  std::vector<double> hdr_level;       ///< hdrLevel(mixture, truth): inside HDR_a iff < a
  std::vector<double> nll;             ///< -log p(truth) of the full mixture, nats
  std::vector<double> nll_top;         ///< -log p(truth) of the top component, nats
  /// sqrt(det Sigma) of the mixture's covariance (moment-matched: the component covariances plus
  /// the spread of their means; for one Gaussian its own), m^2.
  std::vector<double> sqrt_det_m2;
  bool mixture = false;  ///< some step had more than one component
};

/// The samples of moving or standing agents (kStandingSpeedMps; all of them for kAll). Samples
/// without a known speed count as moving.
std::vector<SampleScores> selectAgents(const std::vector<SampleScores>& samples,
                                       AgentMotion motion);

/// Scores one predicted trajectory against the true positions (one per step); without
/// `hdr_levels` the HDR levels are left NaN (they are the costly part for many-component
/// mixtures). Throws covnav::Error when the lengths differ.
SampleScores scoreSample(const core::PredictedTrajectory& pred,
                         const std::vector<Eigen::Vector2d>& truth, bool hdr_levels = true);

struct MetricsOptions {
  int bootstrap_replicates = 1000;
  std::uint64_t bootstrap_seed = 12345;
  /// Nominal levels of the calibration curve.
  std::vector<double> calibration_levels = {0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35,
                                            0.40, 0.45, 0.50, 0.55, 0.60, 0.65, 0.70,
                                            0.75, 0.80, 0.85, 0.90, 0.95, 0.99};
  /// Nominal levels of the HDR coverage curve (any mixture).
  std::vector<double> coverage_levels = {0.05, 0.10, 0.15, 0.20, 0.25,  0.30, 0.35, 0.40,
                                         0.45, 0.50, 0.55, 0.60, 0.65,  0.70, 0.75, 0.80,
                                         0.85, 0.90, 0.95, 0.99, 0.995, 0.999};
};

struct Interval {
  double lo = 0.0, hi = 0.0;
};

/// Aggregated metrics of one predictor on one set of samples. Fractions (PPEI, coverage) are in
/// [0, 1]; distances in metres; NLL in nats per 2-D point.
struct MetricsReport {
  std::size_t samples = 0;
  std::size_t pedestrians = 0;  ///< distinct (scene, agent_id): the clusters the bootstrap draws
  int horizon = 0;
  bool mixture = false;
  double ade = 0, fde = 0;
  double ppei1 = 0, ppei1_std = 0, ppei3 = 0, ppei3_std = 0;  ///< mean / std over the steps
  /// HDR coverage at the masses of PPEI_1 and PPEI_3 (39.35 %, 98.89 %): mean / std over the
  /// steps of the fraction of truths inside the region; equal to PPEI for one Gaussian.
  double hdr1 = 0, hdr1_std = 0, hdr3 = 0, hdr3_std = 0;
  double median_mahalanobis = 0;
  double nll = 0;                ///< mixture NLL (equals nll_top for a single Gaussian)
  double nll_top = 0;            ///< NLL of the highest-weight component
  double calibration_error = 0;  ///< mean |coverage - nominal| over the levels
  double sharpness = 0;          ///< mean sqrt(det Sigma), m^2
  /// 95 % percentile intervals of a cluster bootstrap: each replicate draws as many pedestrians
  /// as there are, with replacement, and takes all their samples (docs/metrics.md).
  Interval ci_ade, ci_fde, ci_ppei1, ci_ppei3, ci_hdr1, ci_hdr3;

  struct PerStep {
    std::vector<double> ade, ppei1, ppei3, hdr1, hdr3, median_mahalanobis, mahalanobis_q25,
        mahalanobis_q75, nll, sharpness;
  } per_horizon;
  /// Mahalanobis-ellipse coverage of the top component at calibration_levels.
  std::vector<double> calibration_levels, calibration_coverage;
  /// HDR coverage (fraction of truths with hdr_level < level) at coverage_levels, with 95 %
  /// cluster-bootstrap intervals.
  std::vector<double> coverage_levels, coverage;
  std::vector<Interval> ci_coverage;

  /// The number of bootstrapped figures per replicate: ade, fde, ppei1, ppei3, hdr1, hdr3.
  static constexpr int kBootstrapped = 6;
  /// Bootstrap replicates of the kBootstrapped figures, then the coverage curve's levels, kept so
  /// an average over splits can be bootstrapped split by split.
  std::vector<std::vector<double>> replicates;
};

/// Aggregates sample scores. Throws covnav::Error when there are none or the horizons differ.
MetricsReport computeMetrics(const std::vector<SampleScores>& samples,
                             const MetricsOptions& options = {});

/// The unweighted mean over reports (the published 'average' row over five splits); its
/// intervals come from averaging the splits' bootstrap replicates index by index.
MetricsReport averageReports(const std::vector<MetricsReport>& reports);

}  // namespace covnav::prediction
