#include "covnav/collision/risk_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "covnav/core/error.h"
#include "random_cases.h"

using covnav::core::Gaussian2;
using covnav::core::PredictedTrajectory;
using namespace covnav::collision;

namespace {

/// Predictions with growing covariance; the truth is drawn from N(mean, scale^2 Sigma): scale 1
/// is a calibrated predictor, scale > 1 an overconfident one.
std::vector<CalibrationSample> syntheticSamples(int n, double scale, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<CalibrationSample> out;
  for (int i = 0; i < n; ++i) {
    CalibrationSample s;
    s.prediction.agent_id = i;
    for (int k = 0; k < 12; ++k) {
      const double sd = 0.1 + 0.08 * k;
      const Eigen::Matrix2d cov =
          covnav::test::rotatedCov(sd, sd * (0.3 + 0.7 * u(rng)), M_PI * u(rng));
      const Eigen::Vector2d mean(0.4 * k, 0.1 * k);
      s.prediction.steps.emplace_back(Gaussian2(mean, cov));
      const Eigen::Matrix2d l = cov.llt().matrixL();
      s.truth.push_back(mean + scale * l * Eigen::Vector2d(z(rng), z(rng)));
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

TEST(RiskCalibration, WilsonIntervalKnownValues) {
  const Interval a = wilsonInterval(5, 10);
  EXPECT_NEAR(a.lo, 0.2366, 1e-4);
  EXPECT_NEAR(a.hi, 0.7634, 1e-4);
  const Interval z = wilsonInterval(0, 100);
  EXPECT_EQ(z.lo, 0.0);
  EXPECT_NEAR(z.hi, 0.0370, 1e-4);
  const Interval e = wilsonInterval(0, 0);
  EXPECT_EQ(e.lo, 0.0);
  EXPECT_EQ(e.hi, 1.0);
}

TEST(RiskCalibration, CalibratedPredictorMatchesObservedFrequencies) {
  RiskCalibrationOptions options;
  options.probes_per_step = 16;
  const auto bins = computeRiskCalibration(syntheticSamples(1500, 1.0, 61), options);
  ASSERT_EQ(bins.size(), options.bin_edges.size() - 1);
  std::size_t total = 0;
  int checked = 0, covered = 0;
  for (const auto& b : bins) {
    total += b.probes;
    if (b.probes < 200) continue;
    EXPECT_GE(b.predicted, b.p_lo);
    EXPECT_LE(b.predicted, b.p_hi);
    ++checked;
    // Probes of a step share the truth, so allow a slightly wider band than the 95 % interval.
    const double half = b.ci95_observed.hi - b.ci95_observed.lo;
    covered += b.predicted >= b.ci95_observed.lo - 0.5 * half &&
               b.predicted <= b.ci95_observed.hi + 0.5 * half;
  }
  EXPECT_EQ(total, 1500u * 12u * 16u);
  EXPECT_GE(checked, 6);
  EXPECT_EQ(covered, checked);
}

TEST(RiskCalibration, OverconfidentPredictorIsDetectedInTheRiskRange) {
  const auto bins = computeRiskCalibration(syntheticSamples(1500, 2.0, 62));
  // Truth spread twice as wide: in bins with high predicted P the truth is found less often,
  // so observed/predicted is clearly below 1 with its whole 95 % interval.
  bool detected = false;
  for (const auto& b : bins) {
    if (b.probes >= 200 && b.p_lo >= 0.1 && b.ci95_ratio.hi < 0.8) detected = true;
  }
  EXPECT_TRUE(detected);
}

TEST(RiskCalibration, DeterministicAndMergeable) {
  const auto a = syntheticSamples(100, 1.0, 63), b = syntheticSamples(80, 1.0, 64);
  const auto r1 = computeRiskCalibration(a), r2 = computeRiskCalibration(a);
  for (std::size_t i = 0; i < r1.size(); ++i) {
    EXPECT_EQ(r1[i].probes, r2[i].probes);
    EXPECT_EQ(r1[i].hits, r2[i].hits);
  }
  const auto rb = computeRiskCalibration(b);
  const auto merged = mergeRiskCalibration({r1, rb});
  for (std::size_t i = 0; i < merged.size(); ++i) {
    EXPECT_EQ(merged[i].probes, r1[i].probes + rb[i].probes);
    EXPECT_EQ(merged[i].hits, r1[i].hits + rb[i].hits);
    if (merged[i].probes > 0) {
      const double expect = ((r1[i].probes ? r1[i].predicted * r1[i].probes : 0.0) +
                             (rb[i].probes ? rb[i].predicted * rb[i].probes : 0.0)) /
                            merged[i].probes;
      EXPECT_NEAR(merged[i].predicted, expect, 1e-12);
    } else {
      EXPECT_TRUE(std::isnan(merged[i].predicted));
    }
  }
}

TEST(RiskCalibration, InvalidOptionsAndTruthThrow) {
  RiskCalibrationOptions bad;
  bad.probe_radius_m = -0.6;
  EXPECT_FALSE(bad.validate().empty());
  EXPECT_THROW(computeRiskCalibration({}, bad), covnav::Error);
  bad = {};
  bad.bin_edges = {0.0, 0.5, 0.4, 1.0};
  EXPECT_FALSE(bad.validate().empty());
  auto samples = syntheticSamples(1, 1.0, 65);
  samples[0].truth[3] = Eigen::Vector2d(NAN, 0.0);
  EXPECT_THROW(computeRiskCalibration(samples), covnav::Error);
  // A truth shorter than the prediction only skips the missing steps.
  samples = syntheticSamples(1, 1.0, 66);
  samples[0].truth.resize(5);
  RiskCalibrationOptions one;
  one.probes_per_step = 1;
  std::size_t probes = 0;
  for (const auto& b : computeRiskCalibration(samples, one)) probes += b.probes;
  EXPECT_EQ(probes, 5u);
}
