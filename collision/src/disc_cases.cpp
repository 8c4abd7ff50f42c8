#include "covnav/collision/disc_cases.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

namespace covnav::collision {

namespace {

/// Uniforms in [0, 1) from the top 53 bits of std::mt19937_64 (platform-independent, unlike
/// std::uniform_real_distribution).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : rng_(seed) {}
  double operator()() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace

Eigen::Matrix2d rotatedCovariance(double sigma_max, double sigma_min, double theta) {
  Eigen::Matrix2d rot;
  rot << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  Eigen::Matrix2d cov = rot *
                        Eigen::Vector2d(sigma_max * sigma_max, sigma_min * sigma_min).asDiagonal() *
                        rot.transpose();
  cov(1, 0) = cov(0, 1);
  return cov;
}

std::vector<DiscCase> typicalDiscCases(int n, std::uint64_t seed) {
  Uniform u(seed);
  std::vector<DiscCase> out;
  out.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) {
    const double s_max = 0.1 * std::pow(20.0, u());
    const double s_min = s_max / (1.0 + 9.0 * u());
    const Eigen::Matrix2d cov = rotatedCovariance(s_max, s_min, M_PI * u());
    const Eigen::Vector2d mu(10.0 * u(), 10.0 * u());
    const double d = 6.0 * u(), a = 2.0 * M_PI * u();
    const Eigen::Matrix2d l = cov.llt().matrixL();
    const Eigen::Vector2d p = mu + l * Eigen::Vector2d(d * std::cos(a), d * std::sin(a));
    out.push_back({core::Gaussian2(mu, cov), p, 0.3 + 0.7 * u()});
  }
  return out;
}

std::vector<DiscCase> extremeDiscCases(int n, std::uint64_t seed) {
  Uniform u(seed);
  std::vector<DiscCase> out;
  out.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (int i = 0; i < n; ++i) {
    const double s_max = 1e-4 * std::pow(1e7, u());
    const double s_min = s_max / std::pow(1e4, u());
    const Eigen::Matrix2d cov = rotatedCovariance(s_max, s_min, M_PI * u());
    const Eigen::Vector2d mu(10.0 * u(), 10.0 * u());
    const double radius = 1e-2 * std::pow(1e3, u());
    const double a = 2.0 * M_PI * u();
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    Eigen::Vector2d p;
    if (i % 3 == 0) {
      p = mu;
    } else if (i % 3 == 1) {
      p = mu + (radius + (u() - 0.5) * 8.0 * s_min) * dir;
    } else {
      const double d = 12.0 * u() * u();
      p = mu + Eigen::Matrix2d(cov.llt().matrixL()) * (d * dir);
    }
    out.push_back({core::Gaussian2(mu, cov), p, radius});
  }
  return out;
}

}  // namespace covnav::collision
