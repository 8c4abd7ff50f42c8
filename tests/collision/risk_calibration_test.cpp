#include "covnav/collision/risk_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "covnav/collision/disc_cases.h"
#include "covnav/core/error.h"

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
          covnav::collision::rotatedCovariance(sd, sd * (0.3 + 0.7 * u(rng)), M_PI * u(rng));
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

namespace {

/// Feeds a tally with the shared probe rule around each step's mean (the anchor), `copies`
/// windows per pedestrian with the same truths (the extreme of stride-1 windows).
RiskCalibrationTally sharedProbeTally(const std::vector<CalibrationSample>& samples, int copies,
                                      std::uint64_t cluster_offset = 0) {
  RiskCalibrationTally tally;
  ProbeRule rule;
  for (std::size_t s = 0; s < samples.size(); ++s) {
    for (int c = 0; c < copies; ++c) {
      for (std::size_t k = 0; k < samples[s].truth.size(); ++k) {
        const auto& step = samples[s].prediction.steps[k];
        // The copies repeat the same probes at the same truths.
        for (const auto& p :
             probeCentres(step.mean(), 0.4 * (k + 1), s * 1000, static_cast<int>(k), rule)) {
          tally.add(step, samples[s].truth[k], p, rule.radius_m, s + cluster_offset);
        }
      }
    }
  }
  return tally;
}

}  // namespace

TEST(RiskCalibration, ProbeRuleIsThePredictorsNot) {
  ProbeRule rule;
  const auto a = probeCentres({1.0, 2.0}, 2.0, 42, 3, rule);
  const auto b = probeCentres({1.0, 2.0}, 2.0, 42, 3, rule);
  ASSERT_EQ(a.size(), 4u);
  EXPECT_EQ(a, b);  // a function of anchor, lead time, key and step alone
  EXPECT_NE(a, probeCentres({1.0, 2.0}, 2.0, 43, 3, rule));
  EXPECT_NE(a, probeCentres({1.0, 2.0}, 2.0, 42, 4, rule));
  for (const auto& p : a) EXPECT_LE((p - Eigen::Vector2d(1.0, 2.0)).norm(), 0.4 + 1.0 * 2.0);
  rule.probes_per_step = 0;
  EXPECT_THROW(probeCentres({0, 0}, 1.0, 1, 0, rule), covnav::Error);
}

TEST(RiskCalibration, TallyIsCalibratedForACalibratedPredictorAndResamplesPedestrians) {
  const auto samples = syntheticSamples(800, 1.0, 71);
  const auto bins = sharedProbeTally(samples, 1).bins(400);
  int checked = 0;
  for (const auto& b : bins) {
    if (b.expected_hits < 30) continue;
    ++checked;
    EXPECT_LE(b.ci95_ratio_cluster.lo, 1.0) << b.p_lo;
    EXPECT_GE(b.ci95_ratio_cluster.hi, 1.0) << b.p_lo;
    EXPECT_NEAR(b.expected_hits, b.predicted * b.probes, 1e-6 * b.expected_hits);
  }
  EXPECT_GE(checked, 4);
  // The same pedestrians in 20 windows each: point estimates unchanged, intervals about as wide
  // (the pedestrians, not the windows, are the independent draws).
  const auto few = sharedProbeTally(syntheticSamples(80, 1.0, 72), 1).bins(400);
  const auto many = sharedProbeTally(syntheticSamples(80, 1.0, 72), 20).bins(400);
  int compared = 0;
  for (std::size_t i = 0; i < few.size(); ++i) {
    if (few[i].expected_hits < 20) continue;
    ++compared;
    const double w_few = few[i].ci95_ratio_cluster.hi - few[i].ci95_ratio_cluster.lo;
    const double w_many = many[i].ci95_ratio_cluster.hi - many[i].ci95_ratio_cluster.lo;
    EXPECT_GT(w_many, 0.5 * w_few) << few[i].p_lo;
    // The Wilson interval, which treats probes as independent, shrinks with the copies.
    EXPECT_LT(many[i].ci95_ratio.hi - many[i].ci95_ratio.lo, 0.5 * w_few) << few[i].p_lo;
  }
  EXPECT_GE(compared, 2);
}

TEST(RiskCalibration, TallyDetectsLightTailsAndMerges) {
  // Truths spread twice as wide as predicted: the small predicted probabilities come true far
  // more often (the heavy-tail failure issue 11 is about).
  const auto bins = sharedProbeTally(syntheticSamples(800, 2.0, 73), 1).bins(200);
  bool detected = false;
  for (const auto& b : bins) {
    if (b.p_hi <= 0.01 && b.expected_hits >= 5 && b.ci95_ratio_cluster.lo > 1.5) detected = true;
  }
  EXPECT_TRUE(detected);
  const auto s1 = syntheticSamples(50, 1.0, 74), s2 = syntheticSamples(40, 1.0, 75);
  auto t1 = sharedProbeTally(s1, 1), t2 = sharedProbeTally(s2, 1, 100000);
  t1.merge(t2);
  EXPECT_EQ(t1.clusters(), 90u);
  const auto a = sharedProbeTally(s1, 1).bins(0), b = sharedProbeTally(s2, 1, 100000).bins(0);
  const auto m = t1.bins(0);
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m[i].probes, a[i].probes + b[i].probes);
    EXPECT_EQ(m[i].hits, a[i].hits + b[i].hits);
    EXPECT_TRUE(std::isnan(m[i].ci95_ratio_cluster.lo));  // not bootstrapped
  }
  EXPECT_THROW(RiskCalibrationTally({0.0, 0.5, 0.4, 1.0}), covnav::Error);
}
