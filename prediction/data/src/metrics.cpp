#include "covnav/prediction/metrics.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <utility>

#include "covnav/core/error.h"
#include "covnav/core/quantile.h"
#include "covnav/prediction/hdr.h"

namespace covnav::prediction {

constexpr auto kLinear = core::QuantileRule::kLinear;

std::string agentMotionName(AgentMotion motion) {
  switch (motion) {
    case AgentMotion::kAll:
      return "all";
    case AgentMotion::kMoving:
      return "moving";
    case AgentMotion::kStanding:
      return "standing";
  }
  return "all";
}

std::vector<SampleScores> selectAgents(const std::vector<SampleScores>& samples,
                                       AgentMotion motion) {
  if (motion == AgentMotion::kAll) return samples;
  std::vector<SampleScores> out;
  for (const auto& s : samples) {
    const bool standing = s.observed_speed_mps < kStandingSpeedMps;  // NaN: moving
    if (standing == (motion == AgentMotion::kStanding)) out.push_back(s);
  }
  return out;
}

SampleScores scoreSample(const core::PredictedTrajectory& pred,
                         const std::vector<Eigen::Vector2d>& truth, bool hdr_levels) {
  if (pred.steps.size() != truth.size()) {
    throw Error("scoreSample: agent " + std::to_string(pred.agent_id) + " has " +
                std::to_string(pred.steps.size()) + " predicted steps but " +
                std::to_string(truth.size()) + " true positions");
  }
  SampleScores s;
  s.agent_id = pred.agent_id;
  const std::size_t n = truth.size();
  s.displacement_m.resize(n);
  s.mahalanobis.resize(n);
  s.hdr_level.resize(n);
  s.nll.resize(n);
  s.nll_top.resize(n);
  s.sqrt_det_m2.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& mix = pred.steps[k];
    const auto& g = mix.top();
    s.mahalanobis[k] = std::sqrt(g.mahalanobisSq(truth[k]));
    s.nll_top[k] = -g.logPdf(truth[k]);
    s.hdr_level[k] =
        hdr_levels ? hdrLevel(mix, truth[k]) : std::numeric_limits<double>::quiet_NaN();
    if (mix.size() == 1) {
      s.displacement_m[k] = (truth[k] - g.mean()).norm();
      s.nll[k] = s.nll_top[k];
      s.sqrt_det_m2[k] = g.sqrtDet();
    } else {
      const Eigen::Vector2d m = mix.mean();
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (const auto& c : mix.components()) {
        const Eigen::Vector2d d = c.gaussian.mean() - m;
        cov += c.weight * (c.gaussian.cov() + d * d.transpose());
      }
      s.displacement_m[k] = (truth[k] - m).norm();
      s.nll[k] = -mix.logPdf(truth[k]);
      s.sqrt_det_m2[k] = std::sqrt(std::max(0.0, cov.determinant()));
      s.mixture = true;
    }
  }
  return s;
}

namespace {

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double stddev(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

Interval percentileInterval(std::vector<double> values) {
  return {core::quantile(values, 0.025, kLinear),
          core::quantile(std::move(values), 0.975, kLinear)};
}

void setIntervals(MetricsReport& r) {
  if (r.replicates.empty()) return;
  const std::size_t m = r.replicates.front().size();
  std::vector<std::vector<double>> cols(m);
  for (const auto& rep : r.replicates) {
    for (std::size_t i = 0; i < m && i < rep.size(); ++i) cols[i].push_back(rep[i]);
  }
  r.ci_ade = percentileInterval(cols[0]);
  r.ci_fde = percentileInterval(cols[1]);
  r.ci_ppei1 = percentileInterval(cols[2]);
  r.ci_ppei3 = percentileInterval(cols[3]);
  r.ci_hdr1 = percentileInterval(cols[4]);
  r.ci_hdr3 = percentileInterval(cols[5]);
  r.ci_coverage.clear();
  for (std::size_t i = MetricsReport::kBootstrapped; i < m; ++i) {
    r.ci_coverage.push_back(percentileInterval(cols[i]));
  }
}

/// The per-horizon figures over the samples (each step's mean over the samples).
MetricsReport::PerStep perHorizon(const std::vector<SampleScores>& samples, std::size_t h) {
  const std::size_t n = samples.size();
  MetricsReport::PerStep ph;
  for (std::size_t k = 0; k < h; ++k) {
    std::vector<double> disp(n), d(n), nll(n), sd(n);
    double in1 = 0, in3 = 0, hdr1 = 0, hdr3 = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto& s = samples[i];
      disp[i] = s.displacement_m[k];
      d[i] = s.mahalanobis[k];
      nll[i] = s.nll[k];
      sd[i] = s.sqrt_det_m2[k];
      in1 += d[i] < 1.0;
      in3 += d[i] < 3.0;
      hdr1 += s.hdr_level[k] < kIdealPpei1;
      hdr3 += s.hdr_level[k] < kIdealPpei3;
    }
    const double nn = static_cast<double>(n);
    ph.ade.push_back(mean(disp));
    ph.ppei1.push_back(in1 / nn);
    ph.ppei3.push_back(in3 / nn);
    ph.hdr1.push_back(hdr1 / nn);
    ph.hdr3.push_back(hdr3 / nn);
    ph.median_mahalanobis.push_back(core::quantile(d, 0.5, kLinear));
    ph.mahalanobis_q25.push_back(core::quantile(d, 0.25, kLinear));
    ph.mahalanobis_q75.push_back(core::quantile(d, 0.75, kLinear));
    ph.nll.push_back(mean(nll));
    ph.sharpness.push_back(mean(sd));
  }
  return ph;
}

/// The calibration curve: at each level, the share of all steps whose Mahalanobis distance is
/// within the Gaussian's level radius, and the mean absolute error over the levels.
void calibrationCurve(const std::vector<double>& all_d, const std::vector<double>& levels,
                      MetricsReport* r) {
  double cal_err = 0.0;
  for (double level : levels) {
    const double r2 = -2.0 * std::log1p(-level);
    std::size_t inside = 0;
    for (double x : all_d) inside += x * x <= r2;
    const double cov = static_cast<double>(inside) / static_cast<double>(all_d.size());
    r->calibration_levels.push_back(level);
    r->calibration_coverage.push_back(cov);
    cal_err += std::abs(cov - level);
  }
  r->calibration_error = levels.empty() ? 0.0 : cal_err / levels.size();
}

/// Cluster bootstrap over pedestrians: per (scene, agent id) the sums of the per-sample values
/// (`per`, `width` per sample) and the sample count; a replicate draws clusters with replacement
/// and divides the drawn sums by the drawn count (the mean over the samples of the drawn
/// pedestrians). Sets r's pedestrians and replicates.
void clusterBootstrap(const std::vector<SampleScores>& samples, const std::vector<double>& per,
                      std::size_t width, const MetricsOptions& options, MetricsReport* r) {
  const std::size_t n = samples.size();
  std::map<std::pair<std::string, int>, std::size_t> cluster_of;
  std::vector<double> cluster_sum;
  std::vector<double> cluster_n;
  for (std::size_t i = 0; i < n; ++i) {
    const auto key = std::make_pair(samples[i].scene, samples[i].agent_id);
    const auto [it, added] = cluster_of.emplace(key, cluster_n.size());
    if (added) {
      cluster_sum.resize(cluster_sum.size() + width, 0.0);
      cluster_n.push_back(0);
    }
    double* c = &cluster_sum[it->second * width];
    for (std::size_t m = 0; m < width; ++m) c[m] += per[i * width + m];
    cluster_n[it->second] += 1;
  }
  const std::size_t clusters = cluster_n.size();
  r->pedestrians = clusters;
  std::mt19937_64 rng(options.bootstrap_seed);
  std::uniform_int_distribution<std::size_t> pick(0, clusters - 1);
  r->replicates.reserve(options.bootstrap_replicates);
  for (int b = 0; b < options.bootstrap_replicates; ++b) {
    std::vector<double> acc(width, 0.0);
    double count = 0;
    for (std::size_t j = 0; j < clusters; ++j) {
      const std::size_t c = pick(rng);
      for (std::size_t m = 0; m < width; ++m) acc[m] += cluster_sum[c * width + m];
      count += cluster_n[c];
    }
    for (auto& a : acc) a /= count;
    r->replicates.push_back(std::move(acc));
  }
}

}  // namespace

MetricsReport computeMetrics(const std::vector<SampleScores>& samples,
                             const MetricsOptions& options) {
  if (samples.empty()) throw Error("computeMetrics: no samples to score");
  const std::size_t h = samples.front().displacement_m.size();
  if (h == 0) throw Error("computeMetrics: samples have no steps");
  for (const auto& s : samples) {
    if (s.displacement_m.size() != h || s.hdr_level.size() != h) {
      throw Error("computeMetrics: samples differ in horizon");
    }
  }
  const std::size_t n = samples.size();
  const std::size_t levels = options.coverage_levels.size();
  MetricsReport r;
  r.samples = n;
  r.horizon = static_cast<int>(h);
  std::vector<double> all_d, all_nll, all_nll_top, all_sd;
  all_d.reserve(n * h);
  // Per sample, the figures the bootstrap resamples: ade, fde, ppei1, ppei3, hdr1, hdr3 and the
  // coverage at each level (each the mean over the sample's steps).
  const std::size_t width = MetricsReport::kBootstrapped + levels;
  std::vector<double> per(n * width, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = samples[i];
    r.mixture = r.mixture || s.mixture;
    double* row = &per[i * width];
    const double inv_h = 1.0 / static_cast<double>(h);
    row[0] = mean(s.displacement_m);
    row[1] = s.displacement_m.back();
    for (std::size_t k = 0; k < h; ++k) {
      row[2] += (s.mahalanobis[k] < 1.0) * inv_h;
      row[3] += (s.mahalanobis[k] < 3.0) * inv_h;
      row[4] += (s.hdr_level[k] < kIdealPpei1) * inv_h;
      row[5] += (s.hdr_level[k] < kIdealPpei3) * inv_h;
      for (std::size_t l = 0; l < levels; ++l) {
        row[MetricsReport::kBootstrapped + l] +=
            (s.hdr_level[k] < options.coverage_levels[l]) * inv_h;
      }
      all_d.push_back(s.mahalanobis[k]);
      all_nll.push_back(s.nll[k]);
      all_nll_top.push_back(s.nll_top[k]);
      all_sd.push_back(s.sqrt_det_m2[k]);
    }
  }
  r.per_horizon = perHorizon(samples, h);
  const auto& ph = r.per_horizon;
  std::vector<double> col(n);
  auto column_mean = [&](std::size_t c) {
    for (std::size_t i = 0; i < n; ++i) col[i] = per[i * width + c];
    return mean(col);
  };
  r.ade = column_mean(0);
  r.fde = column_mean(1);
  r.ppei1 = mean(ph.ppei1);
  r.ppei1_std = stddev(ph.ppei1);
  r.ppei3 = mean(ph.ppei3);
  r.ppei3_std = stddev(ph.ppei3);
  r.hdr1 = mean(ph.hdr1);
  r.hdr1_std = stddev(ph.hdr1);
  r.hdr3 = mean(ph.hdr3);
  r.hdr3_std = stddev(ph.hdr3);
  r.median_mahalanobis = core::quantile(all_d, 0.5, kLinear);
  r.nll = mean(all_nll);
  r.nll_top = mean(all_nll_top);
  r.sharpness = mean(all_sd);
  calibrationCurve(all_d, options.calibration_levels, &r);
  r.coverage_levels = options.coverage_levels;
  for (std::size_t l = 0; l < levels; ++l) {
    r.coverage.push_back(column_mean(MetricsReport::kBootstrapped + l));
  }

  clusterBootstrap(samples, per, width, options, &r);
  setIntervals(r);
  return r;
}

namespace {

/// The mean over the reports of one scalar field.
template <typename Getter>
double meanOver(const std::vector<MetricsReport>& reports, Getter getter) {
  const double m = static_cast<double>(reports.size());
  double s = 0.0;
  for (const auto& r : reports) s += getter(r);
  return s / m;
}

/// The element-wise mean over the reports of one curve (as long as the first report's).
template <typename Getter>
std::vector<double> meanCurveOver(const std::vector<MetricsReport>& reports, Getter getter) {
  const double m = static_cast<double>(reports.size());
  std::vector<double> out(getter(reports.front()).size(), 0.0);
  for (const auto& r : reports) {
    const auto& v = getter(r);
    for (std::size_t i = 0; i < out.size() && i < v.size(); ++i) out[i] += v[i] / m;
  }
  return out;
}

/// Sums the counts and averages the scalar metrics of the reports into a.
void averageScalars(const std::vector<MetricsReport>& reports, MetricsReport& a) {
  for (const auto& r : reports) {
    a.samples += r.samples;
    a.pedestrians += r.pedestrians;
    a.mixture = a.mixture || r.mixture;
  }
  a.ade = meanOver(reports, [](const MetricsReport& r) { return r.ade; });
  a.fde = meanOver(reports, [](const MetricsReport& r) { return r.fde; });
  a.ppei1 = meanOver(reports, [](const MetricsReport& r) { return r.ppei1; });
  a.ppei3 = meanOver(reports, [](const MetricsReport& r) { return r.ppei3; });
  a.hdr1 = meanOver(reports, [](const MetricsReport& r) { return r.hdr1; });
  a.hdr3 = meanOver(reports, [](const MetricsReport& r) { return r.hdr3; });
  a.median_mahalanobis =
      meanOver(reports, [](const MetricsReport& r) { return r.median_mahalanobis; });
  a.nll = meanOver(reports, [](const MetricsReport& r) { return r.nll; });
  a.nll_top = meanOver(reports, [](const MetricsReport& r) { return r.nll_top; });
  a.calibration_error =
      meanOver(reports, [](const MetricsReport& r) { return r.calibration_error; });
  a.sharpness = meanOver(reports, [](const MetricsReport& r) { return r.sharpness; });
}

/// The element-wise mean over the reports of their per-step curves.
MetricsReport::PerStep averagePerHorizon(const std::vector<MetricsReport>& reports) {
  MetricsReport::PerStep ph;
  auto curve = [&](auto getter) { return meanCurveOver(reports, getter); };
  ph.ade = curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.ade; });
  ph.ppei1 = curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.ppei1; });
  ph.ppei3 = curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.ppei3; });
  ph.hdr1 = curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.hdr1; });
  ph.hdr3 = curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.hdr3; });
  ph.median_mahalanobis =
      curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.median_mahalanobis; });
  ph.mahalanobis_q25 =
      curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.mahalanobis_q25; });
  ph.mahalanobis_q75 =
      curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.mahalanobis_q75; });
  ph.nll = curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.nll; });
  ph.sharpness =
      curve([](const MetricsReport& r) -> const auto& { return r.per_horizon.sharpness; });
  return ph;
}

/// The spread over steps of an averaged per-step curve (population standard deviation).
double curveSpread(const std::vector<double>& v) {
  double mu = 0.0;
  for (double x : v) mu += x;
  mu /= static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - mu) * (x - mu);
  return std::sqrt(s / static_cast<double>(v.size()));
}

/// The element-wise mean of the reports' bootstrap replicates, as many as the fewest report has.
std::vector<std::vector<double>> averageReplicates(const std::vector<MetricsReport>& reports) {
  const double m = static_cast<double>(reports.size());
  std::vector<std::vector<double>> out;
  std::size_t b = reports.front().replicates.size();
  for (const auto& r : reports) b = std::min(b, r.replicates.size());
  for (std::size_t i = 0; i < b; ++i) {
    std::vector<double> acc(reports.front().replicates[i].size(), 0.0);
    for (const auto& r : reports) {
      for (std::size_t j = 0; j < acc.size() && j < r.replicates[i].size(); ++j) {
        acc[j] += r.replicates[i][j] / m;
      }
    }
    out.push_back(std::move(acc));
  }
  return out;
}

}  // namespace

MetricsReport averageReports(const std::vector<MetricsReport>& reports) {
  if (reports.empty()) throw Error("averageReports: nothing to average");
  MetricsReport a;
  a.horizon = reports.front().horizon;
  for (const auto& r : reports) {
    if (r.horizon != a.horizon) throw Error("averageReports: reports differ in horizon");
  }
  averageScalars(reports, a);
  auto& ph = a.per_horizon;
  ph = averagePerHorizon(reports);
  a.calibration_levels = reports.front().calibration_levels;
  a.calibration_coverage = meanCurveOver(
      reports, [](const MetricsReport& r) -> const auto& { return r.calibration_coverage; });
  a.coverage_levels = reports.front().coverage_levels;
  for (const auto& r : reports) {
    if (r.coverage_levels != a.coverage_levels) {
      throw Error("averageReports: reports differ in coverage levels");
    }
  }
  a.coverage = meanCurveOver(
      reports, [](const MetricsReport& r) -> const auto& { return r.coverage; });
  a.ppei1_std = curveSpread(ph.ppei1);
  a.ppei3_std = curveSpread(ph.ppei3);
  a.hdr1_std = curveSpread(ph.hdr1);
  a.hdr3_std = curveSpread(ph.hdr3);
  a.replicates = averageReplicates(reports);
  setIntervals(a);
  return a;
}

}  // namespace covnav::prediction
