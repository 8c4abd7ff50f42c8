#include "covnav/collision/risk_calibration.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "covnav/collision/disc_probability.h"
#include "covnav/core/error.h"
#include "numerics.h"

namespace covnav::collision {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

/// Fills the derived fields of a bin from probes, hits and the sum of predicted P.
void finish(RiskCalibrationBin& bin, double predicted_sum) {
  if (bin.probes == 0) {
    bin.predicted = bin.observed = bin.ratio = kNan;
    bin.ci95_observed = {0.0, 1.0};
    bin.ci95_ratio = {kNan, kNan};
    return;
  }
  const double n = static_cast<double>(bin.probes);
  bin.expected_hits = predicted_sum;
  bin.predicted = predicted_sum / n;
  bin.observed = static_cast<double>(bin.hits) / n;
  bin.ci95_observed = wilsonInterval(bin.hits, bin.probes);
  if (bin.predicted > 0.0) {
    bin.ratio = bin.observed / bin.predicted;
    bin.ci95_ratio = {bin.ci95_observed.lo / bin.predicted, bin.ci95_observed.hi / bin.predicted};
  } else {
    bin.ratio = kNan;
    bin.ci95_ratio = {kNan, kNan};
  }
}

std::size_t binOf(const std::vector<double>& edges, double p) {
  const auto it = std::upper_bound(edges.begin(), edges.end(), p);
  const auto k = static_cast<std::size_t>(std::distance(edges.begin(), it));
  return std::clamp<std::size_t>(k, 1, edges.size() - 1) - 1;
}

}  // namespace

std::string RiskCalibrationOptions::validate() const {
  std::ostringstream os;
  if (!(probe_radius_m > 0.0) || !std::isfinite(probe_radius_m)) {
    os << "probe_radius_m must be finite and > 0, got " << probe_radius_m;
  } else if (probes_per_step < 1) {
    os << "probes_per_step must be at least 1, got " << probes_per_step;
  } else if (!(max_offset_sigma >= 0.0) || !std::isfinite(max_offset_sigma)) {
    os << "max_offset_sigma must be finite and >= 0, got " << max_offset_sigma;
  } else if (bin_edges.size() < 2 || bin_edges.front() != 0.0 || bin_edges.back() != 1.0) {
    os << "bin_edges must run from 0 to 1 with at least two edges";
  } else {
    for (std::size_t i = 1; i < bin_edges.size(); ++i) {
      if (!(bin_edges[i] > bin_edges[i - 1])) {
        os << "bin_edges must increase strictly (edge " << i << ")";
        break;
      }
    }
  }
  return os.str();
}

Interval wilsonInterval(std::size_t hits, std::size_t n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959963984540054, z2 = z * z;
  const double nn = static_cast<double>(n), p = static_cast<double>(hits) / nn;
  const double denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  return {hits == 0 ? 0.0 : std::max(0.0, centre - half),
          hits == n ? 1.0 : std::min(1.0, centre + half)};
}

std::vector<RiskCalibrationBin> computeRiskCalibration(
    const std::vector<CalibrationSample>& samples, const RiskCalibrationOptions& options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw Error("computeRiskCalibration: " + problem);
  const auto& edges = options.bin_edges;
  std::vector<RiskCalibrationBin> bins(edges.size() - 1);
  std::vector<double> predicted_sum(bins.size(), 0.0);
  for (std::size_t b = 0; b < bins.size(); ++b)
    bins[b].p_lo = edges[b], bins[b].p_hi = edges[b + 1];
  detail::Rng rng(options.seed);
  const double r = options.probe_radius_m;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    const auto& sample = samples[s];
    const std::size_t steps = std::min(sample.prediction.horizon(), sample.truth.size());
    for (std::size_t k = 0; k < steps; ++k) {
      const Eigen::Vector2d& truth = sample.truth[k];
      if (!truth.allFinite()) {
        throw Error("computeRiskCalibration: sample " + std::to_string(s) + " step " +
                    std::to_string(k) + " has a non-finite true position");
      }
      const auto& mix = sample.prediction.steps[k];
      // Moment-matched mean and covariance of the step's mixture.
      const Eigen::Vector2d mean = mix.mean();
      Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
      for (const auto& c : mix.components()) {
        const Eigen::Vector2d d = c.gaussian.mean() - mean;
        cov += c.weight * (c.gaussian.cov() + d * d.transpose());
      }
      const Eigen::Matrix2d chol = cov.llt().matrixL();
      for (int j = 0; j < options.probes_per_step; ++j) {
        const double rho = options.max_offset_sigma * rng.uniform();
        const double angle = 2.0 * 3.14159265358979323846 * rng.uniform();
        const Eigen::Vector2d centre =
            mean + chol * Eigen::Vector2d(rho * std::cos(angle), rho * std::sin(angle));
        const double p = discProbability(mix, centre, r);
        const std::size_t b = binOf(edges, p);
        bins[b].probes += 1;
        if ((truth - centre).squaredNorm() <= r * r) bins[b].hits += 1;
        predicted_sum[b] += p;
      }
    }
  }
  for (std::size_t b = 0; b < bins.size(); ++b) finish(bins[b], predicted_sum[b]);
  return bins;
}

std::vector<RiskCalibrationBin> mergeRiskCalibration(
    const std::vector<std::vector<RiskCalibrationBin>>& parts) {
  std::vector<RiskCalibrationBin> out;
  std::vector<double> predicted_sum;
  for (const auto& part : parts) {
    if (out.empty()) {
      out = part;
      for (auto& b : out) b.probes = 0, b.hits = 0;
      predicted_sum.assign(out.size(), 0.0);
    }
    if (part.size() != out.size()) throw Error("mergeRiskCalibration: bins differ in number");
    for (std::size_t b = 0; b < part.size(); ++b) {
      if (part[b].p_lo != out[b].p_lo || part[b].p_hi != out[b].p_hi) {
        throw Error("mergeRiskCalibration: bin edges differ");
      }
      out[b].probes += part[b].probes;
      out[b].hits += part[b].hits;
      if (part[b].probes > 0)
        predicted_sum[b] += part[b].predicted * static_cast<double>(part[b].probes);
    }
  }
  for (std::size_t b = 0; b < out.size(); ++b) finish(out[b], predicted_sum[b]);
  return out;
}

std::string ProbeRule::validate() const {
  std::ostringstream os;
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    os << "radius_m must be finite and > 0, got " << radius_m;
  } else if (probes_per_step < 1) {
    os << "probes_per_step must be at least 1, got " << probes_per_step;
  } else if (!(reach_base_m >= 0.0 && reach_per_s >= 0.0) || !std::isfinite(reach_base_m) ||
             !std::isfinite(reach_per_s)) {
    os << "reach_base_m and reach_per_s must be finite and >= 0";
  }
  return os.str();
}

std::vector<Eigen::Vector2d> probeCentres(const Eigen::Vector2d& anchor, double lead_s,
                                          std::uint64_t key, int step, const ProbeRule& rule) {
  if (auto p = rule.validate(); !p.empty()) throw Error("probeCentres: " + p);
  // splitmix64 of (seed, key, step): independent streams per target and step.
  auto mix = [](std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  };
  detail::Rng rng(mix(mix(mix(rule.seed) ^ key) ^ static_cast<std::uint64_t>(step)));
  const double reach = rule.reach_base_m + rule.reach_per_s * std::max(0.0, lead_s);
  std::vector<Eigen::Vector2d> out;
  out.reserve(rule.probes_per_step);
  for (int j = 0; j < rule.probes_per_step; ++j) {
    const double rho = reach * rng.uniform();
    const double a = 2.0 * 3.14159265358979323846 * rng.uniform();
    out.push_back(anchor + rho * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return out;
}

RiskCalibrationTally::RiskCalibrationTally(std::vector<double> bin_edges)
    : edges_(std::move(bin_edges)) {
  RiskCalibrationOptions check;
  check.bin_edges = edges_;
  if (auto p = check.validate(); !p.empty()) throw Error("RiskCalibrationTally: " + p);
}

double RiskCalibrationTally::add(const core::GaussianMixture2& mixture,
                                 const Eigen::Vector2d& truth, const Eigen::Vector2d& centre,
                                 double radius_m, std::uint64_t cluster) {
  if (!truth.allFinite() || !centre.allFinite()) {
    throw Error("RiskCalibrationTally: non-finite truth or probe centre");
  }
  const double p = discProbability(mixture, centre, radius_m);
  addProbability(p, (truth - centre).squaredNorm() <= radius_m * radius_m, cluster);
  return p;
}

void RiskCalibrationTally::addProbability(double p, bool hit, std::uint64_t cluster) {
  if (std::isnan(p)) throw Error("RiskCalibrationTally: the probability is NaN");
  auto& cells = cells_[cluster];
  if (cells.empty()) cells.resize(edges_.size() - 1);
  Cell& c = cells[binOf(edges_, p)];
  c.probes += 1;
  c.hits += hit;
  c.predicted += p;
}

void RiskCalibrationTally::merge(const RiskCalibrationTally& other) {
  if (other.edges_ != edges_) throw Error("RiskCalibrationTally::merge: bin edges differ");
  for (const auto& [key, cells] : other.cells_) {
    auto& mine = cells_[key];
    if (mine.empty()) mine.resize(edges_.size() - 1);
    for (std::size_t b = 0; b < cells.size(); ++b) {
      mine[b].probes += cells[b].probes;
      mine[b].hits += cells[b].hits;
      mine[b].predicted += cells[b].predicted;
    }
  }
}

std::vector<RiskCalibrationBin> RiskCalibrationTally::bins(int replicates,
                                                           std::uint64_t seed) const {
  const std::size_t nb = edges_.size() - 1;
  std::vector<RiskCalibrationBin> out(nb);
  std::vector<double> predicted(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) out[b].p_lo = edges_[b], out[b].p_hi = edges_[b + 1];
  std::vector<const std::vector<Cell>*> clusters;
  for (const auto& [key, cells] : cells_) {
    clusters.push_back(&cells);
    for (std::size_t b = 0; b < nb; ++b) {
      out[b].probes += cells[b].probes;
      out[b].hits += cells[b].hits;
      predicted[b] += cells[b].predicted;
      out[b].pedestrians += cells[b].probes > 0;
    }
  }
  for (std::size_t b = 0; b < nb; ++b) finish(out[b], predicted[b]);
  if (replicates <= 0 || clusters.empty()) return out;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, clusters.size() - 1);
  std::vector<std::vector<double>> ratios(nb);
  std::vector<double> hits(nb), pred(nb);
  for (int r = 0; r < replicates; ++r) {
    std::fill(hits.begin(), hits.end(), 0.0);
    std::fill(pred.begin(), pred.end(), 0.0);
    for (std::size_t j = 0; j < clusters.size(); ++j) {
      const auto& cells = *clusters[pick(rng)];
      for (std::size_t b = 0; b < nb; ++b) {
        hits[b] += static_cast<double>(cells[b].hits);
        pred[b] += cells[b].predicted;
      }
    }
    for (std::size_t b = 0; b < nb; ++b) {
      if (pred[b] > 0.0) ratios[b].push_back(hits[b] / pred[b]);
    }
  }
  for (std::size_t b = 0; b < nb; ++b) {
    auto& v = ratios[b];
    if (out[b].probes == 0 || v.empty()) continue;
    std::sort(v.begin(), v.end());
    auto at = [&](double q) {
      const double pos = q * static_cast<double>(v.size() - 1);
      const auto lo = static_cast<std::size_t>(std::floor(pos));
      const auto hi = std::min(lo + 1, v.size() - 1);
      return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
    };
    out[b].ci95_ratio_cluster = {at(0.025), at(0.975)};
  }
  return out;
}

}  // namespace covnav::collision
