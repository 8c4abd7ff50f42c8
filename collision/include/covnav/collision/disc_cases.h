#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "covnav/core/gaussian2.h"

namespace covnav::collision {

/// One disc-vs-Gaussian problem: P(|x - p| <= radius) for x ~ g (metres, one frame).
struct DiscCase {
  core::Gaussian2 g;
  Eigen::Vector2d p;
  double radius = 0.0;
};

/// A covariance with standard deviations sigma_max >= sigma_min (m) rotated by theta (rad).
Eigen::Matrix2d rotatedCovariance(double sigma_max, double sigma_min, double theta);

/// The one seeded generator of pedestrian-like cases (the tests', the benchmarks' and the fixed
/// set of `covnav bench collision`, seed 20240605): sigma_max log-uniform in [0.1, 2] m,
/// anisotropy sigma_max / sigma_min uniform in [1, 10], orientation uniform, mean uniform in
/// [0, 10]^2 m, Mahalanobis distance of p uniform in [0, 6] in a uniform direction, R uniform in
/// [0.3, 1] m. std::mt19937_64 with 53-bit uniforms: the same cases on every platform.
std::vector<DiscCase> typicalDiscCases(int n, std::uint64_t seed);

/// Adversarial cases from the same kind of stream: sigma_max from 1e-4 to 1e3 m, anisotropy up
/// to 1e4:1, R from 1e-2 to 10 m; a third centred (p = mu), a third with p within +-4 sigma_min
/// of the disc boundary through mu, a third at a Mahalanobis distance up to 12.
std::vector<DiscCase> extremeDiscCases(int n, std::uint64_t seed);

}  // namespace covnav::collision
