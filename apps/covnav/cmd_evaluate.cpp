// `covnav evaluate`: scores predictors on the ETH/UCY leave-one-out splits or on any file of the
// same format, prints a markdown table and optionally writes JSON and per-horizon plots.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_common.h"
#include "covnav/collision/risk_calibration.h"
#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/prediction/calibration_split.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/prediction_io.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"
#include "svg_plot.h"

namespace covnav::apps {

namespace {

namespace pred = covnav::prediction;

struct EvaluateArgs {
  std::vector<std::string> predictors;
  std::string split;
  std::string data;
  std::vector<std::string> test_files;
  std::string json_out;
  std::string plot_dir;
  std::string models;
  std::string dump_dir;  ///< --dump: prediction JSON Lines of every scored window
  int bootstrap = 1000;
  bool no_progress = false;
  bool risk_calibration = false;  ///< --risk-calibration
  double probe_radius = 0.6;
  int probes = 4;
  std::string part = "test";  ///< test, or the selection / calibration half of val
};

struct Row {
  std::string predictor, split;
  bool oracle = false;
  pred::MetricsReport report;
  std::vector<collision::RiskCalibrationBin> risk_calibration{};  ///< with --risk-calibration
  pred::AgentMotion agents = pred::AgentMotion::kAll;
  std::size_t components = 1;  ///< the most mixture components of one step
  bool online = false;
};

/// The three agent sets every table reports.
constexpr pred::AgentMotion kMotions[] = {pred::AgentMotion::kAll, pred::AgentMotion::kMoving,
                                          pred::AgentMotion::kStanding};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// Mean |coverage - nominal| of the HDR coverage curve, percentage points.
double coverageError(const pred::MetricsReport& r) {
  double e = 0.0;
  for (std::size_t i = 0; i < r.coverage.size(); ++i)
    e += std::abs(r.coverage[i] - r.coverage_levels[i]);
  return r.coverage.empty() ? 0.0 : 100.0 * e / static_cast<double>(r.coverage.size());
}

std::string percentCell(double v, double sd, double ideal, const pred::Interval& ci) {
  return fmt("%.1f", 100 * v) + " +-" + fmt("%.1f", 100 * sd) + " (" +
         fmt("%+.1f", 100 * (v - ideal)) + ") [" + fmt("%.1f", 100 * ci.lo) + ", " +
         fmt("%.1f", 100 * ci.hi) + "]";
}

std::string markdownTable(const std::vector<Row>& rows) {
  std::ostringstream os;
  os << "| predictor | split | agents | K | samples (pedestrians) | ADE m [95% CI] | FDE m [95% "
        "CI] | PPEI1 % +-std (delta) [95% CI] | PPEI3 % +-std (delta) [95% CI] | HDR1 % +-std "
        "(delta) [95% CI] | HDR3 % +-std (delta) [95% CI] | cov. err % | median MD | NLL | "
        "sharpness m^2 |\n";
  os << "|---|---|---|---:|---:|---|---|---|---|---|---|---:|---:|---:|---:|\n";
  for (const auto& row : rows) {
    const auto& r = row.report;
    os << "| " << row.predictor << (row.oracle ? " (oracle*)" : "") << " | " << row.split << " | "
       << pred::agentMotionName(row.agents) << " | " << row.components << " | " << r.samples << " ("
       << r.pedestrians << ") | " << fmt("%.3f", r.ade) << " [" << fmt("%.2f", r.ci_ade.lo) << ", "
       << fmt("%.2f", r.ci_ade.hi) << "] | " << fmt("%.3f", r.fde) << " ["
       << fmt("%.2f", r.ci_fde.lo) << ", " << fmt("%.2f", r.ci_fde.hi) << "] | "
       << percentCell(r.ppei1, r.ppei1_std, pred::kIdealPpei1, r.ci_ppei1) << " | "
       << percentCell(r.ppei3, r.ppei3_std, pred::kIdealPpei3, r.ci_ppei3) << " | "
       << percentCell(r.hdr1, r.hdr1_std, pred::kIdealPpei1, r.ci_hdr1) << " | "
       << percentCell(r.hdr3, r.hdr3_std, pred::kIdealPpei3, r.ci_hdr3) << " | "
       << fmt("%.1f", coverageError(r)) << " | " << fmt("%.3f", r.median_mahalanobis) << " | "
       << fmt("%.3f", r.nll) << " | " << fmt("%.4f", r.sharpness) << " |\n";
  }
  os << "\nIdeal: PPEI1 and HDR1 39.35 %, PPEI3 and HDR3 98.89 %, median Mahalanobis distance "
        "1.177 (one Gaussian), cov. err. 0 (mean |coverage - nominal| of the HDR coverage curve "
        "over 22 levels from 5 % to 99.9 %). PPEI and median MD are of the top component, HDR of "
        "the whole mixture, ADE/FDE of the mixture mean; K: most components per step; agents: "
        "moving / standing by observed net speed (0.05 m/s). Rows marked oracle* see the true "
        "future. Intervals: cluster bootstrap over pedestrians (scene, agent id).\n";
  return os.str();
}

nlohmann::json percentVec(const std::vector<double>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (double x : v) j.push_back(100.0 * x);
  return j;
}

// ---- --risk-calibration: exact collision probability of probe discs vs the truth ------------

/// The probes of one target: the predictor-independent rule around the constant-velocity
/// extrapolation of the observed track (collision::ProbeRule, docs/collision.md).
void addProbes(collision::RiskCalibrationTally& tally, const collision::ProbeRule& rule,
               const pred::Window& w, std::size_t idx, const core::PredictedTrajectory& p) {
  const auto& track = w.observation.agents[idx];
  const auto motion = pred::detail::estimateMotion(track, pred::KinematicMean::kConstantVelocity);
  const std::uint64_t cluster = pred::pedestrianKey(w.scene, track.id);
  const std::uint64_t key =
      cluster ^ (static_cast<std::uint64_t>(w.first_frame) * 0x9e3779b97f4a7c15ull);
  const auto& truth = w.future[idx].p_world;
  for (std::size_t k = 0; k < p.steps.size() && k < truth.size(); ++k) {
    const double t = p.timeOf(k);
    for (const auto& c : collision::probeCentres(motion.meanAt(t), t - w.observation.t0_s, key,
                                                 static_cast<int>(k), rule)) {
      tally.add(p.steps[k], truth[k], c, rule.radius_m, cluster);
    }
  }
}

nlohmann::json riskCalibrationJson(const Row& row) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& b : row.risk_calibration) {  // NaN (empty bin) is written as null
    out.push_back({{"p_lo", b.p_lo},
                   {"p_hi", b.p_hi},
                   {"probes", b.probes},
                   {"hits", b.hits},
                   {"pedestrians", b.pedestrians},
                   {"predicted", b.predicted},
                   {"expected_hits", b.expected_hits},
                   {"observed", b.observed},
                   {"ratio", b.ratio},
                   {"ci95",
                    {{"observed", {b.ci95_observed.lo, b.ci95_observed.hi}},
                     {"ratio_wilson", {b.ci95_ratio.lo, b.ci95_ratio.hi}},
                     {"ratio", {b.ci95_ratio_cluster.lo, b.ci95_ratio_cluster.hi}}}}});
  }
  return out;
}

std::string riskCalibrationTable(const std::vector<Row>& rows, double probe_radius) {
  std::ostringstream os;
  os << "\nRisk calibration (the same probe discs of radius " << probe_radius
     << " m for every predictor, around the constant-velocity extrapolation; ideal "
        "observed/predicted = 1; the interval resamples pedestrians):\n\n"
     << "| predictor | split | P bin | probes (pedestrians) | predicted | expected hits | hits | "
        "observed/predicted [95% CI] |\n|---|---|---|---:|---:|---:|---:|---|\n";
  for (const auto& row : rows) {
    if (row.agents != pred::AgentMotion::kAll) continue;
    for (const auto& b : row.risk_calibration) {
      if (b.probes == 0) continue;
      os << "| " << row.predictor << " | " << (row.split == "average" ? "pooled" : row.split)
         << " | [" << b.p_lo << ", " << b.p_hi << ") | " << b.probes << " (" << b.pedestrians
         << ") | " << fmt("%.4g", b.predicted) << " | " << fmt("%.1f", b.expected_hits) << " | "
         << b.hits << " | " << fmt("%.3g", b.ratio) << " [" << fmt("%.3g", b.ci95_ratio_cluster.lo)
         << ", " << fmt("%.3g", b.ci95_ratio_cluster.hi) << "] |\n";
    }
  }
  return os.str();
}

/// reliability_<split>.svg: observed vs predicted probability on log axes, one line per
/// predictor, the diagonal for reference.
void writeReliabilityPlots(const std::vector<Row>& rows, const std::string& dir) {
  std::map<std::string, std::vector<const Row*>> by_split;
  for (const auto& r : rows) {
    if (r.agents == pred::AgentMotion::kAll && !r.risk_calibration.empty()) {
      by_split[r.split == "average" ? "pooled" : r.split].push_back(&r);
    }
  }
  for (const auto& [split, split_rows] : by_split) {
    LinePanel panel;
    panel.title = "Reliability of the exact collision probability";
    panel.x_label = "predicted P";
    panel.y_label = "observed frequency";
    panel.y_min = 1e-4;
    panel.x_log = panel.y_log = true;
    for (const Row* r : split_rows) {
      LineSeries s{r->predictor + (r->oracle ? "*" : ""), {}, {}, false, true};
      for (const auto& b : r->risk_calibration) {
        if (b.probes == 0) continue;
        s.x.push_back(b.predicted);
        s.y.push_back(b.observed);
      }
      panel.series.push_back(std::move(s));
    }
    panel.series.push_back({"ideal", {1e-4, 1.0}, {1e-4, 1.0}, true, false});
    const std::string path =
        (std::filesystem::path(dir) / ("reliability_" + split + ".svg")).string();
    core::writeFileAtomic(path, renderSvg({panel}, "Risk calibration: " + split));
    std::cerr << "wrote " << path << "\n";
  }
}

nlohmann::json rowJson(const Row& row) {
  const auto& r = row.report;
  const auto& ph = r.per_horizon;
  nlohmann::json j;
  j["predictor"] = row.predictor;
  j["split"] = row.split;
  j["agents"] = pred::agentMotionName(row.agents);
  j["components"] = row.components;
  j["online"] = row.online;
  j["samples"] = r.samples;
  j["pedestrians"] = r.pedestrians;
  j["oracle"] = row.oracle;
  j["mixture"] = r.mixture;
  j["ade"] = r.ade;
  j["fde"] = r.fde;
  j["ppei1"] = 100 * r.ppei1;
  j["ppei1_std"] = 100 * r.ppei1_std;
  j["ppei1_delta"] = 100 * (r.ppei1 - pred::kIdealPpei1);
  j["ppei3"] = 100 * r.ppei3;
  j["ppei3_std"] = 100 * r.ppei3_std;
  j["ppei3_delta"] = 100 * (r.ppei3 - pred::kIdealPpei3);
  j["hdr1"] = 100 * r.hdr1;
  j["hdr1_std"] = 100 * r.hdr1_std;
  j["hdr3"] = 100 * r.hdr3;
  j["hdr3_std"] = 100 * r.hdr3_std;
  j["ci95"] = {{"ade", {r.ci_ade.lo, r.ci_ade.hi}},
               {"fde", {r.ci_fde.lo, r.ci_fde.hi}},
               {"ppei1", {100 * r.ci_ppei1.lo, 100 * r.ci_ppei1.hi}},
               {"ppei3", {100 * r.ci_ppei3.lo, 100 * r.ci_ppei3.hi}},
               {"hdr1", {100 * r.ci_hdr1.lo, 100 * r.ci_hdr1.hi}},
               {"hdr3", {100 * r.ci_hdr3.lo, 100 * r.ci_hdr3.hi}}};
  nlohmann::json ci_cov = nlohmann::json::array();
  for (const auto& c : r.ci_coverage) ci_cov.push_back({100 * c.lo, 100 * c.hi});
  j["coverage_curve"] = {{"nominal", percentVec(r.coverage_levels)},
                         {"coverage", percentVec(r.coverage)},
                         {"ci95", ci_cov}};
  j["coverage_error"] = coverageError(r);
  j["median_mahalanobis"] = r.median_mahalanobis;
  j["nll"] = r.nll;
  j["nll_top"] = r.nll_top;
  j["calibration_error"] = 100 * r.calibration_error;
  j["calibration_curve"] = {{"nominal", percentVec(r.calibration_levels)},
                            {"coverage", percentVec(r.calibration_coverage)}};
  j["sharpness"] = r.sharpness;
  j["per_horizon"] = {{"ade", ph.ade},
                      {"ppei1", percentVec(ph.ppei1)},
                      {"ppei3", percentVec(ph.ppei3)},
                      {"hdr1", percentVec(ph.hdr1)},
                      {"hdr3", percentVec(ph.hdr3)},
                      {"median_mahalanobis", ph.median_mahalanobis},
                      {"mahalanobis_q25", ph.mahalanobis_q25},
                      {"mahalanobis_q75", ph.mahalanobis_q75},
                      {"nll", ph.nll},
                      {"sharpness", ph.sharpness}};
  if (!row.risk_calibration.empty()) j["risk_calibration"] = riskCalibrationJson(row);
  return j;
}

/// mahalanobis_<split>.svg, the paper's Fig. 5: per predictor, the median and quartiles of the
/// Mahalanobis distance over the horizon against those of a calibrated 2-D Gaussian (the chi
/// distribution with two degrees of freedom: quantile q at sqrt(-2 ln(1 - q))).
void writeMahalanobisPlot(const std::string& split, const std::vector<const Row*>& rows,
                          const std::string& dir) {
  std::vector<LinePanel> panels;
  for (const Row* r : rows) {
    const auto& ph = r->report.per_horizon;
    std::vector<double> x;
    for (int k = 0; k < r->report.horizon; ++k) x.push_back(0.4 * (k + 1));
    LinePanel p{r->predictor + (r->oracle ? "*" : ""),
                "prediction horizon (s)",
                "Mahalanobis distance",
                {},
                0,
                1,
                true};
    p.series.push_back({"median", x, ph.median_mahalanobis, false, true});
    p.series.push_back({"25 %", x, ph.mahalanobis_q25, false});
    p.series.push_back({"75 %", x, ph.mahalanobis_q75, false});
    for (double q : {0.25, 0.5, 0.75}) {
      const double ideal = std::sqrt(-2.0 * std::log(1.0 - q));
      p.series.push_back({q == 0.5  ? "ideal median"
                          : q < 0.5 ? "ideal 25 %"
                                    : "ideal 75 %",
                          x, std::vector<double>(x.size(), ideal), true});
    }
    panels.push_back(std::move(p));
  }
  const std::string path =
      (std::filesystem::path(dir) / ("mahalanobis_" + split + ".svg")).string();
  core::writeFileAtomic(path, renderSvg(panels, "Mahalanobis distance over the horizon: " + split));
  std::cerr << "wrote " << path << "\n";
}

/// coverage_<split>.svg: the HDR coverage curve (observed against nominal mass) of every row,
/// on a linear axis and on the tail's log axis of 1 - level.
void writeCoveragePlot(const std::string& split, const std::vector<const Row*>& rows,
                       const std::string& dir) {
  LinePanel lin{"HDR coverage", "nominal mass %", "observed %", {}, 0, 100, false};
  LinePanel tail{"tail: mass outside the HDR",
                 "nominal 1 - level",
                 "observed 1 - coverage",
                 {},
                 1e-3,
                 1.0,
                 false};
  tail.x_log = tail.y_log = true;
  for (const Row* r : rows) {
    const auto& rep = r->report;
    LineSeries a{r->predictor + (r->oracle ? "*" : ""), {}, {}, false, true};
    LineSeries b = a;
    for (std::size_t i = 0; i < rep.coverage.size(); ++i) {
      a.x.push_back(100 * rep.coverage_levels[i]);
      a.y.push_back(100 * rep.coverage[i]);
      b.x.push_back(1.0 - rep.coverage_levels[i]);
      b.y.push_back(std::max(1e-4, 1.0 - rep.coverage[i]));
    }
    lin.series.push_back(std::move(a));
    tail.series.push_back(std::move(b));
  }
  lin.series.push_back({"ideal", {0, 100}, {0, 100}, true, false});
  tail.series.push_back({"ideal", {1e-3, 1.0}, {1e-3, 1.0}, true, false});
  const std::string path = (std::filesystem::path(dir) / ("coverage_" + split + ".svg")).string();
  core::writeFileAtomic(path, renderSvg({lin, tail}, "HDR coverage curve: " + split));
  std::cerr << "wrote " << path << "\n";
}

void writePlots(const std::vector<Row>& rows, const std::string& dir) {
  std::map<std::string, std::vector<const Row*>> by_split;
  std::vector<std::string> order;
  for (const auto& r : rows) {
    if (r.agents != pred::AgentMotion::kAll) continue;
    if (!by_split.count(r.split)) order.push_back(r.split);
    by_split[r.split].push_back(&r);
  }
  for (const auto& split : order) {
    writeCoveragePlot(split, by_split[split], dir);
    LinePanel p1{
        "PPEI_1 (ideal 39.35 %)", "prediction horizon (s)", "% inside 1 sigma", {}, 0, 100, false};
    LinePanel p3{
        "PPEI_3 (ideal 98.89 %)", "prediction horizon (s)", "% inside 3 sigma", {}, 0, 100, false};
    LinePanel md{"Mahalanobis distance (median, ideal 1.177)",
                 "prediction horizon (s)",
                 "median distance",
                 {},
                 0,
                 1,
                 true};
    std::vector<double> x;
    for (const Row* r : by_split[split]) {
      x.clear();
      for (int k = 0; k < r->report.horizon; ++k) x.push_back(0.4 * (k + 1));
      const std::string label = r->predictor + (r->oracle ? "*" : "");
      auto pct = [](std::vector<double> v) {
        for (auto& e : v) e *= 100;
        return v;
      };
      p1.series.push_back({label, x, pct(r->report.per_horizon.ppei1), false});
      p3.series.push_back({label, x, pct(r->report.per_horizon.ppei3), false});
      md.series.push_back({label, x, r->report.per_horizon.median_mahalanobis, false});
    }
    p1.series.push_back({"ideal", x, std::vector<double>(x.size(), 100 * pred::kIdealPpei1), true});
    p3.series.push_back({"ideal", x, std::vector<double>(x.size(), 100 * pred::kIdealPpei3), true});
    md.series.push_back(
        {"ideal", x, std::vector<double>(x.size(), pred::kIdealMedianMahalanobis), true});
    const std::string path = (std::filesystem::path(dir) / ("ppei_" + split + ".svg")).string();
    core::writeFileAtomic(path, renderSvg({p1, p3, md}, "Calibration over the horizon: " + split));
    std::cerr << "wrote " << path << "\n";
    writeMahalanobisPlot(split, by_split[split], dir);
  }
}

/// Everything one predictor gives on one set of windows, from one pass (online predictors walk
/// the windows under the online protocol, visitPredictions).
struct Pass {
  std::vector<pred::SampleScores> scores;
  collision::RiskCalibrationTally tally;
  std::size_t components = 1;
};

Pass runPass(pred::Predictor& predictor, const std::string& name, const std::string& split,
             const std::vector<pred::Window>& windows, const EvaluateArgs& args,
             const pred::EvaluationOptions& eopts) {
  Pass pass;
  collision::ProbeRule rule;
  rule.radius_m = args.probe_radius;
  rule.probes_per_step = args.probes;
  std::ostringstream dump;
  pred::visitPredictions(
      predictor, windows,
      [&](const pred::Window& w, std::size_t idx, const core::PredictedTrajectory& p) {
        auto s = pred::scoreSample(p, w.future[idx].p_world);
        s.scene = w.scene;
        s.first_frame = w.first_frame;
        s.observed_speed_mps = pred::observedNetSpeed(w.observation.agents[idx]);
        pass.scores.push_back(std::move(s));
        for (const auto& step : p.steps) pass.components = std::max(pass.components, step.size());
        if (args.risk_calibration) addProbes(pass.tally, rule, w, idx, p);
        if (!args.dump_dir.empty()) {
          dump << pred::predictionJsonLine(p, {name, w.scene, w.first_frame, &w.future[idx]})
               << "\n";
        }
      },
      eopts);
  if (!args.dump_dir.empty()) {
    std::filesystem::create_directories(args.dump_dir);
    const std::string path =
        (std::filesystem::path(args.dump_dir) / (name + "_" + split + ".jsonl")).string();
    core::writeFileAtomic(path, dump.str());
    std::cerr << "wrote " << path << "\n";
  }
  return pass;
}

/// Appends the all / moving / standing rows of one pass.
void addRows(std::vector<Row>& rows, const std::string& name, const std::string& split,
             const pred::Predictor& predictor, const Pass& pass, const EvaluateArgs& args,
             const pred::MetricsOptions& mopts,
             std::map<std::pair<std::string, int>, std::vector<pred::MetricsReport>>* per) {
  for (const auto motion : kMotions) {
    const auto selected = pred::selectAgents(pass.scores, motion);
    if (selected.empty()) continue;
    Row row{name, split, pred::isOracle(predictor), pred::computeMetrics(selected, mopts)};
    row.agents = motion;
    row.components = pass.components;
    row.online = pred::isOnline(predictor);
    if (args.risk_calibration && motion == pred::AgentMotion::kAll) {
      row.risk_calibration = pass.tally.bins(args.bootstrap);
    }
    if (per) (*per)[{name, static_cast<int>(motion)}].push_back(row.report);
    rows.push_back(std::move(row));
  }
}

/// The windows a split is scored on: its test part, or a half of its val part (--part).
std::vector<pred::Window> windowsOf(const std::string& root, const std::string& split,
                                    const std::string& part) {
  if (part == "test") return pred::loadSplitWindows(root, split, "test");
  return pred::valHalfWindows(
      root, split, part == "selection" ? pred::ValHalf::kSelection : pred::ValHalf::kCalibration);
}

int runEvaluate(const EvaluateArgs& args) {
  auto& registry = pred::PredictorRegistry::instance();
  for (const auto& name : args.predictors) requireRegisteredPredictor(name);
  if (args.bootstrap < 10) throw UsageError("--bootstrap must be at least 10");
  const std::string root = dataRootFromFlag(args.data);
  const std::string models = pred::resolveModelsDir(args.models);
  std::vector<std::string> splits;
  if (args.split == "all") {
    splits = pred::splitNames();
  } else {
    splits = {args.split};
  }
  pred::MetricsOptions mopts;
  mopts.bootstrap_replicates = args.bootstrap;
  pred::EvaluationOptions eopts;
  eopts.progress = !args.no_progress;

  std::vector<Row> rows;
  std::map<std::pair<std::string, int>, std::vector<pred::MetricsReport>> per_predictor;
  std::map<std::string, collision::RiskCalibrationTally> pooled;
  std::map<std::string, std::size_t> components;
  std::map<std::string, std::unique_ptr<pred::Predictor>> first_split_predictors;
  for (std::size_t si = 0; si < splits.size(); ++si) {
    const auto& split = splits[si];
    const auto windows = windowsOf(root, split, args.part);
    if (windows.empty())
      throw Error("split " + split + ": the " + args.part + " part yields no window");
    pred::PredictorConfig config;
    config.models_dir = models;
    config.model_set = split;  // leave-one-scene-out: the models trained without this scene
    for (const auto& name : args.predictors) {
      auto predictor = registry.create(name, config);
      eopts.label = name + " on " + split;
      const Pass pass = runPass(*predictor, name, split, windows, args, eopts);
      addRows(rows, name, split, *predictor, pass, args, mopts, &per_predictor);
      if (args.risk_calibration) pooled[name].merge(pass.tally);
      components[name] = std::max(components[name], pass.components);
      if (si == 0) first_split_predictors[name] = std::move(predictor);
    }
  }
  if (args.split == "all") {
    for (const auto& name : args.predictors) {
      for (const auto motion : kMotions) {
        const auto it = per_predictor.find({name, static_cast<int>(motion)});
        if (it == per_predictor.end() || it->second.size() != splits.size()) continue;
        Row row{name, "average", registry.entry(name).oracle, pred::averageReports(it->second)};
        row.agents = motion;
        row.components = components[name];
        if (args.risk_calibration && motion == pred::AgentMotion::kAll) {
          row.risk_calibration = pooled[name].bins(args.bootstrap);
        }
        rows.push_back(std::move(row));
      }
    }
  }
  for (const auto& file : args.test_files) {
    const auto windows = pred::loadFileWindows(file);
    if (windows.empty()) {
      throw Error(file +
                  ": yields no evaluation window (need 20 consecutive frames with at least "
                  "two agents present throughout)");
    }
    const std::string base = std::filesystem::path(file).stem().string();
    for (const auto& name : args.predictors) {
      auto& predictor = *first_split_predictors.at(name);
      eopts.label = name + " on " + base;
      const Pass pass = runPass(predictor, name, base, windows, args, eopts);
      addRows(rows, name, base, predictor, pass, args, mopts, nullptr);
    }
  }
  std::cout << markdownTable(rows);
  if (args.risk_calibration) std::cout << riskCalibrationTable(rows, args.probe_radius);
  if (!args.json_out.empty()) {
    nlohmann::json j;
    j["rows"] = nlohmann::json::array();
    for (const auto& r : rows) j["rows"].push_back(rowJson(r));
    j["units"] = {{"ade", "m"},
                  {"fde", "m"},
                  {"ppei", "percent"},
                  {"hdr", "percent"},
                  {"coverage_curve", "percent"},
                  {"calibration_error", "percentage points"},
                  {"coverage_error", "percentage points"},
                  {"nll", "nats per 2-D point"},
                  {"sharpness", "m^2 (mean sqrt det of the mixture covariance)"}};
    j["data"] = root;
    j["part"] = args.part;
    j["models_split_for_test_files"] = splits.front();
    core::writeFileAtomic(args.json_out, j.dump(2) + "\n");
    std::cerr << "wrote " << args.json_out << "\n";
  }
  if (!args.plot_dir.empty()) writePlots(rows, args.plot_dir);
  if (!args.plot_dir.empty() && args.risk_calibration) writeReliabilityPlots(rows, args.plot_dir);
  return 0;
}

}  // namespace

void addEvaluateCommand(CLI::App& root, CommandList& commands) {
  auto args = std::make_shared<EvaluateArgs>();
  CLI::App* cmd = root.add_subcommand(
      "evaluate", "Score predictors on ETH/UCY (leave-one-scene-out) or on other files");
  cmd->add_option("--predictor", args->predictors, "predictor name (repeatable)")->required();
  std::vector<std::string> split_choices = covnav::prediction::splitNames();
  split_choices.push_back("all");
  cmd->add_option("--split", args->split, "eth|hotel|univ|zara1|zara2|all")
      ->required()
      ->check(CLI::IsMember(split_choices));
  cmd->add_option("--data", args->data,
                  "ETH/UCY root (default: $COVNAV_DATA or ../shared/data/eth_ucy of the repo)");
  cmd->add_option("--test-file", args->test_files,
                  "also evaluate on this file (repeatable), with the first split's models")
      ->check(CLI::ExistingFile);
  cmd->add_option("--json", args->json_out, "write the rows as JSON to this file");
  cmd->add_option("--plot", args->plot_dir,
                  "write per-horizon PPEI and Mahalanobis-distance plots (SVG) to this folder");
  cmd->add_option("--models", args->models, "folder of trained models (default: models/)");
  cmd->add_option("--dump", args->dump_dir,
                  "write every scored prediction with its truth as JSON Lines to "
                  "DIR/<predictor>_<split>.jsonl (schema: docs/predictors.md)");
  cmd->add_option("--bootstrap", args->bootstrap, "bootstrap replicates for the 95% intervals")
      ->check(CLI::Range(10, 100000));
  cmd->add_flag("--no-progress", args->no_progress, "no progress bar on stderr");
  cmd->add_option("--part", args->part,
                  "test (default), or the selection or calibration half of the split's val part "
                  "(docs/calibration.md)")
      ->check(CLI::IsMember({"test", "selection", "calibration"}));
  cmd->add_flag("--risk-calibration", args->risk_calibration,
                "also bin the exact collision probability of probe discs against the truth "
                "(JSON risk_calibration, a table, and reliability_<split>.svg with --plot)");
  cmd->add_option("--probe-radius", args->probe_radius, "probe disc radius R in m (default 0.6)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--probes", args->probes, "probe discs per prediction step (default 4)")
      ->check(CLI::Range(1, 1000));
  commands.push_back({cmd, [args] { return runEvaluate(*args); }});
}

}  // namespace covnav::apps
