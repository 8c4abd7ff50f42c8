// The post-hoc calibration methods on synthetic data with known answers: split-conformal
// coverage, the adaptive conformal updater, Gaussian scale mixtures.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "covnav/core/error.h"
#include "covnav/prediction/conformal.h"
#include "covnav/prediction/hdr.h"
#include "covnav/prediction/metrics.h"
#include "covnav/prediction/scale_mixture.h"

using namespace covnav::prediction;
using covnav::core::Gaussian2;

TEST(Conformal, QuantileIsTheCorrectedOrderStatistic) {
  const std::vector<double> s = {5, 1, 4, 2, 3, 9, 8, 7, 6, 10};  // n = 10
  // ceil(11 * 0.8) = 9: the 9th smallest.
  EXPECT_EQ(conformalQuantile(s, 0.2), 9.0);
  // ceil(11 * 0.5) = 6.
  EXPECT_EQ(conformalQuantile(s, 0.5), 6.0);
  // alpha = 1 / 11 needs rank 10 (supported); below it the set is the whole plane.
  EXPECT_EQ(conformalQuantile(s, 1.0 / 11.0), 10.0);
  EXPECT_TRUE(std::isinf(conformalQuantile(s, 0.05)));
  EXPECT_NEAR(smallestConformalAlpha(10), 1.0 / 11.0, 1e-15);
  EXPECT_THROW(conformalQuantile({}, 0.1), covnav::Error);
  EXPECT_THROW(conformalQuantile(s, 0.0), covnav::Error);
  EXPECT_THROW(conformalQuantile({1.0, std::nan("")}, 0.1), covnav::Error);
}

TEST(Conformal, CoverageOnExchangeableDataLiesInTheGuaranteedInterval) {
  // Scores ~ Exp(1), so the coverage of a quantile q is exactly 1 - exp(-q). Over 500 seeds the
  // mean coverage must lie in [1 - alpha, 1 - alpha + 1 / (n + 1)] (its expectation is
  // ceil((n + 1)(1 - alpha)) / (n + 1), mid-interval for these n; standard error ~ 0.002).
  for (const auto& [n, alpha] : {std::pair<int, double>{24, 0.1}, {49, 0.05}, {199, 0.0111}}) {
    double sum = 0.0;
    const int seeds = 500;
    for (int seed = 0; seed < seeds; ++seed) {
      std::mt19937_64 rng(1000 + seed);
      std::exponential_distribution<double> e(1.0);
      std::vector<double> scores(n);
      for (auto& x : scores) x = e(rng);
      const double q = conformalQuantile(scores, alpha);
      ASSERT_TRUE(std::isfinite(q));
      sum += 1.0 - std::exp(-q);
    }
    const double mean = sum / seeds;
    EXPECT_GE(mean, 1.0 - alpha) << n << " " << alpha;
    EXPECT_LE(mean, 1.0 - alpha + 1.0 / (n + 1)) << n << " " << alpha;
  }
}

TEST(Aci, NeverLeavesItsBoundAndConvergesAfterAShift) {
  // Scores ~ Exp(1) for 6000 steps, then Exp(1/3) (three times larger): the set is the
  // Exp(1) quantile at 1 - alpha_t, so after the shift only a lower alpha_t covers enough.
  AciOptions o;
  o.target_miscoverage = 0.1;
  o.gamma = 0.01;
  o.steps = 1;
  AciUpdater aci(o);
  std::mt19937_64 rng(3);
  std::exponential_distribution<double> before(1.0), after(1.0 / 3.0);
  const int T = 20000;
  int late_misses = 0, late = 0;
  for (int t = 0; t < T; ++t) {
    const double a = aci.alpha(0);
    const double radius = a <= 0.0 ? INFINITY : a >= 1.0 ? 0.0 : -std::log(a);
    const double score = t < 6000 ? before(rng) : after(rng);
    const bool covered = score <= radius;
    aci.update(0, covered);
    if (t >= 10000) late += 1, late_misses += !covered;
    // Gibbs and Candes, Prop. 4.1: |misses / t - alpha| <= (max(a1, 1 - a1) + gamma) / (gamma t).
    const double t1 = t + 1.0;
    ASSERT_LE(std::abs(aci.misses(0) / t1 - o.target_miscoverage), (0.9 + o.gamma) / (o.gamma * t1))
        << t;
  }
  EXPECT_EQ(aci.updates(0), static_cast<std::size_t>(T));
  EXPECT_NEAR(static_cast<double>(late_misses) / late, 0.1, 0.01);
  // The shifted scale is learnt: Exp(1/3) needs radius 3 ln 10, i.e. alpha_t = 10^-3.
  EXPECT_LT(aci.alpha(0), 0.01);
  aci.reset();
  EXPECT_EQ(aci.alpha(0), 0.1);
  EXPECT_EQ(aci.updates(0), 0u);
  EXPECT_THROW(aci.update(1, true), covnav::Error);
  o.gamma = 0.0;
  EXPECT_THROW(AciUpdater{o}, covnav::Error);
}

TEST(ScaleMixture, FittedToStudentTRecoversItsCoverageCurve) {
  // Truths from a bivariate Student t (nu = 3) with the base covariance as its shape: a
  // continuous scale mixture of the base Gaussian, which the grid of scales approximates.
  std::mt19937_64 rng(21);
  std::normal_distribution<double> z(0.0, 1.0);
  std::chi_squared_distribution<double> chi(3.0);
  auto draw = [&](int n, std::vector<Gaussian2>& base, std::vector<Eigen::Vector2d>& truth) {
    for (int i = 0; i < n; ++i) {
      const auto g = Gaussian2::fromSigmaRho({0.1 * i, 0.0}, 0.3 + 0.001 * (i % 100), 0.7, 0.4);
      const Eigen::Matrix2d l = g.cov().llt().matrixL();
      base.push_back(g);
      truth.push_back(g.mean() + l * Eigen::Vector2d(z(rng), z(rng)) / std::sqrt(chi(rng) / 3.0));
    }
  };
  std::vector<Gaussian2> base, test_base;
  std::vector<Eigen::Vector2d> truth, test_truth;
  draw(20000, base, truth);
  draw(20000, test_base, test_truth);
  const std::vector<double> scales = {1.0 / 16, 0.25, 1.0, 4.0, 16.0, 64.0, 256.0};
  const auto fit = fitScaleMixtureWeights(base, truth, scales, 0.0);
  EXPECT_TRUE(fit.converged);
  EXPECT_LT(fit.mean_nll, fit.base_mean_nll - 0.1);  // the t is far from the base Gaussian
  const ScaleMixtureLaw law{scales, fit.weights};
  EXPECT_TRUE(law.validate().empty());
  // The coverage curve of the fitted mixture on fresh t samples, against the nominal levels.
  std::vector<SampleScores> samples;
  for (std::size_t i = 0; i < test_base.size(); ++i) {
    covnav::core::PredictedTrajectory p;
    p.agent_id = static_cast<int>(i);
    p.steps.push_back(scaleMixtureOf(test_base[i], law, 0.0));
    samples.push_back(scoreSample(p, {test_truth[i]}));
  }
  MetricsOptions mo;
  mo.bootstrap_replicates = 20;
  const auto r = computeMetrics(samples, mo);
  for (std::size_t l = 0; l < r.coverage_levels.size(); ++l) {
    EXPECT_NEAR(r.coverage[l], r.coverage_levels[l], 0.015) << r.coverage_levels[l];
  }
  // The base Gaussian itself misses the t's tails by far.
  std::size_t inside3 = 0;
  for (std::size_t i = 0; i < test_base.size(); ++i) {
    inside3 += test_base[i].mahalanobisSq(test_truth[i]) < 9.0;
  }
  EXPECT_LT(static_cast<double>(inside3) / test_base.size(), 0.96);
  // The quantile inverts the law.
  for (double level : {0.1, 0.3935, 0.9, 0.9889, 0.999}) {
    EXPECT_NEAR(law.cdf(law.quantileD2(level)), level, 1e-9);
  }
}

TEST(ScaleMixture, FloorKeepsEveryComponentAtFiveCentimetres) {
  const auto g = Gaussian2::fromSigmaRho({1, 2}, 0.02, 0.5, 0.3);
  const ScaleMixtureLaw law{{0.0625, 1.0, 16.0}, {0.5, 0.3, 0.2}};
  const auto m = scaleMixtureOf(g, law, 0.05);
  ASSERT_EQ(m.size(), 3u);
  for (const auto& c : m.components()) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(c.gaussian.cov());
    EXPECT_GE(std::sqrt(es.eigenvalues()(0)), 0.05 - 1e-12);
    EXPECT_EQ(c.gaussian.mean(), g.mean());
  }
  // An unfloored covariance is left as it is.
  EXPECT_EQ(floorCovariance(16.0 * g.cov(), 0.05), 16.0 * g.cov());
  // Zero-weight components are dropped; components the floor makes equal are merged.
  EXPECT_EQ(scaleMixtureOf(g, {{1.0, 4.0}, {1.0, 0.0}}, 0.05).size(), 1u);
  const auto tiny = Gaussian2::fromSigmaRho({0, 0}, 0.01, 0.012, 0.0);
  const auto merged = scaleMixtureOf(tiny, {{0.0625, 0.25, 64.0}, {0.3, 0.3, 0.4}}, 0.05);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_NEAR(merged.components()[0].weight, 0.6, 1e-12);
  EXPECT_THROW(fitScaleMixtureWeights({g}, {}, {1.0}, 0.05), covnav::Error);
}

namespace {

/// The shift test of both online updaters (OnlineScaleMixture, IncrementalScaleMixture). With
/// `batch_without_forgetting` the updater must also be near the batch fit of the kept truths
/// after 5000 truths without forgetting (rho = 1).
template <typename Mix>
void convergesAfterAShift(bool batch_without_forgetting) {
  // The prior (the offline fit) says "the base is right" (all weight on scale 1); the revealed
  // truths come from 0.6 N(0, Sigma / 4) + 0.4 N(0, 16 Sigma), then, after a second shift, from
  // 0.3 N(0, 4 Sigma) + 0.7 N(0, 64 Sigma). The online weights must reach the true ones, and
  // the truths' HDR levels under the learned law must be uniform (its coverage curve). About
  // 1 s (2000 kept truths x 6 scales, one SQUAREM cycle per update).
  const std::vector<double> scales = {1.0 / 16, 0.25, 1.0, 4.0, 16.0, 64.0};
  OnlineScaleMixtureOptions o;
  o.prior_strength = 10.0;
  o.floor_m = 0.0;
  const ScaleMixtureLaw prior{scales, {0, 0, 1, 0, 0, 0}};
  std::mt19937_64 rng(33);
  std::normal_distribution<double> z(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto g = Gaussian2::fromSigmaRho({1.0, 2.0}, 0.4, 0.25, 0.3);
  const Eigen::Matrix2d l = g.cov().llt().matrixL();
  auto draw = [&](const ScaleMixtureLaw& truth_law) {
    double c = u01(rng), s = truth_law.scales.back();
    for (std::size_t j = 0; j < truth_law.scales.size(); ++j) {
      if ((c -= truth_law.weights[j]) < 0) {
        s = truth_law.scales[j];
        break;
      }
    }
    return Eigen::Vector2d(g.mean() + std::sqrt(s) * l * Eigen::Vector2d(z(rng), z(rng)));
  };
  auto curveError = [&](const ScaleMixtureLaw& fitted, const ScaleMixtureLaw& truth_law) {
    // Largest |coverage - level| over the 22 levels, 4000 fresh truths.
    std::vector<double> levels;
    for (int i = 0; i < 4000; ++i) {
      levels.push_back(fitted.cdf(g.mahalanobisSq(draw(truth_law))));
    }
    double worst = 0.0;
    for (double a : MetricsOptions{}.coverage_levels) {
      double in = 0.0;
      for (double v : levels) in += v < a;
      worst = std::max(worst, std::abs(in / levels.size() - a));
    }
    return worst;
  };
  const ScaleMixtureLaw first{scales, {0, 0.6, 0, 0, 0.4, 0}};
  const ScaleMixtureLaw second{scales, {0, 0, 0, 0.3, 0, 0.7}};
  Mix mix(prior, o);
  // Before any outcome: the prior mean (1 % spread uniformly).
  EXPECT_NEAR(mix.weights()[2], 0.99 + 0.01 / 6, 1e-12);
  EXPECT_GT(curveError(mix.law(), first), 0.15);
  std::vector<Eigen::Vector2d> fed;
  for (int i = 0; i < 5000; ++i) {
    fed.push_back(draw(first));
    mix.update(g, fed.back());
  }
  // Near maximum likelihood on the kept truths: the batch fit (SQUAREM to convergence) of the
  // last 2000 truths; a prior of 10 pseudo-points moves neighbouring scales (4 times apart,
  // weakly identified) by a few points.
  const auto batch = fitScaleMixtureWeights(
      std::vector<Gaussian2>(o.window, g),
      std::vector<Eigen::Vector2d>(fed.end() - o.window, fed.end()), scales, 0.0);
  if (batch_without_forgetting) {
    for (std::size_t j = 0; j < scales.size(); ++j) {
      EXPECT_NEAR(mix.weights()[j], batch.weights[j], 0.06) << "scale " << scales[j];
      EXPECT_NEAR(mix.weights()[j], first.weights[j], 0.07) << "scale " << scales[j];
    }
    EXPECT_LT(curveError(mix.law(), first), 0.03);
  } else {
    // Closer to the truth than the prior was, at least.
    EXPECT_LT(curveError(mix.law(), first), 0.1);
  }
  EXPECT_NEAR(mix.count(), o.window, 1e-9);  // the last 2000 truths are kept
  // After 1000 truths of the second law: without forgetting half the window is still the
  // first law; with forgetting 0.995 (memory ~200 truths, the prior 1 pseudo-point) the
  // second law dominates.
  o.forgetting = 0.995;
  o.prior_strength = 1.0;
  Mix fast(prior, o);
  for (int i = 0; i < 5000; ++i) fast.update(g, draw(first));
  for (int i = 0; i < 1000; ++i) {
    const auto y = draw(second);
    mix.update(g, y);
    fast.update(g, y);
  }
  const double err_slow = curveError(mix.law(), second), err_fast = curveError(fast.law(), second);
  std::printf("slow %.4f fast %.4f\n", err_slow, err_fast);
  EXPECT_LT(err_fast, 0.08);
  EXPECT_GT(err_slow, 2.0 * err_fast);
  EXPECT_NEAR(fast.count(), (1.0 - std::pow(0.995, o.window)) / 0.005, 1e-6);
  fast.reset();
  EXPECT_EQ(fast.count(), 0.0);
  EXPECT_NEAR(fast.weights()[2], 0.99 + 0.01 / 6, 1e-12);
  EXPECT_THROW(fast.update(g, Eigen::Vector2d(std::nan(""), 0.0)), covnav::Error);
  o.forgetting = 0.0;
  EXPECT_THROW(Mix(prior, o), covnav::Error);
}

}  // namespace

TEST(OnlineScaleMixture, ConvergesToTheTrueRadialLawAfterAShift) {
  convergesAfterAShift<OnlineScaleMixture>(true);
}

TEST(IncrementalScaleMixture, ConvergesToTheTrueRadialLawAfterAShift) {
  // The same truths and checks with the O(J) updater of <base>_igsm (issue 28), but for the
  // batch fit without forgetting: with rho = 1 each of the 2000 kept truths is revisited once
  // per 1000 updates (2 revisits each), about 5 EM sweeps in 5000 truths, so its weights are
  // still far from the batch optimum there (measured: curve error 0.065 against ogsm's < 0.03;
  // docs/calibration.md, section 6). With the forgetting the models use (0.98, 0.995) the
  // revisits cycle over the most recent truths and the shift checks hold.
  convergesAfterAShift<IncrementalScaleMixture>(false);
}

namespace {

/// Random base Gaussians (sigmas 2 cm to 1 m, so the 5 cm floor bites on the small scales) and
/// truths drawn from a scale mixture of each, for the incremental updater's tests.
struct Outcomes {
  std::vector<Gaussian2> base;
  std::vector<Eigen::Vector2d> truths;
};

Outcomes drawOutcomes(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double scales[] = {0.25, 1.0, 16.0};
  const double weights[] = {0.3, 0.5, 0.2};
  Outcomes o;
  for (int i = 0; i < n; ++i) {
    const double sx = 0.02 * std::pow(50.0, u01(rng)), sy = 0.02 * std::pow(50.0, u01(rng));
    const auto g = Gaussian2::fromSigmaRho({z(rng), z(rng)}, sx, sy, 0.8 * (2 * u01(rng) - 1));
    double c = u01(rng), s = scales[2];
    for (int j = 0; j < 3; ++j) {
      if ((c -= weights[j]) < 0) {
        s = scales[j];
        break;
      }
    }
    const Eigen::Matrix2d l = g.cov().llt().matrixL();
    o.base.push_back(g);
    o.truths.push_back(g.mean() + std::sqrt(s) * l * Eigen::Vector2d(z(rng), z(rng)));
  }
  return o;
}

}  // namespace

TEST(IncrementalScaleMixture, StatisticsEqualTheBatchSumsOverTheKeptOutcomes) {
  // The running sums S_j and N, updated in O(J) per outcome (forgetting, window evictions,
  // revisits, the periodic recomputation), against the same sums computed in one batch over the
  // kept outcomes: v_i = rho^age, the likelihoods recomputed independently (core::Gaussian2 of
  // the floored scaled covariance), responsibilities summing to 1, and the weights the M-step
  // of the sums. Checked before, at and after the window fills and over many windows.
  const std::vector<double> scales = {1.0 / 16, 0.25, 1.0, 4.0, 16.0, 64.0};
  OnlineScaleMixtureOptions o;
  o.prior_strength = 10.0;
  o.forgetting = 0.995;
  o.window = 300;
  o.floor_m = 0.05;
  const ScaleMixtureLaw prior{scales, {0.05, 0.2, 0.5, 0.2, 0.05, 0.0}};
  const Outcomes data = drawOutcomes(2100, 7);
  IncrementalScaleMixture mix(prior, o);
  const std::set<int> checks = {1, 2, 150, 299, 300, 301, 599, 600, 1000, 2100};
  int checked = 0;
  for (int n = 1; n <= static_cast<int>(data.truths.size()); ++n) {
    mix.update(data.base[n - 1], data.truths[n - 1]);
    if (!checks.count(n)) continue;
    const auto kept = mix.kept();
    ASSERT_EQ(kept.size(), static_cast<std::size_t>(std::min(n, o.window)));
    std::vector<double> sums(scales.size(), 0.0);
    double count = 0.0;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const std::size_t age = kept.size() - 1 - i;
      const int idx = n - 1 - static_cast<int>(age);
      EXPECT_NEAR(kept[i].weight, std::pow(o.forgetting, age), 1e-12);
      std::vector<double> logl;
      for (double s : scales) {
        const Gaussian2 c(data.base[idx].mean(),
                          floorCovariance(s * data.base[idx].cov(), o.floor_m));
        logl.push_back(c.logPdf(data.truths[idx]));
      }
      const double best = *std::max_element(logl.begin(), logl.end());
      double rsum = 0.0;
      for (std::size_t j = 0; j < scales.size(); ++j) {
        EXPECT_NEAR(kept[i].likelihoods[j], std::exp(logl[j] - best), 1e-9) << "n " << n;
        EXPECT_GE(kept[i].responsibilities[j], 0.0);
        rsum += kept[i].responsibilities[j];
        sums[j] += kept[i].weight * kept[i].responsibilities[j];
      }
      EXPECT_NEAR(rsum, 1.0, 1e-12);
      count += kept[i].weight;
    }
    EXPECT_NEAR(mix.count(), count, 1e-9) << "n " << n;
    const double lambda = o.prior_strength, J = static_cast<double>(scales.size());
    for (std::size_t j = 0; j < scales.size(); ++j) {
      EXPECT_NEAR(mix.responsibilitySums()[j], sums[j], 1e-9) << "n " << n << " scale " << j;
      const double a = lambda * ((1 - o.uniform_share) * prior.weights[j] + o.uniform_share / J);
      EXPECT_NEAR(mix.weights()[j], (a + sums[j]) / (lambda + count), 1e-9) << "n " << n;
    }
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(checks.size()));
  mix.reset();
  EXPECT_EQ(mix.count(), 0.0);
  EXPECT_TRUE(mix.kept().empty());
  EXPECT_THROW(mix.update(data.base[0], Eigen::Vector2d(std::nan(""), 0.0)), covnav::Error);
}

TEST(IncrementalScaleMixture, SweepsReachTheBatchMaximumLikelihoodWeights) {
  // Incremental EM on fixed outcomes (no forgetting, a negligible prior): revisiting every kept
  // outcome until the weights stop moving gives fitScaleMixtureWeights' maximum-likelihood
  // weights of the same outcomes (floored components included).
  const std::vector<double> scales = {1.0 / 16, 0.25, 1.0, 4.0, 16.0, 64.0};
  OnlineScaleMixtureOptions o;
  o.prior_strength = 1e-9;
  o.window = 400;
  o.floor_m = 0.05;
  o.uniform_share = 1.0;
  const Outcomes data = drawOutcomes(400, 11);
  IncrementalScaleMixture mix({scales, std::vector<double>(6, 1.0 / 6)}, o);
  for (std::size_t i = 0; i < data.truths.size(); ++i) mix.update(data.base[i], data.truths[i]);
  mix.sweep(400 * 3000);
  const auto batch =
      fitScaleMixtureWeights(data.base, data.truths, scales, o.floor_m, 100000, 1e-13);
  ASSERT_TRUE(batch.converged);
  for (std::size_t j = 0; j < scales.size(); ++j) {
    EXPECT_NEAR(mix.weights()[j], batch.weights[j], 1e-6) << "scale " << scales[j];
  }
}
