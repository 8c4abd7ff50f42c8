#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "covnav/collision/disc_cases.h"
#include "covnav/collision/disc_probability.h"
#include "polar_reference.h"

using covnav::core::Gaussian2;
using namespace covnav::collision;

namespace {

/// Smallest bound - exact over the cases (negative means the bound failed somewhere). The exact
/// probability comes from the polar reference (polar_reference.h), which shares no geometry code
/// with the collision module, on the pedestrian-like cases; on the extreme cases (anisotropy up
/// to 1e4) its adaptive quadrature takes about 0.1 s a case, so there it is discProbability
/// (itself checked against the polar reference in polar_reference_test.cpp).
template <typename Bound>
double minMargin(const std::vector<covnav::collision::DiscCase>& cases, Bound bound,
                 bool polar_reference = true) {
  double worst = 1.0;
  for (const auto& c : cases) {
    const double exact = polar_reference ? covnav::test::discProbabilityPolar(c.g, c.p, c.radius)
                                         : discProbability(c.g, c.p, c.radius);
    worst = std::min(worst, bound(c.g, c.p, c.radius) - exact);
  }
  return worst;
}

}  // namespace

TEST(HalfPlaneBound, NeverBelowExactOnTypicalAndExtremeCases) {
  // The reference is accurate to ~1e-12, so a margin above -1e-9 means the bound holds.
  EXPECT_GT(minMargin(covnav::collision::typicalDiscCases(250, 31), halfPlaneBound), -1e-9);
  EXPECT_GT(minMargin(covnav::collision::extremeDiscCases(3000, 32), halfPlaneBound, false), -1e-8);
}

TEST(AnnulusBound, NeverBelowExactOnTypicalAndExtremeCases) {
  EXPECT_GT(minMargin(covnav::collision::typicalDiscCases(250, 33), annulusBound), -1e-9);
  EXPECT_GT(minMargin(covnav::collision::extremeDiscCases(3000, 34), annulusBound, false), -1e-8);
}

TEST(HalfPlaneBound, MatchesTheClosedFormAndIsExactForAFlatBoundary) {
  const Gaussian2 g({1.0, 2.0}, covnav::collision::rotatedCovariance(0.8, 0.3, 0.6));
  const Eigen::Vector2d p(3.0, 2.5);
  const Eigen::Vector2d n = (p - g.mean()).normalized();
  const double sigma_n = std::sqrt(n.dot(g.cov() * n));
  const double dist = (p - g.mean()).norm();
  EXPECT_NEAR(halfPlaneBound(g, p, 0.6), 0.5 * std::erfc((dist - 0.6) / sigma_n / std::sqrt(2.0)),
              1e-14);
  // A huge disc whose boundary passes 1 sigma from the mean: the half-plane is (almost) the disc.
  const Gaussian2 small({0.0, 0.0}, 1e-6 * Eigen::Matrix2d::Identity());
  const Eigen::Vector2d far(1000.0 + 1e-3, 0.0);
  EXPECT_NEAR(halfPlaneBound(small, far, 1000.0), discProbability(small, far, 1000.0), 1e-6);
  EXPECT_NEAR(halfPlaneBound(small, far, 1000.0), 0.15865525393145707, 1e-6);
}

TEST(HalfPlaneBound, AtTheMeanUsesTheMajorAxis) {
  const Gaussian2 g({0.0, 0.0}, covnav::collision::rotatedCovariance(2.0, 0.5, 0.3));
  // Phi(R / sigma_max), the tightest direction at the mean (the minor axis would give Phi(1)).
  const double bound = halfPlaneBound(g, {0.0, 0.0}, 0.5);
  EXPECT_NEAR(bound, 0.5 * std::erfc(-0.25 / std::sqrt(2.0)), 1e-12);
  // Still a bound, and no looser than along any other direction.
  EXPECT_GE(bound, covnav::test::discProbabilityPolar(g, {0.0, 0.0}, 0.5));
  for (double a = 0.0; a < M_PI; a += 0.1) {
    const Eigen::Vector2d n(std::cos(a), std::sin(a));
    EXPECT_LE(bound,
              0.5 * std::erfc(-0.5 / std::sqrt(n.dot(g.cov() * n)) / std::sqrt(2.0)) + 1e-15);
  }
}

TEST(AnnulusBound, MatchesTheChiSquareRingMass) {
  const Gaussian2 g({0.0, 0.0}, covnav::collision::rotatedCovariance(1.0, 0.5, 0.0));
  const Eigen::Vector2d p(3.0, 0.0);  // Mahalanobis distance 3
  const double rho = 0.4 / 0.5;       // R / sqrt(lambda_min)
  const double lo = 3.0 - rho, hi = 3.0 + rho;
  EXPECT_NEAR(annulusBound(g, p, 0.4), std::exp(-lo * lo / 2) - std::exp(-hi * hi / 2), 1e-14);
  // Inside the annulus' hole: the full disc of Mahalanobis radius d + rho.
  EXPECT_NEAR(annulusBound(g, {0.2, 0.0}, 0.4), 1.0 - std::exp(-std::pow(0.2 + rho, 2) / 2), 1e-14);
}

TEST(Bounds, TightnessIsReportedOnTheRiskRange) {
  // Tightness bound / exact for exact P in [1e-4, 0.1]: at least 1, and the half-plane bound is
  // the tighter one on the typical cases (it uses the direction, the annulus only a ring).
  std::vector<double> hp, an;
  for (const auto& c : covnav::collision::typicalDiscCases(600, 35)) {
    const double p = covnav::test::discProbabilityPolar(c.g, c.p, c.radius);
    if (p < 1e-4 || p > 0.1) continue;
    hp.push_back(halfPlaneBound(c.g, c.p, c.radius) / p);
    an.push_back(annulusBound(c.g, c.p, c.radius) / p);
  }
  ASSERT_GT(hp.size(), 100u);
  std::sort(hp.begin(), hp.end());
  std::sort(an.begin(), an.end());
  EXPECT_GE(hp.front(), 1.0 - 1e-6);
  EXPECT_GE(an.front(), 1.0 - 1e-6);
  EXPECT_LT(hp[hp.size() / 2], an[an.size() / 2]);
}
