#pragma once

// Seeded random disc-vs-Gaussian cases shared by the collision tests.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "covnav/core/gaussian2.h"

namespace covnav::test {

struct DiscCase {
  core::Gaussian2 g;
  Eigen::Vector2d p;
  double radius;
};

/// A covariance with standard deviations sigma_max >= sigma_min rotated by theta.
inline Eigen::Matrix2d rotatedCov(double sigma_max, double sigma_min, double theta) {
  Eigen::Matrix2d rot;
  rot << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  Eigen::Matrix2d cov = rot *
                        Eigen::Vector2d(sigma_max * sigma_max, sigma_min * sigma_min).asDiagonal() *
                        rot.transpose();
  cov(1, 0) = cov(0, 1);
  return cov;
}

/// Pedestrian-like cases: sigma_max log-uniform in [0.1, 2] m, anisotropy up to 10:1, Mahalanobis
/// distance of p uniform in [0, 6], R uniform in [0.3, 1] m.
inline std::vector<DiscCase> typicalCases(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<DiscCase> out;
  for (int i = 0; i < n; ++i) {
    const double s_max = 0.1 * std::pow(20.0, u(rng)), s_min = s_max / (1.0 + 9.0 * u(rng));
    const Eigen::Matrix2d cov = rotatedCov(s_max, s_min, M_PI * u(rng));
    const Eigen::Vector2d mu(10.0 * u(rng), 10.0 * u(rng));
    const double d = 6.0 * u(rng), a = 2.0 * M_PI * u(rng);
    const Eigen::Matrix2d l = cov.llt().matrixL();
    out.push_back({core::Gaussian2(mu, cov),
                   mu + l * Eigen::Vector2d(d * std::cos(a), d * std::sin(a)), 0.3 + 0.7 * u(rng)});
  }
  return out;
}

/// Adversarial cases: sigma from 1e-4 to 1e3 m, anisotropy up to 1e4:1, R from 1e-2 to 10 m,
/// a third centred, a third with p within +-4 sigma_min of the disc boundary through mu.
inline std::vector<DiscCase> extremeCases(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<DiscCase> out;
  for (int i = 0; i < n; ++i) {
    const double s_max = 1e-4 * std::pow(1e7, u(rng)), s_min = s_max / std::pow(1e4, u(rng));
    const Eigen::Matrix2d cov = rotatedCov(s_max, s_min, M_PI * u(rng));
    const Eigen::Vector2d mu(10.0 * u(rng), 10.0 * u(rng));
    const double radius = 1e-2 * std::pow(1e3, u(rng));
    const double a = 2.0 * M_PI * u(rng);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    Eigen::Vector2d p;
    if (i % 3 == 0) {
      p = mu;
    } else if (i % 3 == 1) {
      p = mu + (radius + (u(rng) - 0.5) * 8.0 * s_min) * dir;
    } else {
      const double d = 12.0 * u(rng) * u(rng);
      p = mu + Eigen::Matrix2d(cov.llt().matrixL()) * (d * dir);
    }
    out.push_back({core::Gaussian2(mu, cov), p, radius});
  }
  return out;
}

}  // namespace covnav::test
