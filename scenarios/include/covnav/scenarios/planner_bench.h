#pragma once

#include <string>
#include <vector>

#include "covnav/planner/risk_aware_planner.h"

namespace covnav::scenarios {

/// Configuration of runPlannerBenchmark() (`covnav bench planner`).
struct PlannerBenchOptions {
  std::vector<int> pedestrians = {0, 5, 10, 20, 30, 50};
  std::vector<std::string> planners = planner::RiskAwarePlanner::algorithms();  ///< all
  int runs = 10;  ///< seeded scenes per pedestrian count
  /// Every plan's options (the planner's defaults): delta, the deadline under test deadline_ms
  /// (iterations 0), on the planning thread's CPU clock with cpu_time_budget (a shared machine)
  /// instead of the wall clock, and how one agent's risk adds up over time (risk.temporal). Each
  /// case sets algorithm and refine; the reference runs deadline_ms = reference_ms.
  planner::PlannerOptions planner;
  double reference_ms = 2000.0;  ///< the long run each scene is solved with for comparison
  /// Non-empty: also run OMPL's own benchmark (planner::writeOmplBenchmarkLog, the search alone,
  /// runs x planners at the deadline) on each density's first scene and write
  /// DIR/ompl_<N>_pedestrians.log for ompl_benchmark_statistics. The folder must exist.
  std::string ompl_log_dir;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// One (planner, pedestrians, refine) cell of the benchmark.
struct PlannerBenchCase {
  std::string planner;
  int pedestrians = 0;
  bool refine = true;
  int runs = 0;
  /// Time to the first solution (candidate or tree), ms on the budget's clock: the median over
  /// runs that found one, and the nearest-rank 95th percentile over all runs, infinite (JSON
  /// null) when more than 5 % of the runs found none.
  double first_solution_p50_ms = -1.0, first_solution_p95_ms = -1.0;
  double solved_rate = 0.0;     ///< status solved at the deadline
  double mean_cost = 0.0;       ///< over solved runs
  double mean_cost_2s = 0.0;    ///< the same scenes' 2 s SST + refinement cost (solved ones)
  double overrun_p99_ms = 0.0;  ///< total time past the deadline, 99th percentile (>= 0)
  double total_p50_ms = 0.0;
};

struct PlannerBenchReport {
  std::vector<PlannerBenchCase> cases;
  int reference_solved = 0, reference_runs = 0;  ///< scenes the 2 s run solved
  double peak_rss_mb = 0.0;        ///< the whole process's peak resident set (libtorch included)
  double start_peak_rss_mb = 0.0;  ///< the same before the first scene was planned
  /// What planning added to the process's peak: peak_rss_mb - start_peak_rss_mb.
  double planningPeakGrowthMb() const { return peak_rss_mb - start_peak_rss_mb; }
  std::vector<std::string> ompl_logs;  ///< the OMPL benchmark logs written (ompl_log_dir)
};

/// Runs the planner on seeded synthetic crowds (scenarios::makeSyntheticCrowd: every pedestrian
/// crosses the straight line to the goal), one thread, prediction excluded.
PlannerBenchReport runPlannerBenchmark(const PlannerBenchOptions& options, bool progress = true);

/// The report as JSON: {"cases": [...], "reference_solved", "reference_runs", "peak_rss_mb",
/// "planning_peak_growth_mb"}.
std::string plannerBenchJson(const PlannerBenchReport& report);

}  // namespace covnav::scenarios

namespace covnav::scenarios {

/// The planner options of `covnav bench risk-bound`: 3000 iterations per plan (deterministic),
/// delta 0.2, risk weight 1 and Boole's `any` over time. A large delta and a small risk weight
/// make the planner spend its risk budget, so the plans carry probabilities that a Monte Carlo
/// estimate resolves (a plan that keeps its risk at 1e-4 says nothing about the bound's
/// looseness with 1e4 samples).
planner::PlannerOptions riskTightnessPlannerDefaults();

/// Configuration of runRiskTightness() (`covnav bench risk-bound`).
struct RiskTightnessOptions {
  std::vector<int> pedestrians = {5, 10, 20};
  int scenes = 10;      ///< seeded scenes per count
  int samples = 20000;  ///< Monte Carlo crowds per plan and correlation model
  /// Every plan's options: riskTightnessPlannerDefaults(); its iterations (an iteration budget,
  /// deterministic), delta, risk_weight and risk.temporal are the benchmark's flags.
  planner::PlannerOptions planner = riskTightnessPlannerDefaults();
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// One planned scene: the planner's continuous-time bound, its per-instant estimate, and the
/// Monte Carlo joint collision probability of the same plan under both temporal correlation
/// models (independent steps; one shared draw per agent).
struct RiskTightnessRow {
  int pedestrians = 0;
  int seed = 0;
  /// "planned" (the planner's plan) or "straight" (full acceleration along the straight line to
  /// the goal, ignoring the crowd: a plan with a measurable risk).
  std::string trajectory;
  std::string status;
  double bound = 0.0, estimate = 0.0;
  double mc_independent = 0.0, mc_shared = 0.0;  ///< fractions of sampled crowds that collide
  int samples = 0;
  int hits_independent = 0, hits_shared = 0;
};

std::vector<RiskTightnessRow> runRiskTightness(const RiskTightnessOptions& options,
                                               bool progress = true);

}  // namespace covnav::scenarios
