// The second reference for the disc probability (polar_reference.h: world-frame polar quadrature
// with a Cholesky factor, no code shared with the collision module) against closed forms, and the
// fast path and the Gauss-Kronrod reference against it.
#include "polar_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "covnav/collision/disc_cases.h"
#include "covnav/collision/disc_probability.h"

using covnav::core::Gaussian2;
using covnav::test::discProbabilityPolar;

TEST(PolarReference, MatchesTheClosedFormsItCanBeCheckedAgainst) {
  // Centred isotropic: 1 - exp(-R^2 / 2 s^2).
  for (double s : {0.05, 0.3, 1.0, 4.0}) {
    for (double r : {0.1, 0.5, 1.0, 3.0}) {
      const Gaussian2 g({2.0, -1.0}, s * s * Eigen::Matrix2d::Identity());
      EXPECT_NEAR(discProbabilityPolar(g, {2.0, -1.0}, r), -std::expm1(-r * r / (2 * s * s)), 1e-13)
          << s << " " << r;
    }
  }
  // A flat boundary far from a tiny Gaussian: the half-plane mass Q(d / s_n).
  const Gaussian2 g({0.0, 0.0}, covnav::collision::rotatedCovariance(0.02, 0.01, 0.7));
  const Eigen::Vector2d n(std::cos(0.3), std::sin(0.3));
  const double s_n = std::sqrt(n.dot(g.cov() * n));
  const double R = 200.0;
  const Eigen::Vector2d p = (R + 1.5 * s_n) * n;  // boundary 1.5 s_n beyond the mean
  EXPECT_NEAR(discProbabilityPolar(g, p, R), 0.5 * std::erfc(1.5 / std::sqrt(2.0)),
              1e-5);  // the disc's curvature at R = 200 m leaves a few 1e-6
}

TEST(PolarReference, AgreesWithTheFastPathOnSeededRotatedAnisotropicCases) {
  // 2000 pedestrian-like cases (random rotation, anisotropy up to 10:1, p within 6 sigma).
  const auto cases = covnav::collision::typicalDiscCases(2000, 71);
  double worst_fast = 0.0, worst_gk = 0.0;
  int anisotropic = 0;
  for (const auto& c : cases) {
    const double ref = discProbabilityPolar(c.g, c.p, c.radius);
    worst_fast = std::max(worst_fast,
                          std::abs(covnav::collision::discProbability(c.g, c.p, c.radius) - ref));
    worst_gk = std::max(
        worst_gk, std::abs(covnav::collision::discProbabilityReference(c.g, c.p, c.radius) - ref));
    const Eigen::Matrix2d& s = c.g.cov();
    anisotropic += std::abs(s(0, 1)) > 1e-3 * s.trace();
  }
  EXPECT_GT(anisotropic, 1900);  // the cases are rotated, not axis-aligned
  EXPECT_LT(worst_fast, 1e-9);
  EXPECT_LT(worst_gk, 1e-12);
}
