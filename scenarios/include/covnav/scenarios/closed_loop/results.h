#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "covnav/scenarios/closed_loop/runner.h"

namespace covnav::scenarios {

/// An EpisodeResult (without its trace) as one line of JSON: the episodes files that `covnav run`
/// appends to and `covnav report` merges. Non-finite numbers are written as null.
std::string episodeToJson(const EpisodeResult& result);
/// Parses episodeToJson(); throws covnav::Error naming `where` (file:line) on a bad line.
EpisodeResult episodeFromJson(const std::string& line, const std::string& where);

/// What identifies an episode's result across shards and reruns: scenario, episode, predictor,
/// risk model, delta and pedestrian motion.
std::string episodeKey(const EpisodeResult& result);

/// Reads every `episodes*.jsonl` file in the folders (not recursive), keeping the first result of
/// each episodeKey(). Throws covnav::Error naming file:line on a malformed line, and when a
/// folder does not exist.
std::vector<EpisodeResult> readEpisodeFolders(const std::vector<std::string>& folders);

/// A two-sided 95 % interval.
using Interval = std::array<double, 2>;

/// The exact (Clopper-Pearson) two-sided 95 % interval of a binomial proportion k / n.
Interval clopperPearson95(std::size_t k, std::size_t n);

/// Percentiles of latencies, milliseconds (nearest rank).
struct LatencySummary {
  double p50_ms = 0.0, p95_ms = 0.0, max_ms = 0.0;
};

/// The aggregate of the episodes of one (scenario, predictor, risk model, delta, motion).
struct ResultRow {
  std::string scenario;  ///< a scenario name, or kPooledRecorded for the ETH/UCY scenes together
  std::string predictor;
  std::string risk_model;
  double delta = std::numeric_limits<double>::quiet_NaN();  ///< NaN: margin model or `none`
  std::string motion;
  bool oracle = false;
  bool has_promise = false;
  std::size_t episodes = 0, successes = 0, collisions = 0, collisions_robot_stopped = 0;
  std::size_t collisions_unobserved = 0;  ///< with a pedestrian no cycle had observed
  /// Neither a walk-in on the standing robot nor an unobserved pedestrian.
  std::size_t collisions_avoidable = 0;
  std::size_t static_collisions = 0, timeouts = 0, left_map = 0, errors = 0;
  double success_rate = 0.0, collision_rate = 0.0;
  Interval success_ci95{{0.0, 0.0}}, collision_ci95{{0.0, 0.0}};
  /// The avoidable collisions' rate: the robot moving and the pedestrian observed before.
  double collision_avoidable_rate = 0.0;
  Interval collision_avoidable_ci95{{0.0, 0.0}};
  /// Means over episodes of the upper promise (union bound) and of the lower estimate, with
  /// normal 95 % intervals of the mean.
  double mean_promised_risk = 0.0, mean_promised_risk_estimate = 0.0;
  Interval promised_risk_ci95{{0.0, 0.0}};
  double time_to_goal_s = std::numeric_limits<double>::quiet_NaN();  ///< mean over successes
  /// Paired with the oracle (same scenario, episode, motion and delta; delta 0.05 or the oracle's
  /// smallest one for rows without a delta) over the episodes both completed: mean time over
  /// mean oracle time. NaN without pairs.
  double time_to_goal_vs_oracle = std::numeric_limits<double>::quiet_NaN();
  std::size_t oracle_pairs = 0;
  double min_clearance_m = std::numeric_limits<double>::quiet_NaN();  ///< mean of episode minima
  double path_length_m = 0.0, jerk_rms_mps3 = 0.0;
  double fallback_rate = 0.0;  ///< mean over episodes of the share of braking cycles
  std::size_t cycles = 0;
  LatencySummary latency_prediction, latency_planning, latency_refinement, latency_cycle;
};

/// The name of the pooled rows of the recorded (ETH/UCY) scenarios.
constexpr const char* kPooledRecorded = "eth_ucy_pooled";

/// Aggregates episodes into rows: one per (scenario, predictor, risk model, delta, motion), and
/// one pooled row per (predictor, risk model, delta, motion) over the recorded (ETH/UCY)
/// scenarios, when two or more of them have results. Rows are sorted by predictor, risk model,
/// delta, motion, then pooled first, then scenario.
std::vector<ResultRow> aggregateEpisodes(const std::vector<EpisodeResult>& episodes);

/// The rows as JSON: {"results": [{"scenario", "predictor", "delta", "episodes", "success_rate",
/// "collision_rate", "ci95": {"collision_rate": [lo, hi], ...}, "mean_promised_risk",
/// "mean_promised_risk_estimate", "time_to_goal_s", "min_clearance_m", "fallback_rate",
/// "latency_p95_ms", ...}]} (docs/closed_loop.md lists every field).
std::string resultsJson(const std::vector<ResultRow>& rows);

/// The rows as markdown: one table per delta (and one for the rows without a delta), a row per
/// predictor and scenario.
std::string resultsMarkdown(const std::vector<ResultRow>& rows);

/// The realized collision rate (with its 95 % interval) against the promise (from the lower
/// estimate to the upper bound) of the pooled rows (or of every row when none is pooled), one
/// panel per delta, log axes, as SVG. Rows without a promise are left out.
std::string realizedVsPromisedSvg(const std::vector<ResultRow>& rows);

/// The margin sweep as a curve: collision and success rate against the margin (m) for the
/// pooled margin rows (or every margin row of one scenario when none is pooled), as SVG; empty
/// when there are no margin rows.
std::string marginSweepSvg(const std::vector<ResultRow>& rows);

}  // namespace covnav::scenarios
