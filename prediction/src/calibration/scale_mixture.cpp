#include "covnav/prediction/scale_mixture.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::prediction {

double ScaleMixtureLaw::cdf(double d2) const {
  double c = 0.0;
  for (std::size_t j = 0; j < scales.size(); ++j)
    c += weights[j] * -std::expm1(-0.5 * d2 / scales[j]);
  return c;
}

double ScaleMixtureLaw::quantileD2(double level) const {
  if (!(level > 0.0 && level < 1.0)) throw Error("ScaleMixtureLaw: level must lie in (0, 1)");
  double lo = 0.0, hi = 1.0;
  while (cdf(hi) < level && hi < 1e300) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
    const double m = 0.5 * (lo + hi);
    (cdf(m) < level ? lo : hi) = m;
  }
  return 0.5 * (lo + hi);
}

std::string ScaleMixtureLaw::validate() const {
  std::ostringstream os;
  if (scales.empty() || scales.size() != weights.size()) {
    os << "needs as many weights as scales (got " << scales.size() << " scales, " << weights.size()
       << " weights)";
    return os.str();
  }
  double sum = 0.0;
  for (std::size_t j = 0; j < scales.size(); ++j) {
    if (!(scales[j] > 0.0) || !std::isfinite(scales[j])) os << "scale " << j << " not > 0; ";
    if (!(weights[j] >= 0.0) || !std::isfinite(weights[j])) os << "weight " << j << " < 0; ";
    sum += weights[j];
  }
  if (std::abs(sum - 1.0) > 1e-6) os << "weights sum to " << sum << ", not 1";
  return os.str();
}

Eigen::Matrix2d floorCovariance(const Eigen::Matrix2d& cov, double floor_m) {
  if (!(floor_m > 0.0)) return cov;
  const double f2 = floor_m * floor_m;
  // Most covariances need no flooring: the smaller eigenvalue in closed form, with a margin far
  // above its rounding error, decides that without the iterative solver (a scale mixture floors
  // five covariances per agent and step; the solver was most of its cost).
  const double a = cov(0, 0), c = cov(1, 1), b = 0.5 * (cov(0, 1) + cov(1, 0));
  const double mid = 0.5 * (a + c), half = std::hypot(0.5 * (a - c), b);
  if (mid - half - f2 > 1e-9 * (mid + half)) return cov;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const Eigen::Vector2d ev = es.eigenvalues();
  if (ev(0) >= f2) return cov;
  const Eigen::Vector2d clamped = ev.cwiseMax(f2);
  Eigen::Matrix2d out = es.eigenvectors() * clamped.asDiagonal() * es.eigenvectors().transpose();
  out(0, 1) = out(1, 0) = 0.5 * (out(0, 1) + out(1, 0));
  return out;
}

core::GaussianMixture2 scaleMixtureOf(const core::Gaussian2& base, const ScaleMixtureLaw& law,
                                      double floor_m, double extra_scale) {
  std::vector<core::GaussianMixture2::Component> comps;
  double sum = 0.0;
  for (std::size_t j = 0; j < law.scales.size(); ++j) {
    if (!(law.weights[j] > 0.0)) continue;
    const Eigen::Matrix2d cov = floorCovariance(extra_scale * law.scales[j] * base.cov(), floor_m);
    sum += law.weights[j];
    // Small scales floored in both directions give the same component: one, with both weights.
    if (!comps.empty() && comps.back().gaussian.cov() == cov) {
      comps.back().weight += law.weights[j];
      continue;
    }
    comps.push_back({law.weights[j], core::Gaussian2(base.mean(), cov)});
  }
  if (comps.empty()) throw Error("scaleMixtureOf: the law has no component of positive weight");
  for (auto& c : comps) c.weight /= sum;
  return core::GaussianMixture2(std::move(comps));
}

namespace {

/// One SQUAREM cycle (Varadhan and Roland 2008) of an EM map on simplex weights: two EM steps
/// give r = w1 - w0 and v = (w2 - w1) - r; the extrapolation w0 - 2 a r + a^2 v with
/// a = -|r| / |v| is projected onto the simplex and followed by one EM step, kept only if the
/// objective did not fall (else the plain w2). EM never lowers the objective, so neither does
/// this. Returns the EM steps taken; `w` becomes the new weights.
int squaremCycle(const std::function<void(const std::vector<double>&, std::vector<double>&)>& em,
                 const std::function<double(const std::vector<double>&)>& objective,
                 std::vector<double>& w) {
  const std::size_t K = w.size();
  std::vector<double> w1(K), w2(K), wx(K), w3(K);
  em(w, w1);
  em(w1, w2);
  int steps = 2;
  double rr = 0.0, vv = 0.0;
  for (std::size_t j = 0; j < K; ++j) {
    const double r = w1[j] - w[j], v = w2[j] - 2.0 * w1[j] + w[j];
    rr += r * r;
    vv += v * v;
  }
  std::vector<double>* next = &w2;
  if (vv > 0.0) {
    const double a = -std::sqrt(rr / vv);
    double sum = 0.0;
    for (std::size_t j = 0; j < K; ++j) {
      const double r = w1[j] - w[j], v = w2[j] - 2.0 * w1[j] + w[j];
      wx[j] = std::max(0.0, w[j] - 2.0 * a * r + a * a * v);
      sum += wx[j];
    }
    if (sum > 0.0) {
      for (auto& x : wx) x /= sum;
      em(wx, w3);
      ++steps;
      if (objective(w3) >= objective(w2)) next = &w3;
    }
  }
  w = *next;
  return steps;
}

}  // namespace

ScaleMixtureFit fitScaleMixtureWeights(const std::vector<core::Gaussian2>& base,
                                       const std::vector<Eigen::Vector2d>& truths,
                                       const std::vector<double>& scales, double floor_m,
                                       int max_iterations, double tolerance) {
  if (base.empty() || base.size() != truths.size()) {
    throw Error("fitScaleMixtureWeights: needs one truth per base Gaussian and at least one");
  }
  if (scales.empty()) throw Error("fitScaleMixtureWeights: no scales");
  for (double s : scales) {
    if (!(s > 0.0) || !std::isfinite(s)) throw Error("fitScaleMixtureWeights: scales must be > 0");
  }
  const std::size_t n = base.size(), K = scales.size();
  // Component likelihoods relative to each point's best component: lik[i K + j] in (0, 1].
  std::vector<double> lik(n * K), shift(n);
  ScaleMixtureFit fit;
  for (std::size_t i = 0; i < n; ++i) {
    double best = -std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < K; ++j) {
      const core::Gaussian2 g(base[i].mean(), floorCovariance(scales[j] * base[i].cov(), floor_m));
      lik[i * K + j] = g.logPdf(truths[i]);
      best = std::max(best, lik[i * K + j]);
    }
    shift[i] = best;
    for (std::size_t j = 0; j < K; ++j) lik[i * K + j] = std::exp(lik[i * K + j] - best);
    fit.base_mean_nll -=
        core::Gaussian2(base[i].mean(), floorCovariance(base[i].cov(), floor_m)).logPdf(truths[i]);
  }
  fit.base_mean_nll /= static_cast<double>(n);
  // EM on the weights, accelerated by SQUAREM (squaremCycle).
  auto em = [&](const std::vector<double>& w, std::vector<double>& out) {
    std::fill(out.begin(), out.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      double den = 0.0;
      for (std::size_t j = 0; j < K; ++j) den += w[j] * lik[i * K + j];
      for (std::size_t j = 0; j < K; ++j) out[j] += w[j] * lik[i * K + j] / den;
    }
    for (auto& x : out) x /= static_cast<double>(n);
  };
  auto loglik = [&](const std::vector<double>& w) {
    double l = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      double den = 0.0;
      for (std::size_t j = 0; j < K; ++j) den += w[j] * lik[i * K + j];
      l += std::log(den);
    }
    return l;
  };
  std::vector<double> w(K, 1.0 / static_cast<double>(K));
  double l_w = loglik(w);
  for (fit.iterations = 0; fit.iterations < max_iterations;) {
    const std::vector<double> before = w;
    fit.iterations += squaremCycle(em, loglik, w);
    double moved = 0.0;
    for (std::size_t j = 0; j < K; ++j) moved = std::max(moved, std::abs(w[j] - before[j]));
    const double l_next = loglik(w);
    const bool flat = std::abs(l_next - l_w) <= 1e-13 * (1.0 + std::abs(l_w));
    l_w = l_next;
    if (moved < tolerance || flat) {
      fit.converged = true;
      break;
    }
  }
  double nll = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double den = 0.0;
    for (std::size_t j = 0; j < K; ++j) den += w[j] * lik[i * K + j];
    nll -= std::log(den) + shift[i];
  }
  fit.mean_nll = nll / static_cast<double>(n);
  fit.weights = w;
  return fit;
}

std::string OnlineScaleMixtureOptions::validate() const {
  if (!(prior_strength > 0.0) || !std::isfinite(prior_strength)) {
    return "prior_strength must be finite and > 0";
  }
  if (!(forgetting > 0.0 && forgetting <= 1.0)) return "forgetting must lie in (0, 1]";
  if (window < 1) return "window must be >= 1";
  if (em_iterations < 1) return "em_iterations must be >= 1";
  if (revisits < 0) return "revisits must be >= 0";
  if (!(uniform_share >= 0.0 && uniform_share <= 1.0)) return "uniform_share must lie in [0, 1]";
  if (!(prune_below >= 0.0 && prune_below < 1.0)) return "prune_below must lie in [0, 1)";
  if (!(floor_m >= 0.0) || !std::isfinite(floor_m)) return "floor_m must be >= 0";
  return {};
}

OnlineScaleMixture::OnlineScaleMixture(ScaleMixtureLaw prior,
                                       const OnlineScaleMixtureOptions& options)
    : prior_(std::move(prior)), options_(options) {
  if (auto p = options_.validate(); !p.empty()) throw Error("OnlineScaleMixture: " + p);
  if (auto p = prior_.validate(); !p.empty()) throw Error("OnlineScaleMixture: prior " + p);
  const double J = static_cast<double>(prior_.scales.size());
  for (double w : prior_.weights) {
    prior_counts_.push_back(options_.prior_strength *
                            ((1.0 - options_.uniform_share) * w + options_.uniform_share / J));
  }
  reset();
}

void OnlineScaleMixture::reset() {
  const std::size_t J = prior_counts_.size();
  lik_.assign(static_cast<std::size_t>(options_.window) * J, 0.0);
  weight_.assign(options_.window, 0.0);
  next_ = kept_ = 0;
  weights_.resize(J);
  for (std::size_t j = 0; j < J; ++j) weights_[j] = prior_counts_[j] / options_.prior_strength;
  refresh();
}

double OnlineScaleMixture::count() const {
  double n = 0.0;
  for (std::size_t i = 0; i < kept_; ++i) n += weight_[i];
  return n;
}

void OnlineScaleMixture::iterate() {
  const std::size_t J = prior_counts_.size();
  // The EM map of the log-posterior sum_i v_i log sum_j w_j L_ij + sum_j a_j log w_j.
  auto em = [&](const std::vector<double>& w, std::vector<double>& out) {
    std::fill(out.begin(), out.end(), 0.0);
    double total = 0.0;
    for (std::size_t i = 0; i < kept_; ++i) {
      const double* l = &lik_[i * J];
      double den = 0.0;
      for (std::size_t j = 0; j < J; ++j) den += w[j] * l[j];
      if (!(den > 0.0)) continue;
      const double v = weight_[i] / den;
      for (std::size_t j = 0; j < J; ++j) out[j] += v * w[j] * l[j];
      total += weight_[i];
    }
    const double norm = options_.prior_strength + total;
    for (std::size_t j = 0; j < J; ++j) out[j] = (prior_counts_[j] + out[j]) / norm;
  };
  auto objective = [&](const std::vector<double>& w) {
    double f = 0.0;
    for (std::size_t j = 0; j < J; ++j) f += prior_counts_[j] * std::log(w[j]);
    for (std::size_t i = 0; i < kept_; ++i) {
      double den = 0.0;
      for (std::size_t j = 0; j < J; ++j) den += w[j] * lik_[i * J + j];
      f += weight_[i] * std::log(den);
    }
    return std::isfinite(f) ? f : -std::numeric_limits<double>::infinity();
  };
  for (int it = 0; it < options_.em_iterations; ++it) squaremCycle(em, objective, weights_);
}

void OnlineScaleMixture::refresh() {
  law_.scales = prior_.scales;
  law_.weights = weights_;
  double kept = 0.0;
  for (auto& w : law_.weights) kept += (w = w < options_.prune_below ? 0.0 : w);
  for (auto& w : law_.weights) w /= kept;
}

void OnlineScaleMixture::update(const core::Gaussian2& base, const Eigen::Vector2d& truth) {
  if (!truth.allFinite()) throw Error("OnlineScaleMixture: non-finite truth");
  const std::size_t J = prior_counts_.size();
  double* l = &lik_[next_ * J];
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < J; ++j) {
    const core::Gaussian2 g(base.mean(),
                            floorCovariance(prior_.scales[j] * base.cov(), options_.floor_m));
    l[j] = g.logPdf(truth);
    best = std::max(best, l[j]);
  }
  for (std::size_t j = 0; j < J; ++j) l[j] = std::exp(l[j] - best);
  if (options_.forgetting < 1.0) {
    for (std::size_t i = 0; i < kept_; ++i) weight_[i] *= options_.forgetting;
  }
  weight_[next_] = 1.0;
  next_ = (next_ + 1) % weight_.size();
  kept_ = std::min(kept_ + 1, weight_.size());
  iterate();
  refresh();
}

// ---- IncrementalScaleMixture ------------------------------------------------------------

namespace {

/// The share of the forgetting weight held by the kept truths that update() revisits.
constexpr double kRevisitMass = 0.99;

/// r_j = w_j l_j / sum_k w_k l_k; the weights themselves when no component explains the truth.
void responsibilities(const std::vector<double>& w, const double* l, double* r) {
  const std::size_t J = w.size();
  double den = 0.0;
  for (std::size_t j = 0; j < J; ++j) den += w[j] * l[j];
  if (!(den > 0.0) || !std::isfinite(den)) {
    for (std::size_t j = 0; j < J; ++j) r[j] = w[j];
    return;
  }
  const double inv = 1.0 / den;
  for (std::size_t j = 0; j < J; ++j) r[j] = w[j] * l[j] * inv;
}

}  // namespace

IncrementalScaleMixture::IncrementalScaleMixture(ScaleMixtureLaw prior,
                                                 const OnlineScaleMixtureOptions& options)
    : prior_(std::move(prior)), options_(options) {
  if (auto p = options_.validate(); !p.empty()) throw Error("IncrementalScaleMixture: " + p);
  if (auto p = prior_.validate(); !p.empty()) throw Error("IncrementalScaleMixture: prior " + p);
  const double J = static_cast<double>(prior_.scales.size());
  for (double w : prior_.weights) {
    prior_counts_.push_back(options_.prior_strength *
                            ((1.0 - options_.uniform_share) * w + options_.uniform_share / J));
  }
  for (double sj : prior_.scales) {
    log_scales_.push_back(std::log(sj));
    inv_scales_.push_back(1.0 / sj);
  }
  const std::size_t W = static_cast<std::size_t>(options_.window);
  decay_.resize(W + 1);
  for (std::size_t a = 0; a <= W; ++a) decay_[a] = std::pow(options_.forgetting, a);
  recent_ = W;
  if (options_.forgetting < 1.0) {
    const double m = std::ceil(std::log(1.0 - kRevisitMass) / std::log(options_.forgetting));
    recent_ = std::clamp<std::size_t>(static_cast<std::size_t>(m), 1, W);
  }
  reset();
}

void IncrementalScaleMixture::reset() {
  const std::size_t J = prior_counts_.size(), W = static_cast<std::size_t>(options_.window);
  lik_.assign(W * J, 0.0);
  resp_.assign(W * J, 0.0);
  sums_.assign(J, 0.0);
  count_ = 0.0;
  next_ = kept_ = cursor_ = 0;
  absorbed_ = 0;
  weights_.resize(J);
  for (std::size_t j = 0; j < J; ++j) weights_[j] = prior_counts_[j] / options_.prior_strength;
  refresh();
}

std::size_t IncrementalScaleMixture::slotOfAge(std::size_t age) const {
  const std::size_t W = static_cast<std::size_t>(options_.window);
  return (next_ + W - 1 - age) % W;
}

void IncrementalScaleMixture::mStep() {
  // w_j = (a_j + S_j) / (lambda + N), normalised (sum_j r_ij = 1 makes the sum lambda + N up to
  // rounding; S_j cannot fall below 0 but for rounding).
  const std::size_t J = prior_counts_.size();
  double sum = 0.0;
  for (std::size_t j = 0; j < J; ++j) {
    sum += (weights_[j] = prior_counts_[j] + std::max(0.0, sums_[j]));
  }
  const double inv = 1.0 / sum;
  for (auto& w : weights_) w *= inv;
}

void IncrementalScaleMixture::refresh() {
  mStep();
  if (law_.scales.size() != prior_.scales.size()) law_.scales = prior_.scales;
  law_.weights = weights_;
  double kept = 0.0;
  for (auto& w : law_.weights) kept += (w = w < options_.prune_below ? 0.0 : w);
  for (auto& w : law_.weights) w /= kept;
}

void IncrementalScaleMixture::revisit(std::size_t age) {
  const std::size_t J = prior_counts_.size();
  const std::size_t slot = slotOfAge(age);
  double* r = &resp_[slot * J];
  double fresh[64];
  std::vector<double> big;
  double* rn = fresh;
  if (J > 64) {
    big.resize(J);
    rn = big.data();
  }
  responsibilities(weights_, &lik_[slot * J], rn);
  const double v = decay_[age];
  for (std::size_t j = 0; j < J; ++j) {
    sums_[j] += v * (rn[j] - r[j]);
    r[j] = rn[j];
  }
}

void IncrementalScaleMixture::recomputeSums() {
  const std::size_t J = prior_counts_.size();
  std::fill(sums_.begin(), sums_.end(), 0.0);
  count_ = 0.0;
  for (std::size_t age = 0; age < kept_; ++age) {
    const double v = decay_[age];
    const double* r = &resp_[slotOfAge(age) * J];
    for (std::size_t j = 0; j < J; ++j) sums_[j] += v * r[j];
    count_ += v;
  }
}

void IncrementalScaleMixture::update(const core::Gaussian2& base, const Eigen::Vector2d& truth) {
  if (!truth.allFinite()) throw Error("IncrementalScaleMixture: non-finite truth");
  const std::size_t J = prior_counts_.size(), W = static_cast<std::size_t>(options_.window);
  // The older truths' weights shrink by rho; the oldest leaves a full window.
  const double rho = options_.forgetting;
  if (rho < 1.0) {
    for (auto& s : sums_) s *= rho;
    count_ *= rho;
  }
  if (kept_ == W) {
    const double v = decay_[W];  // its age once the new truth is in
    const double* r = &resp_[next_ * J];
    for (std::size_t j = 0; j < J; ++j) sums_[j] -= v * r[j];
    count_ -= v;
    --kept_;
  }
  // The new truth's component likelihoods, relative to the largest, in the base's eigenframe:
  // floor(s_j Sigma) has the eigenvalues max(s_j lambda, floor^2) on Sigma's eigenvectors
  // (floorCovariance), so one 2x2 eigen decomposition in closed form serves every scale.
  double* l = &lik_[next_ * J];
  const Eigen::Vector2d d = truth - base.mean();
  const Eigen::Matrix2d& c = base.cov();
  const double a = c(0, 0), b = 0.5 * (c(0, 1) + c(1, 0)), e = c(1, 1);
  const double h = 0.5 * (a - e);  // no overflow at covariances of people (m^2)
  const double mid = 0.5 * (a + e), half = std::sqrt(h * h + b * b);
  const double hi = mid + half, lo = std::max(0.0, mid - half);
  // The eigenvector of hi: (b, hi - a) or (hi - e, b), whichever is longer (both when b = 0
  // and a = e: any direction).
  Eigen::Vector2d v1(b, hi - a);
  const Eigen::Vector2d alt(hi - e, b);
  if (alt.squaredNorm() > v1.squaredNorm()) v1 = alt;
  if (!(v1.squaredNorm() > 0.0)) v1 = Eigen::Vector2d(1.0, 0.0);
  v1.normalize();
  const double u1 = v1.dot(d), u2 = v1.x() * d.y() - v1.y() * d.x();
  const double f2 = options_.floor_m * options_.floor_m;
  constexpr double kLog2Pi = 1.8378770664093454836;
  const double log_hi = std::log(hi), log_lo = std::log(lo), log_f2 = std::log(f2);
  // The squared whitened coordinates of the base (q / s_j when not floored) and of the floor.
  const double q1 = u1 * u1 / hi, q2 = u2 * u2 / lo, q1f = u1 * u1 / f2, q2f = u2 * u2 / f2;
  double best = -std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < J; ++j) {
    const double sj = prior_.scales[j];
    const bool floor1 = !(sj * hi > f2), floor2 = !(sj * lo > f2);
    const double log_det =
        (floor1 ? log_f2 : log_scales_[j] + log_hi) + (floor2 ? log_f2 : log_scales_[j] + log_lo);
    const double quad = (floor1 ? q1f : q1 * inv_scales_[j]) + (floor2 ? q2f : q2 * inv_scales_[j]);
    double lp = -kLog2Pi - 0.5 * log_det - 0.5 * quad;
    if (!std::isfinite(lp)) {  // a degenerate base without a floor
      lp = core::Gaussian2(base.mean(), floorCovariance(sj * c, options_.floor_m)).logPdf(truth);
    }
    l[j] = lp;
    best = std::max(best, lp);
  }
  for (std::size_t j = 0; j < J; ++j) l[j] = std::exp(l[j] - best);
  double* r = &resp_[next_ * J];
  responsibilities(weights_, l, r);
  for (std::size_t j = 0; j < J; ++j) sums_[j] += r[j];
  count_ += 1.0;
  next_ = (next_ + 1) % W;
  ++kept_;
  ++absorbed_;
  if (absorbed_ % W == 0) recomputeSums();
  mStep();
  // The incremental E-step: a few recent truths rescored under the current weights; then the
  // M-step and the emitted law.
  const std::size_t recent = std::min(kept_, recent_);
  if (recent >= 2) {
    for (int q = 0; q < options_.revisits; ++q) revisit(1 + cursor_++ % (recent - 1));
  }
  refresh();
}

void IncrementalScaleMixture::sweep(int n) {
  for (int q = 0; q < n && kept_ > 0; ++q) {
    revisit(cursor_++ % kept_);
    mStep();
  }
  refresh();
}

std::vector<IncrementalScaleMixture::Kept> IncrementalScaleMixture::kept() const {
  const std::size_t J = prior_counts_.size();
  std::vector<Kept> out;
  for (std::size_t age = kept_; age-- > 0;) {
    const std::size_t slot = slotOfAge(age);
    out.push_back({decay_[age],
                   std::vector<double>(lik_.begin() + slot * J, lik_.begin() + (slot + 1) * J),
                   std::vector<double>(resp_.begin() + slot * J, resp_.begin() + (slot + 1) * J)});
  }
  return out;
}

}  // namespace covnav::prediction
