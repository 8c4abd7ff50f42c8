#pragma once

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "covnav/scenarios/closed_loop/episode_result.h"

namespace covnav::scenarios {

/// An EpisodeResult (without its trace) as one line of JSON: the episodes files that `covnav run`
/// appends to and `covnav report` merges. Non-finite numbers are written as null.
std::string episodeToJson(const EpisodeResult& result);
/// Parses episodeToJson(); throws covnav::Error naming `where` (file:line) on a bad line, and on
/// one whose values cannot be (episodeProblem()).
EpisodeResult episodeFromJson(const std::string& line, const std::string& where);

/// Empty when an episode's values are possible, else what is not: negative or non-finite times
/// and lengths, `success` against the status, a success outside [0, its time limit + 1 s], a
/// promise outside [0, 1], delta outside (0, 1), more fallback cycles than cycles.
std::string episodeProblem(const EpisodeResult& result);

/// What identifies an episode's result across shards and reruns: the scenario file (its id and
/// name), episode, predictor, risk model (and controller, when not the planner), delta and
/// pedestrian motion.
std::string episodeKey(const EpisodeResult& result);

/// Calls `episode(result, where)` for each non-empty line of one episode file, plain JSONL or
/// gzip-compressed, in file order, where = "file:line". Throws covnav::Error naming file:line on a
/// malformed or impossible line (episodeFromJson) and when the file cannot be read. The one
/// reader of episode files (the report, a resumed run, the merge of `covnav run --jobs`).
void forEachEpisodeInFile(const std::string& file,
                          const std::function<void(EpisodeResult&&, const std::string&)>& episode);

/// Reads every `episodes*.jsonl` and `episodes*.jsonl.gz` file in the folders (not recursive),
/// keeping the first result of each episodeKey(). Throws covnav::Error naming file:line on a
/// malformed or impossible line, on two different scenario files of one name, and when a
/// folder does not exist.
std::vector<EpisodeResult> readEpisodeFolders(const std::vector<std::string>& folders);

/// A two-sided 95 % interval.
using Interval = std::array<double, 2>;

/// The exact (Clopper-Pearson) two-sided 95 % interval of a binomial proportion k / n.
Interval clopperPearson95(std::size_t k, std::size_t n);

/// The exact (Garwood) two-sided 95 % interval of a Poisson mean from one count k.
Interval poissonMean95(std::size_t k);

/// Whether a plan status (planner::planStatusName) is a plan within delta: solved,
/// approximate or fallback.
bool withinDeltaStatus(const std::string& status);

/// The time an episode's robot spent below `speed_mps` (from EpisodeResult::robot, each control
/// step counted slow when its mean of the two end speeds is below); NaN without robot states.
double timeBelowSpeed(const EpisodeResult& episode, double speed_mps);

/// Percentiles of latencies, milliseconds (nearest rank).
struct LatencySummary {
  double p50_ms = 0.0, p95_ms = 0.0, max_ms = 0.0;
};

/// The aggregate of the episodes of one (scenario, predictor, risk model, delta, motion).
struct ResultRow {
  /// A scenario name, or kPooledRecorded (kPooledReplace) for the ETH/UCY scenes' crossing
  /// (replace-a-pedestrian) episodes together.
  std::string scenario;
  std::string predictor;
  std::string risk_model;
  std::string controller = "planner";                       ///< EpisodeResult::controller
  double delta = std::numeric_limits<double>::quiet_NaN();  ///< NaN: margin model or `none`
  std::string motion;
  bool oracle = false;
  bool has_promise = false;
  /// A risk budget per drive (EpisodeResult::risk_budget; delta is the budget).
  bool per_drive = false;
  /// Per drive: the drives whose promise exceeded the budget (the promise's own failure rate),
  /// the cycles whose executed bound exceeded their allocation, and the mean over drives of the
  /// promise's parts within and over the cycles' allocations.
  std::size_t over_budget_episodes = 0, over_allocation_cycles = 0;
  double mean_promise_within_allocation = 0.0, mean_promise_over_allocation = 0.0;
  std::size_t episodes = 0, successes = 0, collisions = 0, collisions_robot_stopped = 0;
  /// With a pedestrian seen too late to stop for (EpisodeResult::collision_unobserved).
  std::size_t collisions_unobserved = 0;
  /// A pedestrian seen in time walked into the standing robot (disjoint from the unseen ones;
  /// collisions_robot_stopped counts every contact with the robot standing, unseen or not).
  std::size_t collisions_walk_in = 0;
  /// Neither a walk-in on the standing robot nor an unseen pedestrian: collisions =
  /// unobserved + walk_in + avoidable.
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
  std::size_t cycles = 0;
  /// Shares of all cycles by plan status (pooled over episodes): `fallback` (braking within
  /// delta), `infeasible` (nothing within delta: the least-risk escape), `timeout`,
  /// `approximate` (within delta, short of goal and horizon).
  double fallback_rate = 0.0, infeasible_rate = 0.0, timeout_cycle_rate = 0.0;
  double approximate_rate = 0.0;
  /// Episodes with at least one infeasible cycle, and collisions (every class) that came at
  /// most 2 s after the start of an infeasible cycle.
  std::size_t episodes_with_infeasible = 0, collisions_after_infeasible = 0;

  /// The promise tested on what it covers. Within delta: the executed segments of cycles whose
  /// plan was within delta (solved, approximate, fallback); their summed bounds are an upper
  /// bound on the expected number of collisions in them (with pedestrians the predictor saw,
  /// when the predictions are right), set against the collisions with pedestrians seen in time
  /// that began during such a segment. Over delta: the same sums for the other cycles.
  ///
  /// With a risk budget per drive (per_drive): the same sums over drives instead of cycles, a
  /// drive within budget when its promise (the summed executed bounds) is at most the budget.
  double within_bound_sum = 0.0, over_bound_sum = 0.0;
  std::size_t within_collisions = 0, over_collisions = 0;
  /// within_collisions / within_bound_sum with its exact (Garwood) Poisson 95 % interval; NaN
  /// when nothing was promised.
  double within_ratio = std::numeric_limits<double>::quiet_NaN();
  Interval within_ratio_ci95{
      {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()}};

  /// Arrival, from the robot's states (NaN where the episode files predate them): over the
  /// timeouts, the median distance left to the goal and the median share of the straight line
  /// covered (1 - distance left / straight line); over all episodes, the mean time spent below
  /// 0.1 m/s and the mean progress towards the goal per cycle (straight line - distance left,
  /// over cycles).
  double timeout_distance_left_m = std::numeric_limits<double>::quiet_NaN();
  double timeout_line_covered = std::numeric_limits<double>::quiet_NaN();
  double slow_time_s = std::numeric_limits<double>::quiet_NaN();
  double progress_per_cycle_m = std::numeric_limits<double>::quiet_NaN();
  LatencySummary latency_prediction, latency_planning, latency_refinement, latency_cycle;
};

/// The name of the pooled rows of the recorded (ETH/UCY) scenarios.
constexpr const char* kPooledRecorded = "eth_ucy_pooled";
/// The pooled rows of the replace-a-pedestrian episodes (EpisodeResult::replaces_agent >= 0),
/// kept apart from the crossing episodes' kPooledRecorded.
constexpr const char* kPooledReplace = "eth_ucy_replace_pooled";

/// Whether a row's scenario is one of the pooled names.
inline bool isPooled(const std::string& scenario) {
  return scenario == kPooledRecorded || scenario == kPooledReplace;
}

/// Aggregates episodes into rows: one per (scenario, predictor, risk model, delta, motion), and
/// one pooled row per (predictor, risk model, delta, motion) and protocol over the recorded
/// (ETH/UCY) scenarios, when two or more of them have results. Rows are sorted by predictor, risk
/// model, delta, motion, then pooled first, then scenario.
std::vector<ResultRow> aggregateEpisodes(const std::vector<EpisodeResult>& episodes);

/// The rows as JSON: {"results": [{"scenario", "predictor", "delta", "episodes", "success_rate",
/// "collision_rate", "ci95": {"collision_rate": [lo, hi], ...}, "mean_promised_risk",
/// "mean_promised_risk_estimate", "time_to_goal_s", "min_clearance_m", "fallback_rate",
/// "latency_p95_ms", ...}]} (docs/closed_loop.md lists every field).
std::string resultsJson(const std::vector<ResultRow>& rows);

/// The rows as markdown: one table per delta (and one for the rows without a delta), a row per
/// predictor and scenario.
std::string resultsMarkdown(const std::vector<ResultRow>& rows);

/// The promise on what it covers, per episode: the collisions with pedestrians seen in time
/// during executed segments within delta (count / episodes, with its Poisson 95 % interval)
/// against the mean summed bound of those segments, for the pooled rows (or every row when none
/// is pooled), one panel per delta, log axes, as SVG. Rows without a promise are left out.
std::string realizedVsPromisedSvg(const std::vector<ResultRow>& rows);

/// The margin sweep as a curve: collision and success rate against the margin (m) for the
/// pooled margin rows (or every margin row of one scenario when none is pooled), as SVG; empty
/// when there are no margin rows.
std::string marginSweepSvg(const std::vector<ResultRow>& rows);

}  // namespace covnav::scenarios
