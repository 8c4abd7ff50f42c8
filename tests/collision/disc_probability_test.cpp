#include "covnav/collision/disc_probability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "covnav/collision/disc_cases.h"
#include "covnav/core/error.h"

using covnav::Error;
using covnav::core::Gaussian2;
using covnav::core::GaussianMixture2;
using namespace covnav::collision;

namespace {

Gaussian2 isotropic(const Eigen::Vector2d& mu, double sigma) {
  return Gaussian2(mu, sigma * sigma * Eigen::Matrix2d::Identity());
}

/// P(|x - p| <= R) for x ~ N(mu, s^2 I): the noncentral chi-square(2, lambda) CDF at R^2/s^2 as
/// a Poisson mixture of central chi-square CDFs with even degrees of freedom, each written as the
/// upper part of a Poisson series (no cancellation), in long double.
double noncentralChiSquare2Cdf(double lambda, double t) {
  const long double half_l = 0.5L * lambda, half_t = 0.5L * t;
  const int j_max = static_cast<int>(half_l + 40.0L * std::sqrt(half_l + 1.0L) + 60.0L);
  const int i_max = static_cast<int>(half_t + 40.0L * std::sqrt(half_t + 1.0L) + 60.0L) + j_max;
  // Poisson(i; t/2) probabilities and their upper tails G_k = P(Poisson(t/2) >= k).
  std::vector<long double> tail(i_max + 2, 0.0L);
  {
    std::vector<long double> pois(i_max + 1);
    long double logp = -half_t;
    for (int i = 0; i <= i_max; ++i) {
      if (i > 0) logp += std::log(half_t) - std::log(static_cast<long double>(i));
      pois[i] = half_t > 0 ? std::exp(logp) : (i == 0 ? 1.0L : 0.0L);
    }
    for (int i = i_max; i >= 0; --i) tail[i] = tail[i + 1] + pois[i];
  }
  long double sum = 0.0L, logw = -half_l;
  for (int j = 0; j <= j_max; ++j) {
    if (j > 0) logw += std::log(half_l) - std::log(static_cast<long double>(j));
    const long double w = half_l > 0 ? std::exp(logw) : (j == 0 ? 1.0L : 0.0L);
    sum += w * tail[j + 1];  // P(chi2_{2j+2} <= t) = P(Poisson(t/2) >= j + 1)
  }
  return static_cast<double>(sum);
}

}  // namespace

TEST(DiscProbability, CentredIsotropicMatchesClosedForm) {
  for (double sigma : {1e-6, 1e-3, 0.05, 0.3, 1.0, 7.0, 1e3, 1e6}) {
    for (double ratio : {1e-4, 0.1, 0.5, 1.0, 2.0, 4.0, 8.0}) {
      const double r = ratio * sigma;
      const double closed = -std::expm1(-r * r / (2.0 * sigma * sigma));
      const Gaussian2 g = isotropic({1.5, -2.0}, sigma);
      EXPECT_NEAR(discProbability(g, {1.5, -2.0}, r), closed, 1e-9)
          << "sigma " << sigma << " R " << r;
      EXPECT_NEAR(discProbabilityReference(g, {1.5, -2.0}, r), closed, 1e-12);
      if (closed < 1e-3) {  // relative accuracy for small probabilities
        EXPECT_NEAR(discProbability(g, {1.5, -2.0}, r) / closed, 1.0, 1e-6);
      }
    }
  }
}

TEST(DiscProbability, OffCentreIsotropicMatchesNoncentralChiSquare) {
  for (double sigma : {0.05, 0.4, 1.0, 3.0}) {
    for (double d : {0.0, 0.5, 1.0, 2.5, 4.0, 6.0, 9.0}) {
      for (double r_sigma : {0.1, 0.7, 1.5, 3.0, 6.0}) {
        const Gaussian2 g = isotropic({0.0, 0.0}, sigma);
        const Eigen::Vector2d p(d * sigma * 0.6, d * sigma * 0.8);
        const double r = r_sigma * sigma;
        const double closed = noncentralChiSquare2Cdf(d * d, r_sigma * r_sigma);
        EXPECT_NEAR(discProbability(g, p, r), closed, 1e-9) << "d " << d << " R/s " << r_sigma;
        EXPECT_NEAR(discProbabilityReference(g, p, r), closed, 1e-12);
      }
    }
  }
}

TEST(DiscProbability, AgreesWithReferenceQuadratureOnTypicalCases) {
  double worst = 0.0;
  for (const auto& c : covnav::collision::typicalDiscCases(3000, 11)) {
    const double exact = discProbability(c.g, c.p, c.radius);
    const double ref = discProbabilityReference(c.g, c.p, c.radius);
    worst = std::max(worst, std::abs(exact - ref));
    if (ref > 1e-4) EXPECT_NEAR(exact / ref, 1.0, 1e-7);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(DiscProbability, AgreesWithReferenceQuadratureOnExtremeCases) {
  double worst = 0.0;
  for (const auto& c : covnav::collision::extremeDiscCases(3000, 12)) {
    const double exact = discProbability(c.g, c.p, c.radius);
    const double ref = discProbabilityReference(c.g, c.p, c.radius);
    ASSERT_TRUE(std::isfinite(exact));
    ASSERT_GE(exact, 0.0);
    ASSERT_LE(exact, 1.0);
    worst = std::max(worst, std::abs(exact - ref));
  }
  EXPECT_LT(worst, 1e-8);
}

TEST(DiscProbability, MonteCarloWithinThreeStandardErrors) {
  const auto cases = covnav::collision::typicalDiscCases(12, 5);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    const double exact = discProbability(c.g, c.p, c.radius);
    const auto mc = discProbabilityMonteCarlo(c.g, c.p, c.radius, 400000, 100 + i);
    const double se = std::sqrt(exact * (1.0 - exact) / 400000.0);  // of the true p
    EXPECT_LE(std::abs(mc.probability - exact), 3.0 * se)
        << "case " << i << " exact " << exact << " mc " << mc.probability;
  }
}

TEST(DiscProbability, ExtremeScalesGiveFiniteSensibleValues) {
  Eigen::Matrix2d tiny;
  tiny << 1e-24, 0.0, 0.0, 4e-24;
  const Gaussian2 needle({0.0, 0.0}, tiny);
  EXPECT_DOUBLE_EQ(discProbability(needle, {0.5, 0.0}, 0.6), 1.0);  // mean inside the disc
  EXPECT_DOUBLE_EQ(discProbability(needle, {0.7, 0.0}, 0.6), 0.0);  // mean outside
  // On the boundary of a disc that is huge compared with the covariance: one half, from the
  // flat limit; 1.5 sigma_min outside it: Q(1.5).
  DiscProbabilityInfo info;
  EXPECT_NEAR(discProbability(needle, {0.6, 0.0}, 0.6, &info), 0.5, 1e-9);
  EXPECT_EQ(info.path, DiscProbabilityInfo::Path::kFlat);
  const double px = 0.6 + 1.5e-12;  // the gap px - 0.6 is exact (Sterbenz), ~1.5 sigma
  EXPECT_NEAR(discProbability(needle, {px, 0.0}, 0.6),
              0.5 * std::erfc((px - 0.6) / 1e-12 / std::sqrt(2.0)), 1e-9);
  // Just below the flat threshold the trapezoid path agrees with the reference.
  const Gaussian2 small = isotropic({0.0, 0.0}, 1e-4);
  EXPECT_NEAR(discProbability(small, {0.5 + 1e-4, 0.0}, 0.5, &info),
              discProbabilityReference(small, {0.5 + 1e-4, 0.0}, 0.5), 1e-9);
  EXPECT_EQ(info.path, DiscProbabilityInfo::Path::kTrapezoid);

  const Gaussian2 wide = isotropic({0.0, 0.0}, 1e8);
  const double p_wide = discProbability(wide, {3.0, 4.0}, 1.0);
  EXPECT_NEAR(p_wide, 0.5e-16, 1e-22);  // R^2 / (2 s^2) for a small disc near the mean
  EXPECT_GT(p_wide, 0.0);

  const Gaussian2 unit = isotropic({0.0, 0.0}, 1.0);
  EXPECT_EQ(discProbability(unit, {1e7, -1e7}, 1.0), 0.0);
  EXPECT_GE(discProbability(unit, {30.0, 0.0}, 1.0), 0.0);
  EXPECT_NEAR(discProbability(unit, {0.0, 0.0}, 1e9), 1.0, 0.0);

  Eigen::Matrix2d thin;
  thin << 1.0, 0.0, 0.0, 1e-16;  // 1e8:1 anisotropy
  const Gaussian2 line({0.0, 0.0}, thin);
  const double p_line = discProbability(line, {0.0, 0.0}, 0.5);
  EXPECT_NEAR(p_line, 1.0 - 2.0 * 0.30853753872598688, 1e-8);  // P(|x| <= 0.5), x ~ N(0, 1)
}

TEST(DiscProbability, GrowsWithTheRadius) {
  for (const auto& c : covnav::collision::typicalDiscCases(200, 21)) {
    const double p1 = discProbability(c.g, c.p, c.radius);
    const double p2 = discProbability(c.g, c.p, 1.2 * c.radius);
    EXPECT_GE(p2, p1 - 1e-12);
  }
}

TEST(DiscProbability, ZeroRadiusIsZero) {
  EXPECT_EQ(discProbability(isotropic({0, 0}, 1.0), {0, 0}, 0.0), 0.0);
  EXPECT_EQ(halfPlaneBound(isotropic({0, 0}, 1.0), {0, 0}, 0.0), 0.0);
  EXPECT_EQ(annulusBound(isotropic({0, 0}, 1.0), {0, 0}, 0.0), 0.0);
}

TEST(DiscProbability, BadInputNamesTheValue) {
  const Gaussian2 g = isotropic({0, 0}, 1.0);
  try {
    discProbability(g, {0, 0}, -0.5);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("-0.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(discProbability(g, {NAN, 0}, 1.0), Error);
  EXPECT_THROW(discProbability(g, {0, 0}, INFINITY), Error);
  EXPECT_THROW(halfPlaneBound(g, {0, INFINITY}, 1.0), Error);
  EXPECT_THROW(annulusBound(g, {0, 0}, NAN), Error);
  EXPECT_THROW(discProbabilityMonteCarlo(g, {0, 0}, 1.0, 0, 1), Error);
}

TEST(DiscProbability, MixtureIsTheWeightedSum) {
  const Gaussian2 a = isotropic({0, 0}, 0.5),
                  b = Gaussian2({2, 1}, covnav::collision::rotatedCovariance(1.0, 0.3, 0.4));
  const GaussianMixture2 m(std::vector<GaussianMixture2::Component>{{0.3, a}, {0.7, b}});
  const Eigen::Vector2d p(1.0, 0.5);
  EXPECT_NEAR(discProbability(m, p, 0.6),
              0.3 * discProbability(a, p, 0.6) + 0.7 * discProbability(b, p, 0.6), 1e-15);
}

TEST(DiscProbability, MonteCarloIsDeterministicForASeed) {
  const Gaussian2 g = isotropic({0, 0}, 1.0);
  const auto m1 = discProbabilityMonteCarlo(g, {1, 0}, 0.8, 5000, 9);
  const auto m2 = discProbabilityMonteCarlo(g, {1, 0}, 0.8, 5000, 9);
  const auto m3 = discProbabilityMonteCarlo(g, {1, 0}, 0.8, 5000, 10);
  EXPECT_EQ(m1.probability, m2.probability);
  EXPECT_NE(m1.probability, m3.probability);
  EXPECT_EQ(m1.samples, 5000u);
}
