#include "covnav/scenarios/planner_bench.h"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "covnav/core/error.h"
#include "covnav/core/progress.h"
#include "covnav/core/quantile.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/scenarios/synthetic_crowd.h"

namespace covnav::scenarios {

std::string PlannerBenchOptions::validate() const {
  std::ostringstream os;
  if (pedestrians.empty()) os << "no pedestrian counts";
  for (int p : pedestrians)
    if (os.tellp() == 0 && (p < 0 || p > 1000)) os << "pedestrian counts must be in [0, 1000]";
  for (const auto& p : planners)
    if (os.tellp() == 0) os << planner::RiskAwarePlanner::unknownAlgorithm(p);
  if (os.tellp() == 0 && (runs < 1 || runs > 100000)) os << "runs must be in [1, 100000]";
  if (os.tellp() == 0 && !(reference_ms > 0.0 && reference_ms <= 600000.0))
    os << "reference time must be in (0, 600000] ms";
  if (os.tellp() == 0) os << planner.validate();
  if (os.tellp() == 0 && planner.iterations != 0)
    os << "the benchmark plans under a deadline: planner iterations must be 0";
  return os.str();
}

namespace {

/// The process's peak resident set so far, in MB.
double peakRssMb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// The q-quantile (linear) of v; -1 (the report's "none") for an empty set.
double percentile(const std::vector<double>& v, double q) {
  return v.empty() ? -1.0 : core::quantile(v, q, core::QuantileRule::kLinear);
}

/// The scenes of one density and their reference (o.reference_ms) costs and outcomes.
struct DensityScenes {
  std::vector<SyntheticCrowd> scenes;
  std::vector<double> ref_cost;
  std::vector<bool> ref_solved;
};

/// Makes the o.runs scenes of peds pedestrians and plans each with the reference deadline.
DensityScenes referenceScenes(const PlannerBenchOptions& o, int peds, PlannerBenchReport& report,
                              core::ProgressBar& bar, std::size_t& done) {
  DensityScenes d;
  for (int run = 0; run < o.runs; ++run) {
    SyntheticCrowdOptions so;
    so.pedestrians = peds;
    so.seed = static_cast<std::uint64_t>(1000 * peds + run + 1);
    d.scenes.push_back(makeSyntheticCrowd(so));
    const auto& sc = d.scenes.back();
    const planner::PlanningWorld world(sc.lo_m, sc.hi_m, sc.obstacles);
    planner::PlannerOptions po = o.planner;
    po.deadline_ms = o.reference_ms;
    planner::RobotState start;
    const auto r =
        planner::RiskAwarePlanner().plan(start, {sc.goal_m, 0.3}, sc.predictions, world, po);
    d.ref_solved.push_back(r.status == planner::PlanStatus::kSolved);
    d.ref_cost.push_back(r.cost_after);
    report.reference_runs++;
    report.reference_solved += d.ref_solved.back() ? 1 : 0;
    bar.update(++done);
  }
  return d;
}

/// OMPL's own benchmark of the search on this density's first scene, its log under
/// o.ompl_log_dir.
void writeDensityOmplLog(const PlannerBenchOptions& o, int peds, const SyntheticCrowd& sc,
                         PlannerBenchReport& report) {
  const planner::PlanningWorld world(sc.lo_m, sc.hi_m, sc.obstacles);
  const planner::PlannerOptions& po = o.planner;
  planner::OmplBenchmarkRequest req;
  req.algorithms = o.planners;
  req.time_limit_s = o.planner.deadline_ms / 1000.0;
  req.runs = o.runs;
  req.experiment = "covnav_" + std::to_string(peds) + "_pedestrians";
  const std::string path = o.ompl_log_dir + "/ompl_" + std::to_string(peds) + "_pedestrians.log";
  planner::writeOmplBenchmarkLog(planner::RobotState{}, {sc.goal_m, 0.3}, sc.predictions, world, po,
                                 req, path);
  report.ompl_logs.push_back(path);
}

/// One planner (with or without refinement) on every scene of one density, against the
/// reference costs.
PlannerBenchCase benchCase(const PlannerBenchOptions& o, const std::string& name, bool refine,
                           int peds, const DensityScenes& d, core::ProgressBar& bar,
                           std::size_t& done) {
  PlannerBenchCase c;
  c.planner = name;
  c.pedestrians = peds;
  c.refine = refine;
  c.runs = o.runs;
  std::vector<double> first, overrun, total;
  int solved = 0, cost_n = 0;
  double cost_sum = 0.0, cost2_sum = 0.0;
  for (int run = 0; run < o.runs; ++run) {
    const auto& sc = d.scenes[run];
    const planner::PlanningWorld world(sc.lo_m, sc.hi_m, sc.obstacles);
    planner::PlannerOptions po = o.planner;
    po.algorithm = name;
    po.refine = refine;
    planner::RobotState start;
    const auto r =
        planner::RiskAwarePlanner().plan(start, {sc.goal_m, 0.3}, sc.predictions, world, po);
    if (r.timings.first_solution_ms >= 0.0) first.push_back(r.timings.first_solution_ms);
    overrun.push_back(std::max(0.0, r.timings.total_ms - o.planner.deadline_ms));
    total.push_back(r.timings.total_ms);
    if (r.status == planner::PlanStatus::kSolved) {
      ++solved;
      if (d.ref_solved[run]) {
        cost_sum += r.cost_after;
        cost2_sum += d.ref_cost[run];
        ++cost_n;
      }
    }
    bar.update(++done);
  }
  c.first_solution_p50_ms = percentile(first, 0.5);
  // A run without any solution counts as never (infinite) for the p95: the p95 is then
  // infinite (JSON null) when more than 5 % of the runs found nothing.
  std::vector<double> first_all = first;
  while (first_all.size() < static_cast<std::size_t>(o.runs))
    first_all.push_back(std::numeric_limits<double>::infinity());
  c.first_solution_p95_ms =
      core::quantile(std::move(first_all), 0.95, core::QuantileRule::kNearestRank);
  c.solved_rate = static_cast<double>(solved) / o.runs;
  c.mean_cost = cost_n ? cost_sum / cost_n : 0.0;
  c.mean_cost_2s = cost_n ? cost2_sum / cost_n : 0.0;
  c.overrun_p99_ms = percentile(overrun, 0.99);
  c.total_p50_ms = percentile(total, 0.5);
  return c;
}

}  // namespace

PlannerBenchReport runPlannerBenchmark(const PlannerBenchOptions& o, bool progress) {
  const std::string problem = o.validate();
  if (!problem.empty()) throw Error("planner benchmark: " + problem);
  PlannerBenchReport report;
  report.start_peak_rss_mb = peakRssMb();
  const std::size_t cells = o.pedestrians.size() * (1 + o.planners.size() * 2);
  core::ProgressBar bar("bench planner", cells * static_cast<std::size_t>(o.runs), progress);
  std::size_t done = 0;
  for (int peds : o.pedestrians) {
    // The scenes of this density and their 2 s reference costs.
    const DensityScenes d = referenceScenes(o, peds, report, bar, done);
    if (!o.ompl_log_dir.empty() && !d.scenes.empty()) {
      writeDensityOmplLog(o, peds, d.scenes.front(), report);
    }
    for (const auto& name : o.planners) {
      for (bool refine : {true, false}) {
        report.cases.push_back(benchCase(o, name, refine, peds, d, bar, done));
      }
    }
  }
  bar.finish();
  report.peak_rss_mb = peakRssMb();
  return report;
}

std::string plannerBenchJson(const PlannerBenchReport& r) {
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : r.cases) {
    cases.push_back({{"planner", c.planner},
                     {"pedestrians", c.pedestrians},
                     {"refine", c.refine},
                     {"runs", c.runs},
                     {"first_solution_p50_ms", c.first_solution_p50_ms},
                     {"first_solution_p95_ms", c.first_solution_p95_ms},
                     {"solved_rate", c.solved_rate},
                     {"mean_cost", c.mean_cost},
                     {"mean_cost_2s", c.mean_cost_2s},
                     {"overrun_p99_ms", c.overrun_p99_ms},
                     {"total_p50_ms", c.total_p50_ms}});
  }
  nlohmann::json j = {{"cases", cases},
                      {"reference_solved", r.reference_solved},
                      {"reference_runs", r.reference_runs},
                      {"peak_rss_mb", r.peak_rss_mb},
                      {"planning_peak_growth_mb", r.planningPeakGrowthMb()}};
  return j.dump(2);
}

}  // namespace covnav::scenarios

namespace covnav::scenarios {

planner::PlannerOptions riskTightnessPlannerDefaults() {
  planner::PlannerOptions p;
  p.iterations = 3000;
  p.delta = 0.2;
  p.risk_weight = 1.0;
  p.risk.temporal = planner::TemporalModel::kAny;
  return p;
}

std::string RiskTightnessOptions::validate() const {
  std::ostringstream os;
  if (pedestrians.empty()) os << "no pedestrian counts";
  for (int p : pedestrians)
    if (os.tellp() == 0 && (p < 1 || p > 1000)) os << "pedestrian counts must be in [1, 1000]";
  if (os.tellp() == 0 && (scenes < 1 || scenes > 10000)) os << "scenes must be in [1, 10000]";
  if (os.tellp() == 0 && (samples < 100 || samples > 10000000))
    os << "samples must be in [100, 10000000]";
  // The benchmark's own bounds (an iteration budget, a finite weight), then the planner's rules.
  if (os.tellp() == 0 && (planner.iterations < 1 || planner.iterations > 10000000))
    os << "iterations must be in [1, 10000000]";
  if (os.tellp() == 0 && !(planner.risk_weight < 1e9)) os << "risk weight must be in [0, 1e9)";
  if (os.tellp() == 0) os << planner.validate();
  return os.str();
}

namespace {

/// The straight line at full acceleration from rest and its per-interval risk bounds, by the
/// same interval rule as the planner (midpoint, half-chord travel plus the sub-step gap).
std::vector<planner::RobotState> straightLine(const SyntheticCrowd& sc,
                                              const planner::PlannerOptions& po,
                                              std::vector<double>& straight_risk) {
  std::vector<planner::RobotState> straight = {planner::RobotState{}};
  planner::CrowdRiskOptions ro = po.risk;
  ro.robot_radius_m = po.robot.radius_m;
  const planner::CrowdRisk crowd(sc.predictions, ro);
  const double t_end = std::min(po.horizon_s, crowd.horizonEnd());
  planner::RiskEvent last;
  while (straight.back().t_s < t_end - 1e-9) {
    const planner::RobotState a = straight.back();
    const planner::RobotState b = planner::propagate(po.robot, a, {po.robot.max_accel_mps2, 0.0},
                                                     po.propagation_step_s, po.integration_step_s);
    const double gap = 0.5 * po.robot.max_speed_mps * po.integration_step_s;
    straight_risk.push_back(crowd.intervalRisk(
        planner::chordInterval(a.t_s, std::min(b.t_s, t_end), a.position(), b.position(), gap),
        last, &last));
    straight.push_back(b);
  }
  return straight;
}

/// A trajectory whose risk bound is checked by Monte Carlo.
struct TightnessCandidate {
  std::string name;
  std::vector<planner::RobotState> traj;
  double bound, estimate;
};

/// The candidate's row: its bound and the Monte Carlo collision frequencies under independent
/// and shared draws.
RiskTightnessRow tightnessRow(const RiskTightnessOptions& o, int peds, int seed,
                              const SyntheticCrowd& sc, const planner::PlannerOptions& po,
                              const std::string& status, const TightnessCandidate& cand) {
  RiskTightnessRow row;
  row.pedestrians = peds;
  row.seed = seed;
  row.trajectory = cand.name;
  row.status = status;
  row.bound = cand.bound;
  row.estimate = cand.estimate;
  row.samples = o.samples;
  std::vector<double> t;
  std::vector<Eigen::Vector2d> p;
  for (const auto& s : cand.traj) {
    t.push_back(s.t_s);
    p.push_back(s.position());
  }
  const double radius = po.robot.radius_m + po.risk.pedestrian_radius_m;
  for (auto corr : {TemporalCorrelation::kIndependent, TemporalCorrelation::kShared}) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 7919u + peds);
    int hits = 0;
    for (int i = 0; i < o.samples; ++i) {
      const auto crowd = sampleCrowd(sc.predictions, corr, rng);
      for (std::size_t a = 0; a < crowd.size(); ++a) {
        if (sampledCollision(t, p, sc.predictions[a], crowd[a], radius)) {
          ++hits;
          break;
        }
      }
    }
    const double f = static_cast<double>(hits) / o.samples;
    if (corr == TemporalCorrelation::kIndependent) {
      row.mc_independent = f;
      row.hits_independent = hits;
    } else {
      row.mc_shared = f;
      row.hits_shared = hits;
    }
  }
  return row;
}

}  // namespace

std::vector<RiskTightnessRow> runRiskTightness(const RiskTightnessOptions& o, bool progress) {
  const std::string problem = o.validate();
  if (!problem.empty()) throw Error("risk-bound benchmark: " + problem);
  std::vector<RiskTightnessRow> rows;
  core::ProgressBar bar("bench risk-bound", o.pedestrians.size() * o.scenes, progress);
  std::size_t done = 0;
  for (int peds : o.pedestrians) {
    for (int seed = 1; seed <= o.scenes; ++seed) {
      SyntheticCrowdOptions so;
      so.pedestrians = peds;
      so.seed = static_cast<std::uint64_t>(500000 + 1000 * peds + seed);
      const auto sc = makeSyntheticCrowd(so);
      const planner::PlanningWorld world(sc.lo_m, sc.hi_m, sc.obstacles);
      const planner::PlannerOptions& po = o.planner;
      const auto r = planner::RiskAwarePlanner().plan(planner::RobotState{}, {sc.goal_m, 0.3},
                                                      sc.predictions, world, po);
      bar.update(++done);
      std::vector<double> straight_risk;
      const std::vector<planner::RobotState> straight = straightLine(sc, po, straight_risk);
      double straight_bound = 0.0;
      for (double x : straight_risk) straight_bound += x;
      std::vector<TightnessCandidate> candidates;
      if (r.safe() && r.trajectory.size() >= 2)
        candidates.push_back({"planned", r.trajectory, r.risk_joint, r.risk_estimate});
      candidates.push_back({"straight", straight, std::min(1.0, straight_bound), -1.0});
      for (const auto& cand : candidates) {
        const std::string status = cand.name == "planned" ? planner::planStatusName(r.status) : "-";
        rows.push_back(tightnessRow(o, peds, seed, sc, po, status, cand));
      }
    }
  }
  bar.finish();
  return rows;
}

}  // namespace covnav::scenarios
