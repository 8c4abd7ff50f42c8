// The writers of a predictor evaluation (`covnav evaluate`): the markdown tables, the JSON
// document and the SVG plots; the time axis of the plots is the rows' own step.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "covnav/core/atomic_file.h"
#include "covnav/scenarios/predictor_evaluation.h"
#include "svg_plot.h"

namespace covnav::scenarios {

namespace pred = covnav::prediction;
using detail::LinePanel;
using detail::LineSeries;
using detail::renderSvg;
using Row = PredictorEvaluationRow;
using Written = std::function<void(const std::string& path)>;

namespace {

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

nlohmann::json riskCalibrationJson(const std::vector<collision::RiskCalibrationBin>& bins) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& b : bins) {  // NaN (empty bin) is written as null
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
        "observed/predicted = 1; the interval resamples pedestrians; steps: all, or one horizon "
        "group):\n\n"
     << "| predictor | split | steps | P bin | probes (pedestrians) | predicted | expected hits | "
        "hits | observed/predicted [95% CI] |\n|---|---|---|---|---:|---:|---:|---:|---|\n";
  const auto table = [&](const Row& row, const std::string& steps,
                         const std::vector<collision::RiskCalibrationBin>& bins) {
    for (const auto& b : bins) {
      if (b.probes == 0) continue;
      os << "| " << row.predictor << " | " << (row.split == "average" ? "pooled" : row.split)
         << " | " << steps << " | [" << b.p_lo << ", " << b.p_hi << ") | " << b.probes << " ("
         << b.pedestrians << ") | " << fmt("%.4g", b.predicted) << " | "
         << fmt("%.1f", b.expected_hits) << " | " << b.hits << " | " << fmt("%.3g", b.ratio) << " ["
         << fmt("%.3g", b.ci95_ratio_cluster.lo) << ", " << fmt("%.3g", b.ci95_ratio_cluster.hi)
         << "] |\n";
    }
  };
  for (const auto& row : rows) {
    if (row.agents != pred::AgentMotion::kAll) continue;
    table(row, "all", row.risk_calibration);
    const auto& groups = horizonGroups();
    for (std::size_t g = 0; g < row.risk_calibration_by_horizon.size() && g < groups.size(); ++g) {
      table(row, std::to_string(groups[g].first_step) + "-" + std::to_string(groups[g].last_step),
            row.risk_calibration_by_horizon[g]);
    }
  }
  return os.str();
}

/// reliability_<split>.svg: observed vs predicted probability on log axes, one line per
/// predictor, the diagonal for reference.
void writeReliabilityPlots(const std::vector<Row>& rows, const std::string& dir,
                           const Written& on_written) {
  std::map<std::string, std::vector<const Row*>> by_split;
  for (const auto& r : rows) {
    if (r.agents == pred::AgentMotion::kAll && !r.risk_calibration.empty()) {
      by_split[r.split == "average" ? "pooled" : r.split].push_back(&r);
    }
  }
  const auto& groups = horizonGroups();
  for (const auto& [split, split_rows] : by_split) {
    // All steps (group -1), then each horizon group: reliability_<split>[_<group>].svg.
    for (int g = -1; g < static_cast<int>(groups.size()); ++g) {
      LinePanel panel;
      panel.title = "Reliability of the exact collision probability";
      panel.x_label = "predicted P";
      panel.y_label = "observed frequency";
      panel.y_min = 1e-4;
      panel.x_log = panel.y_log = true;
      for (const Row* r : split_rows) {
        if (g >= static_cast<int>(r->risk_calibration_by_horizon.size())) continue;
        LineSeries s{r->predictor + (r->oracle ? "*" : ""), {}, {}, false, true};
        for (const auto& b : g < 0 ? r->risk_calibration : r->risk_calibration_by_horizon[g]) {
          if (b.probes == 0) continue;
          s.x.push_back(b.predicted);
          s.y.push_back(b.observed);
        }
        panel.series.push_back(std::move(s));
      }
      panel.series.push_back({"ideal", {1e-4, 1.0}, {1e-4, 1.0}, true, false});
      const std::string suffix = g < 0 ? "" : "_" + groups[g].name;
      const std::string path =
          (std::filesystem::path(dir) / ("reliability_" + split + suffix + ".svg")).string();
      core::writeFileAtomic(path, renderSvg({panel}, "Risk calibration: " + split + suffix));
      if (on_written) on_written(path);
    }
  }
}

/// The row's identity and its scores over the whole horizon: the figures, their intervals and
/// the coverage and calibration curves (percentages in percent).
nlohmann::json rowScoresJson(const Row& row) {
  const auto& r = row.report;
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
  return j;
}

/// The figures of each step of the horizon.
nlohmann::json perHorizonJson(const pred::MetricsReport::PerStep& ph) {
  return {{"ade", ph.ade},
          {"ppei1", percentVec(ph.ppei1)},
          {"ppei3", percentVec(ph.ppei3)},
          {"hdr1", percentVec(ph.hdr1)},
          {"hdr3", percentVec(ph.hdr3)},
          {"median_mahalanobis", ph.median_mahalanobis},
          {"mahalanobis_q25", ph.mahalanobis_q25},
          {"mahalanobis_q75", ph.mahalanobis_q75},
          {"nll", ph.nll},
          {"sharpness", ph.sharpness}};
}

/// The horizon groups: HDR and NLL as the mean of their steps' figures, and the risk
/// calibration of their probes.
nlohmann::json byHorizonJson(const Row& row) {
  const auto& ph = row.report.per_horizon;
  const auto& groups = horizonGroups();
  nlohmann::json by_horizon = nlohmann::json::object();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const auto& hg = groups[g];
    const int last = std::min({hg.last_step, static_cast<int>(ph.hdr1.size()),
                               static_cast<int>(ph.hdr3.size()), static_cast<int>(ph.nll.size())});
    if (hg.first_step > last) continue;
    double hdr1 = 0.0, hdr3 = 0.0, nll = 0.0;
    for (int k = hg.first_step; k <= last; ++k) {
      hdr1 += ph.hdr1.at(k - 1);
      hdr3 += ph.hdr3.at(k - 1);
      nll += ph.nll.at(k - 1);
    }
    const double n = last - hg.first_step + 1;
    nlohmann::json e = {{"steps", {hg.first_step, last}},
                        {"hdr1", 100 * hdr1 / n},
                        {"hdr3", 100 * hdr3 / n},
                        {"nll", nll / n}};
    if (g < row.risk_calibration_by_horizon.size()) {
      e["risk_calibration"] = riskCalibrationJson(row.risk_calibration_by_horizon[g]);
    }
    by_horizon[hg.name] = std::move(e);
  }
  return by_horizon;
}

/// A nested row's folds; an online row's with the prior strength and forgetting it chose.
nlohmann::json nestedFoldsJson(const std::vector<NestedFoldScore>& folds) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& f : folds) {
    nlohmann::json e{{"held_out", f.held_out}, {"windows", f.windows}};
    if (!std::isnan(f.prior_strength)) e["prior_strength"] = f.prior_strength;
    if (!std::isnan(f.forgetting)) e["forgetting"] = f.forgetting;
    out.push_back(std::move(e));
  }
  return out;
}

nlohmann::json rowJson(const Row& row) {
  nlohmann::json j = rowScoresJson(row);
  j["per_horizon"] = perHorizonJson(row.report.per_horizon);
  j["by_horizon"] = byHorizonJson(row);
  if (!row.risk_calibration.empty())
    j["risk_calibration"] = riskCalibrationJson(row.risk_calibration);
  if (!row.nested_folds.empty()) j["nested_folds"] = nestedFoldsJson(row.nested_folds);
  return j;
}

/// mahalanobis_<split>.svg, the paper's Fig. 5: per predictor, the median and quartiles of the
/// Mahalanobis distance over the horizon against those of a calibrated 2-D Gaussian (the chi
/// distribution with two degrees of freedom: quantile q at sqrt(-2 ln(1 - q))).
void writeMahalanobisPlot(const std::string& split, const std::vector<const Row*>& rows,
                          const std::string& dir, const Written& on_written) {
  std::vector<LinePanel> panels;
  for (const Row* r : rows) {
    const auto& ph = r->report.per_horizon;
    std::vector<double> x;
    for (int k = 0; k < r->report.horizon; ++k) x.push_back(r->dt_s * static_cast<double>(k + 1));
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
  if (on_written) on_written(path);
}

/// coverage_<split>.svg: the HDR coverage curve (observed against nominal mass) of every row,
/// on a linear axis and on the tail's log axis of 1 - level.
void writeCoveragePlot(const std::string& split, const std::vector<const Row*>& rows,
                       const std::string& dir, const Written& on_written) {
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
  if (on_written) on_written(path);
}

void writePlots(const std::vector<Row>& rows, const std::string& dir, const Written& on_written) {
  std::map<std::string, std::vector<const Row*>> by_split;
  std::vector<std::string> order;
  for (const auto& r : rows) {
    if (r.agents != pred::AgentMotion::kAll) continue;
    if (!by_split.count(r.split)) order.push_back(r.split);
    by_split[r.split].push_back(&r);
  }
  for (const auto& split : order) {
    writeCoveragePlot(split, by_split[split], dir, on_written);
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
      for (int k = 0; k < r->report.horizon; ++k) x.push_back(r->dt_s * static_cast<double>(k + 1));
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
    if (on_written) on_written(path);
    writeMahalanobisPlot(split, by_split[split], dir, on_written);
  }
}

}  // namespace

std::string evaluationTables(const PredictorEvaluation& evaluation) {
  std::string out = markdownTable(evaluation.rows);
  if (evaluation.risk_calibration) {
    out += riskCalibrationTable(evaluation.rows, evaluation.probe_radius_m);
  }
  return out;
}

std::string evaluationJson(const PredictorEvaluation& evaluation) {
  nlohmann::json j;
  j["rows"] = nlohmann::json::array();
  for (const auto& r : evaluation.rows) j["rows"].push_back(rowJson(r));
  j["units"] = {{"ade", "m"},
                {"fde", "m"},
                {"ppei", "percent"},
                {"hdr", "percent"},
                {"coverage_curve", "percent"},
                {"calibration_error", "percentage points"},
                {"coverage_error", "percentage points"},
                {"nll", "nats per 2-D point"},
                {"sharpness", "m^2 (mean sqrt det of the mixture covariance)"}};
  j["data"] = evaluation.data_root;
  j["part"] = evaluation.part;
  j["models_split_for_test_files"] = evaluation.models_split_for_test_files;
  return j.dump(2) + "\n";
}

void writeEvaluationPlots(const PredictorEvaluation& evaluation, const std::string& dir,
                          const Written& on_written) {
  writePlots(evaluation.rows, dir, on_written);
  if (evaluation.risk_calibration) writeReliabilityPlots(evaluation.rows, dir, on_written);
}

}  // namespace covnav::scenarios
