#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "covnav/core/error.h"
#include "covnav/prediction/metrics.h"

using namespace covnav::prediction;
using covnav::core::Gaussian2;
using covnav::core::GaussianMixture2;
using covnav::core::PredictedTrajectory;

namespace {

// Samples truths from the predicted Gaussians themselves: a perfectly calibrated predictor.
std::vector<SampleScores> calibratedSamples(int n, int horizon, unsigned seed, double scale = 1.0) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<SampleScores> out;
  for (int i = 0; i < n; ++i) {
    PredictedTrajectory p;
    p.agent_id = i;
    std::vector<Eigen::Vector2d> truth;
    for (int k = 0; k < horizon; ++k) {
      const double sx = 0.1 + 0.1 * k, sy = 0.05 + 0.2 * k, rho = 0.6;
      const auto g = Gaussian2::fromSigmaRho({1.0 * k, -0.5 * k}, sx, sy, rho);
      Eigen::Matrix2d l = g.cov().llt().matrixL();
      truth.push_back(g.mean() + scale * l * Eigen::Vector2d(z(rng), z(rng)));
      p.steps.emplace_back(g);
    }
    out.push_back(scoreSample(p, truth));
  }
  return out;
}

}  // namespace

TEST(Metrics, CalibratedGaussianHitsTheIdeals) {
  const auto s = calibratedSamples(100000 / 12 + 1, 12, 1);
  const auto r = computeMetrics(s);
  EXPECT_NEAR(r.ppei1, kIdealPpei1, 0.005);
  EXPECT_NEAR(r.ppei3, kIdealPpei3, 0.005);
  EXPECT_NEAR(r.median_mahalanobis, kIdealMedianMahalanobis, 0.01);
  EXPECT_LT(r.calibration_error, 0.005);
  for (std::size_t i = 0; i < r.calibration_levels.size(); ++i) {
    EXPECT_NEAR(r.calibration_coverage[i], r.calibration_levels[i], 0.01);
  }
  // E[-log p] of a 2-D Gaussian is 1 + log(2 pi) + log sqrt(det Sigma).
  double expected_nll = 0.0;
  for (int k = 0; k < 12; ++k) {
    const double sx = 0.1 + 0.1 * k, sy = 0.05 + 0.2 * k;
    expected_nll += 1.0 + std::log(2 * M_PI) + std::log(sx * sy * std::sqrt(1 - 0.36));
  }
  EXPECT_NEAR(r.nll, expected_nll / 12, 0.02);
  // The NLL of a single Gaussian from its own closed form, 0.5 d^2 + log 2 pi + log sqrt det,
  // with the scored Mahalanobis distance and determinant (not the logPdf that scored it).
  double closed = 0.0;
  std::size_t count = 0;
  for (const auto& x : s) {
    for (std::size_t k = 0; k < x.nll.size(); ++k) {
      closed += 0.5 * x.mahalanobis[k] * x.mahalanobis[k] + std::log(2 * M_PI) +
                std::log(x.sqrt_det_m2[k]);
      ++count;
    }
  }
  EXPECT_NEAR(r.nll, closed / static_cast<double>(count), 1e-9);
  EXPECT_FALSE(r.mixture);
}

TEST(Metrics, OverconfidentPredictorIsDetected) {
  // Truth spread twice the predicted sigma: d^2 ~ 4 chi2_2, so PPEI1 = 1 - exp(-1/8).
  const auto r = computeMetrics(calibratedSamples(10000, 12, 2, 2.0));
  EXPECT_NEAR(r.ppei1, 1 - std::exp(-1.0 / 8.0), 0.01);
  EXPECT_NEAR(r.median_mahalanobis, 2 * kIdealMedianMahalanobis, 0.03);
  EXPECT_GT(r.calibration_error, 0.2);
}

TEST(Metrics, ScoresWithoutHdrLevelsLeaveOnlyThemOut) {
  PredictedTrajectory p;
  p.steps.emplace_back(std::vector<GaussianMixture2::Component>{
      {0.3, Gaussian2({0, 0}, Eigen::Matrix2d::Identity())},
      {0.7, Gaussian2({1, 0.5}, 0.5 * Eigen::Matrix2d::Identity())}});
  p.steps.emplace_back(Gaussian2({0, 0}, Eigen::Matrix2d::Identity()));
  const std::vector<Eigen::Vector2d> truth = {{0.4, 0.2}, {1.5, -0.5}};
  const SampleScores with = scoreSample(p, truth);
  const SampleScores without = scoreSample(p, truth, false);
  for (std::size_t k = 0; k < truth.size(); ++k) {
    EXPECT_TRUE(std::isfinite(with.hdr_level[k]));
    EXPECT_TRUE(std::isnan(without.hdr_level[k]));
    EXPECT_EQ(with.displacement_m[k], without.displacement_m[k]);
    EXPECT_EQ(with.mahalanobis[k], without.mahalanobis[k]);
    EXPECT_EQ(with.nll[k], without.nll[k]);
    EXPECT_EQ(with.sqrt_det_m2[k], without.sqrt_det_m2[k]);
  }
}

TEST(Metrics, HandComputedCase) {
  // Two samples, two steps, identity covariance at the origin.
  std::vector<SampleScores> s(2);
  PredictedTrajectory p;
  p.steps.emplace_back(Gaussian2({0, 0}, Eigen::Matrix2d::Identity()));
  p.steps.emplace_back(Gaussian2({0, 0}, Eigen::Matrix2d::Identity()));
  s[0] = scoreSample(p, {{0.5, 0}, {2.0, 0}});  // d = 0.5, 2
  s[1] = scoreSample(p, {{0, 0.8}, {0, 4.0}});  // d = 0.8, 4
  MetricsOptions o;
  o.bootstrap_replicates = 200;
  const auto r = computeMetrics(s, o);
  EXPECT_NEAR(r.ade, (0.5 + 2.0 + 0.8 + 4.0) / 4, 1e-12);
  EXPECT_NEAR(r.fde, 3.0, 1e-12);
  EXPECT_NEAR(r.per_horizon.ppei1[0], 1.0, 1e-12);
  EXPECT_NEAR(r.per_horizon.ppei1[1], 0.0, 1e-12);
  EXPECT_NEAR(r.ppei1, 0.5, 1e-12);
  EXPECT_NEAR(r.ppei1_std, 0.5, 1e-12);
  EXPECT_NEAR(r.per_horizon.ppei3[1], 0.5, 1e-12);
  EXPECT_NEAR(r.ppei3, 0.75, 1e-12);
  EXPECT_NEAR(r.median_mahalanobis, (0.8 + 2.0) / 2, 1e-12);
  EXPECT_NEAR(r.sharpness, 1.0, 1e-12);
  const double nll0 = 0.5 * 0.25 + std::log(2 * M_PI);
  EXPECT_NEAR(s[0].nll[0], nll0, 1e-12);
  // One pedestrian (same scene and id): the cluster bootstrap interval collapses onto the mean.
  EXPECT_EQ(r.pedestrians, 1u);
  EXPECT_NEAR(r.ci_ade.lo, r.ade, 1e-12);
  EXPECT_NEAR(r.ci_ade.hi, r.ade, 1e-12);
}

TEST(Metrics, BootstrapIntervalCoversTheTruthAtTheExpectedWidth) {
  // 2000 calibrated samples: standard error of per-sample PPEI1 (12 steps) is about
  // sqrt(p(1-p)/12/2000) ~ 0.0032, so the 95 % interval is about +-0.006 wide.
  const auto r = computeMetrics(calibratedSamples(2000, 12, 5));
  EXPECT_LT(r.ci_ppei1.lo, kIdealPpei1);
  EXPECT_GT(r.ci_ppei1.hi, kIdealPpei1);
  const double half = 0.5 * (r.ci_ppei1.hi - r.ci_ppei1.lo);
  EXPECT_GT(half, 0.003);
  EXPECT_LT(half, 0.012);
}

TEST(Metrics, BootstrapResamplesPedestriansNotWindows) {
  // 60 pedestrians, each scored in 30 windows with the same errors (the correlation of windows
  // sliding with stride 1, taken to the extreme): the data hold 60 independent values, so the
  // interval must be as wide as that of the 60 distinct samples, not sqrt(30) times narrower.
  const auto distinct = calibratedSamples(60, 12, 11);
  std::vector<SampleScores> repeated;
  for (const auto& s : distinct) {
    for (int w = 0; w < 30; ++w) {
      SampleScores c = s;
      c.scene = "scene";
      c.first_frame = 10 * w;
      repeated.push_back(c);
    }
  }
  const auto one = computeMetrics(distinct), many = computeMetrics(repeated);
  EXPECT_EQ(one.pedestrians, 60u);
  EXPECT_EQ(many.pedestrians, 60u);
  EXPECT_EQ(many.samples, 1800u);
  EXPECT_NEAR(many.ade, one.ade, 1e-12);
  const double w_one = one.ci_ade.hi - one.ci_ade.lo, w_many = many.ci_ade.hi - many.ci_ade.lo;
  EXPECT_GT(w_many, 0.8 * w_one);
  EXPECT_LT(w_many, 1.25 * w_one);
  // The same agent id in another scene is another pedestrian.
  std::vector<SampleScores> two_scenes = distinct;
  for (auto s : distinct) {
    s.scene = "other";
    two_scenes.push_back(s);
  }
  EXPECT_EQ(computeMetrics(two_scenes).pedestrians, 120u);
}

TEST(Metrics, MixtureUsesItsMeanForDistancesTopComponentForPpeiAndMixtureNll) {
  const Gaussian2 a({0, 0}, Eigen::Matrix2d::Identity());
  const Gaussian2 b({10, 0}, Eigen::Matrix2d::Identity());
  PredictedTrajectory p;
  p.steps.emplace_back(
      GaussianMixture2(std::vector<GaussianMixture2::Component>{{0.4, a}, {0.6, b}}));
  const auto s = scoreSample(p, {{0, 0}});
  EXPECT_TRUE(s.mixture);
  EXPECT_NEAR(s.displacement_m[0], 6.0, 1e-12);  // the mixture mean (6, 0)
  EXPECT_NEAR(s.mahalanobis[0], 10.0, 1e-12);    // top component is b
  // Sharpness of the mixture covariance: I + 0.4 * 0.6 * 10^2 along x.
  EXPECT_NEAR(s.sqrt_det_m2[0], std::sqrt(1.0 + 0.24 * 100.0), 1e-9);
  // The truth sits at the mode of a: only the region around b's mode is denser.
  EXPECT_GT(s.hdr_level[0], 0.0);
  EXPECT_LT(s.hdr_level[0], 0.6);
  EXPECT_NEAR(s.nll[0],
              -GaussianMixture2(std::vector<GaussianMixture2::Component>{{0.4, a}, {0.6, b}})
                   .logPdf({0, 0}),
              1e-12);
  EXPECT_LT(s.nll[0], s.nll_top[0]);
}

TEST(Metrics, MixtureNllAndTopComponentNllFromClosedForms) {
  // a (weight 0.6, the top component): N((0, 0), I); b (0.4): N((1, 0), diag(4, 0.25)), whose
  // sqrt(det) is 1, so both densities are exp(-d^2 / 2) / (2 pi) with their Mahalanobis d^2.
  Eigen::Matrix2d cov_b = Eigen::Vector2d(4.0, 0.25).asDiagonal();
  const Gaussian2 a({0, 0}, Eigen::Matrix2d::Identity()), b({1, 0}, cov_b);
  PredictedTrajectory p;
  p.steps.emplace_back(
      GaussianMixture2(std::vector<GaussianMixture2::Component>{{0.6, a}, {0.4, b}}));
  const std::vector<Eigen::Vector2d> truths = {{0.3, 0.2}, {1.0, 0.0}};
  std::vector<SampleScores> s;
  double nll = 0.0, nll_top = 0.0;
  for (const auto& x : truths) {
    s.push_back(scoreSample(p, {x}));
    const double d2_a = x.squaredNorm();
    const double d2_b = (x.x() - 1.0) * (x.x() - 1.0) / 4.0 + x.y() * x.y() / 0.25;
    const double pdf_a = std::exp(-0.5 * d2_a) / (2 * M_PI);
    const double pdf_b = std::exp(-0.5 * d2_b) / (2 * M_PI);
    nll += -std::log(0.6 * pdf_a + 0.4 * pdf_b) / 2.0;
    nll_top += -std::log(pdf_a) / 2.0;
  }
  MetricsOptions o;
  o.bootstrap_replicates = 20;
  const auto r = computeMetrics(s, o);
  EXPECT_TRUE(r.mixture);
  EXPECT_NEAR(r.nll, nll, 1e-12);
  EXPECT_NEAR(r.nll_top, nll_top, 1e-12);
  // The top component alone misses b's mass: about 0.10 nats per point here.
  EXPECT_GT(r.nll_top - r.nll, 0.05);
}

TEST(Metrics, AverageOfReports) {
  const auto r1 = computeMetrics(calibratedSamples(500, 12, 7));
  const auto r2 = computeMetrics(calibratedSamples(500, 12, 8, 2.0));
  const auto a = averageReports({r1, r2});
  EXPECT_NEAR(a.ppei1, 0.5 * (r1.ppei1 + r2.ppei1), 1e-12);
  EXPECT_NEAR(a.ade, 0.5 * (r1.ade + r2.ade), 1e-12);
  EXPECT_EQ(a.samples, 1000u);
  EXPECT_LT(a.ci_ppei1.lo, a.ppei1);
  EXPECT_GT(a.ci_ppei1.hi, a.ppei1);
}

TEST(Metrics, RejectsEmptyAndMismatchedInput) {
  EXPECT_THROW(computeMetrics({}), covnav::Error);
  PredictedTrajectory p;
  p.steps.emplace_back(Gaussian2({0, 0}, Eigen::Matrix2d::Identity()));
  EXPECT_THROW(scoreSample(p, {{0, 0}, {1, 1}}), covnav::Error);
}

TEST(Metrics, MovingAndStandingAgentsAreSelectedByObservedSpeed) {
  auto samples = calibratedSamples(30, 3, 17);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    samples[i].observed_speed_mps = i % 3 == 0 ? 0.01 : 1.2;
  }
  samples[1].observed_speed_mps = std::numeric_limits<double>::quiet_NaN();  // unknown: moving
  EXPECT_EQ(selectAgents(samples, AgentMotion::kStanding).size(), 10u);
  EXPECT_EQ(selectAgents(samples, AgentMotion::kMoving).size(), 20u);
  EXPECT_EQ(selectAgents(samples, AgentMotion::kAll).size(), 30u);
  EXPECT_EQ(agentMotionName(AgentMotion::kStanding), "standing");
}
