// The HDR level of a point under a mixture against closed forms, Monte Carlo and itself at a
// finer resolution.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "covnav/prediction/hdr.h"
#include "covnav/prediction/metrics.h"

using namespace covnav::prediction;
using covnav::core::Gaussian2;
using covnav::core::GaussianMixture2;

namespace {

using Components = std::vector<GaussianMixture2::Component>;

Gaussian2 randomGaussian(std::mt19937_64& rng, const Eigen::Vector2d& mean) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double sx = 0.05 + 1.5 * u(rng), sy = 0.05 + 1.5 * u(rng), rho = 1.8 * u(rng) - 0.9;
  return Gaussian2::fromSigmaRho(mean, sx, sy, rho);
}

/// Three components with different means, shapes and weights (a narrow one among them, like a
/// "stays" component beside walking ones).
GaussianMixture2 randomMixture(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Components c;
  double sum = 0.0;
  std::vector<double> w;
  for (int j = 0; j < 3; ++j) w.push_back(0.1 + u(rng)), sum += w.back();
  c.push_back({w[0] / sum, Gaussian2::fromSigmaRho({0, 0}, 0.05, 0.06, 0.1)});
  c.push_back({w[1] / sum, randomGaussian(rng, {2.0 * u(rng), 1.0 * u(rng)})});
  c.push_back({w[2] / sum, randomGaussian(rng, {3.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0})});
  return GaussianMixture2(c);
}

Eigen::Vector2d sampleFrom(const GaussianMixture2& m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> z(0.0, 1.0);
  double a = u(rng);
  for (const auto& c : m.components()) {
    a -= c.weight;
    if (a <= 0.0 || &c == &m.components().back()) {
      const Eigen::Matrix2d l = c.gaussian.cov().llt().matrixL();
      return c.gaussian.mean() + l * Eigen::Vector2d(z(rng), z(rng));
    }
  }
  return m.mean();
}

/// The HDR levels of `points` truths drawn from `mix` against a Monte Carlo estimate from `n`
/// samples (within 4.5 standard errors).
void expectLevelsMatchMonteCarlo(const GaussianMixture2& mix, std::mt19937_64& rng, int n,
                                 int points, int label) {
  std::vector<double> dens(n);
  for (int i = 0; i < n; ++i) dens[i] = std::exp(mix.logPdf(sampleFrom(mix, rng)));
  for (int j = 0; j < points; ++j) {
    const Eigen::Vector2d y = sampleFrom(mix, rng);
    const double t = std::exp(mix.logPdf(y));
    double above = 0.0;
    for (double d : dens) above += d > t;
    const double mc = above / n, se = std::sqrt(mc * (1 - mc) / n) + 1e-6;
    EXPECT_NEAR(hdrLevel(mix, y), mc, 4.5 * se) << "mixture " << label << " point " << j;
  }
}

}  // namespace

TEST(Hdr, SingleGaussianIsTheChiSquareLaw) {
  const auto g = Gaussian2::fromSigmaRho({1.0, -2.0}, 0.3, 1.2, 0.7);
  const GaussianMixture2 m(g);
  for (double d : {0.0, 0.3, 1.0, 2.0, 3.0, 5.0}) {
    const Eigen::Matrix2d l = g.cov().llt().matrixL();
    const Eigen::Vector2d p = g.mean() + l * Eigen::Vector2d(0.6 * d, 0.8 * d);
    EXPECT_NEAR(hdrLevel(m, p), 1.0 - std::exp(-0.5 * d * d), 1e-12) << d;
    // The general path reaches the closed form too.
    EXPECT_NEAR(hdrLevelGeneral(m, p), 1.0 - std::exp(-0.5 * d * d), 1e-6) << d;
  }
}

TEST(Hdr, EqualsPpeiForOneGaussian) {
  // Truths from a Gaussian 1.5 times wider than predicted, and one that is narrower: HDR_1 and
  // HDR_3 are the PPEI figures, step by step, exactly.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> z(0.0, 1.0);
  for (double spread : {1.5, 0.7}) {
    std::vector<SampleScores> samples;
    for (int i = 0; i < 3000; ++i) {
      covnav::core::PredictedTrajectory p;
      std::vector<Eigen::Vector2d> truth;
      for (int k = 0; k < 4; ++k) {
        const auto g = Gaussian2::fromSigmaRho({0.5 * k, 0.0}, 0.2 + 0.1 * k, 0.1, -0.3);
        const Eigen::Matrix2d l = g.cov().llt().matrixL();
        truth.push_back(g.mean() + spread * l * Eigen::Vector2d(z(rng), z(rng)));
        p.steps.emplace_back(g);
      }
      samples.push_back(scoreSample(p, truth));
    }
    MetricsOptions o;
    o.bootstrap_replicates = 20;
    const auto r = computeMetrics(samples, o);
    EXPECT_DOUBLE_EQ(r.hdr1, r.ppei1);
    EXPECT_DOUBLE_EQ(r.hdr3, r.ppei3);
    EXPECT_DOUBLE_EQ(r.hdr1_std, r.ppei1_std);
    for (std::size_t k = 0; k < r.per_horizon.ppei1.size(); ++k) {
      EXPECT_DOUBLE_EQ(r.per_horizon.hdr1[k], r.per_horizon.ppei1[k]);
      EXPECT_DOUBLE_EQ(r.per_horizon.hdr3[k], r.per_horizon.ppei3[k]);
    }
    EXPECT_GT(std::abs(r.hdr1 - kIdealPpei1), 0.1);  // the figures can differ from the ideal
  }
}

TEST(Hdr, ScaleMixtureAndConcentricPathsAgreeWithTheGeneralOne) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Vector2d mean(0.4, -1.0);
  const auto base = Gaussian2::fromSigmaRho(mean, 0.4, 0.9, 0.5);
  const GaussianMixture2 scale(Components{{0.5, Gaussian2(mean, 0.25 * base.cov())},
                                          {0.3, base},
                                          {0.2, Gaussian2(mean, 9.0 * base.cov())}});
  // Concentric, not proportional: one component floored to an isotropic covariance.
  const GaussianMixture2 concentric(
      Components{{0.4, Gaussian2(mean, 0.0025 * Eigen::Matrix2d::Identity())},
                 {0.4, base},
                 {0.2, Gaussian2(mean, 6.0 * base.cov())}});
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector2d p = mean + Eigen::Vector2d(4.0 * u(rng) - 2.0, 6.0 * u(rng) - 3.0);
    EXPECT_NEAR(hdrLevel(scale, p), hdrLevelGeneral(scale, p), 2e-5) << i;
    EXPECT_NEAR(hdrLevel(concentric, p), hdrLevelGeneral(concentric, p), 2e-5) << i;
  }
}

// 25 heavily overlapping components with geometrically falling weights, the shape of a
// trajectron prediction (25 categories whose means lie within a standard deviation of each
// other): the path that merges close radial cuts and thins the nodes of narrow angular pieces
// against Monte Carlo.
TEST(Hdr, ManyOverlappingComponentsMatchMonteCarlo) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 300000;
  for (int m = 0; m < 3; ++m) {
    Components c;
    double w = 1.0, sum = 0.0;
    for (int j = 0; j < 25; ++j) {
      const double sx = 0.8 + 0.4 * u(rng), sy = 1.1 + 0.4 * u(rng), rho = 0.2 * u(rng) - 0.1;
      c.push_back(
          {w, Gaussian2::fromSigmaRho({3.0 * u(rng) - 1.5, 0.6 * u(rng) - 0.3}, sx, sy, rho)});
      sum += w;
      w *= 0.55 + 0.4 * u(rng);
    }
    for (auto& k : c) k.weight /= sum;
    expectLevelsMatchMonteCarlo(GaussianMixture2(c), rng, n, 4, m);
  }
}

TEST(Hdr, ThreeComponentMixtureMatchesMonteCarlo) {
  std::mt19937_64 rng(7);
  const int n = 400000;
  for (int m = 0; m < 4; ++m) {
    expectLevelsMatchMonteCarlo(randomMixture(rng), rng, n, 3, m);
  }
}

TEST(Hdr, TruthsDrawnFromTheMixtureAreUniformInLevel) {
  // u(Y) of Y ~ p is uniform on [0, 1]: the coverage curve of a mixture scored on its own
  // samples is the diagonal (4000 truths: standard error under 0.008).
  std::mt19937_64 rng(11);
  std::vector<SampleScores> samples;
  for (int i = 0; i < 1000; ++i) {
    covnav::core::PredictedTrajectory p;
    p.agent_id = i;
    std::vector<Eigen::Vector2d> truth;
    for (int k = 0; k < 4; ++k) {
      p.steps.push_back(randomMixture(rng));
      truth.push_back(sampleFrom(p.steps.back(), rng));
    }
    samples.push_back(scoreSample(p, truth));
  }
  MetricsOptions o;
  o.bootstrap_replicates = 50;
  const auto r = computeMetrics(samples, o);
  EXPECT_NEAR(r.hdr1, kIdealPpei1, 0.025);
  EXPECT_NEAR(r.hdr3, kIdealPpei3, 0.006);
  for (std::size_t l = 0; l < r.coverage_levels.size(); ++l) {
    EXPECT_NEAR(r.coverage[l], r.coverage_levels[l], 0.025) << r.coverage_levels[l];
  }
  EXPECT_EQ(r.ci_coverage.size(), r.coverage_levels.size());
  EXPECT_TRUE(r.mixture);
}

TEST(Hdr, GeneralPathIsConvergedAtItsDefaults) {
  // The default angular resolution (12 pieces plus tangent breaks, 6 nodes each) against eight
  // times the pieces and twice the nodes, over 150 random 3-component mixtures: the error of one
  // level is 5e-5 on average and under 1e-3 at worst, so a coverage figure, an average of
  // indicators over many truths, moves by far less than 0.1 point.
  std::mt19937_64 rng(13);
  HdrOptions fine;
  fine.angle_pieces = 96;
  fine.angle_nodes = 12;
  double worst = 0.0, mean = 0.0;
  const int n = 150;
  for (int i = 0; i < n; ++i) {
    const auto mix = randomMixture(rng);
    const Eigen::Vector2d y = sampleFrom(mix, rng);
    const double e = std::abs(hdrLevel(mix, y) - hdrLevel(mix, y, fine));
    worst = std::max(worst, e);
    mean += e / n;
  }
  RecordProperty("max_abs_error", std::to_string(worst));
  RecordProperty("mean_abs_error", std::to_string(mean));
  EXPECT_LT(mean, 1e-4);
  EXPECT_LT(worst, 1e-3);
}
