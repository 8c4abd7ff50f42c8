#include <gtest/gtest.h>

#include <cmath>

#include "covnav/core/error.h"
#include "covnav/core/gaussian2.h"
#include "covnav/core/gaussian_mixture.h"
#include "covnav/core/predicted_trajectory.h"

using covnav::Error;
using covnav::core::Gaussian2;
using covnav::core::GaussianMixture2;
using Components = std::vector<GaussianMixture2::Component>;

TEST(Gaussian2, RejectsNonSpdAndNonFinite) {
  Eigen::Matrix2d bad;
  bad << 1.0, 2.0, 2.0, 1.0;  // indefinite
  EXPECT_THROW(Gaussian2({0, 0}, bad), Error);
  bad << 1.0, 0.0, 0.0, 0.0;  // singular
  EXPECT_THROW(Gaussian2({0, 0}, bad), Error);
  bad << 1.0, 0.1, 0.3, 1.0;  // asymmetric
  EXPECT_THROW(Gaussian2({0, 0}, bad), Error);
  bad << NAN, 0.0, 0.0, 1.0;
  EXPECT_THROW(Gaussian2({0, 0}, bad), Error);
  EXPECT_THROW(Gaussian2({NAN, 0}, Eigen::Matrix2d::Identity()), Error);
  EXPECT_THROW(Gaussian2::fromSigmaRho({0, 0}, 1.0, 1.0, 1.0), Error);
  EXPECT_THROW(Gaussian2::fromSigmaRho({0, 0}, -1.0, 1.0, 0.0), Error);
}

TEST(Gaussian2, MessageNamesTheProblem) {
  Eigen::Matrix2d bad;
  bad << -1.0, 0.0, 0.0, 1.0;
  try {
    Gaussian2({0, 0}, bad);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos);
  }
}

TEST(Gaussian2, MahalanobisAndDensityByHand) {
  // Sigma = [[4, 0], [0, 1]]: point (2, 1) from the origin has d^2 = 4/4 + 1/1 = 2.
  Eigen::Matrix2d cov;
  cov << 4.0, 0.0, 0.0, 1.0;
  const Gaussian2 g({0, 0}, cov);
  EXPECT_NEAR(g.mahalanobisSq({2, 1}), 2.0, 1e-12);
  EXPECT_NEAR(g.sqrtDet(), 2.0, 1e-12);
  EXPECT_NEAR(g.logPdf({2, 1}), -1.0 - std::log(2.0) - std::log(2 * M_PI), 1e-12);
  // Correlated: sigma 1, 2, rho 0.5 -> Sigma = [[1, 1], [1, 4]], inverse [[4, -1], [-1, 1]] / 3.
  const auto c = Gaussian2::fromSigmaRho({1, 1}, 1.0, 2.0, 0.5);
  EXPECT_NEAR(c.cov()(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(c.mahalanobisSq({2, 1}), 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(c.mahalanobisSq({1, 2}), 1.0 / 3.0, 1e-12);
}

TEST(GaussianMixture2, ValidatesWeightsAndPicksTop) {
  const Gaussian2 a({0, 0}, Eigen::Matrix2d::Identity());
  const Gaussian2 b({3, 0}, 4.0 * Eigen::Matrix2d::Identity());
  EXPECT_THROW(GaussianMixture2(std::vector<GaussianMixture2::Component>{}), Error);
  EXPECT_THROW(GaussianMixture2(Components{{0.5, a}, {0.6, b}}), Error);
  EXPECT_THROW(GaussianMixture2(Components{{1.0, a}, {0.0, b}}), Error);
  const GaussianMixture2 m(Components{{0.3, a}, {0.7, b}});
  EXPECT_DOUBLE_EQ(m.top().mean().x(), 3.0);
  const Eigen::Vector2d p(1.0, 0.5);
  const double expected = std::log(0.3 * std::exp(a.logPdf(p)) + 0.7 * std::exp(b.logPdf(p)));
  EXPECT_NEAR(m.logPdf(p), expected, 1e-12);
  EXPECT_NEAR(m.mean().x(), 0.7 * 3.0, 1e-12);
  // Far from both components the log-sum-exp stays finite.
  EXPECT_TRUE(std::isfinite(m.logPdf({1e4, 1e4})));
}

TEST(PredictedTrajectory, StepTimes) {
  covnav::core::PredictedTrajectory t;
  t.t0_s = 2.8;
  t.dt_s = 0.4;
  EXPECT_NEAR(t.timeOf(0), 3.2, 1e-12);
  EXPECT_NEAR(t.timeOf(11), 7.6, 1e-12);
}
