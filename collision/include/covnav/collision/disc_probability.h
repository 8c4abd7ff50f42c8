#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "covnav/core/gaussian2.h"
#include "covnav/core/gaussian_mixture.h"

namespace covnav::collision {

/// Probability that a Gaussian point falls in a disc, P(|x - p| <= R) for x ~ N(mu, Sigma): the
/// collision probability of a robot disc at p with a pedestrian whose position is x, with
/// R = robot radius + pedestrian radius. Metres in the world frame. Derivations, accuracy and
/// measured speed: docs/collision.md. All functions are thread-safe and return values in [0, 1].
///
/// Every function throws covnav::Error when p is not finite or R is negative or not finite
/// (R = 0 gives 0). Gaussian2 already guarantees a finite mean and an SPD covariance.

/// How discProbability() computed its value (for diagnostics and the benchmark).
struct DiscProbabilityInfo {
  enum class Path {
    kTrivial,    ///< R = 0, or so far from / so deep inside the disc that P is 0 or 1 in double
    kTrapezoid,  ///< trapezoid rule over the ellipse angle in the whitened frame (the fast path)
    kAdaptive,   ///< adaptive Gauss-Kronrod over the minor axis (the robust fallback)
    kFlat,       ///< disc boundary flat at the scale of the covariance: half-plane limit
  };
  Path path = Path::kTrivial;
  int evaluations = 0;  ///< integrand evaluations
};

/// Exact probability, absolute error below 1e-9 (tested against closed forms and the reference
/// quadrature; 1e-6 is the contract) for any SPD covariance, tiny or huge, and any distance.
double discProbability(const core::Gaussian2& g, const Eigen::Vector2d& p_world, double radius_m,
                       DiscProbabilityInfo* info = nullptr);

/// The same for a mixture: the weighted sum over components.
double discProbability(const core::GaussianMixture2& m, const Eigen::Vector2d& p_world,
                       double radius_m);

/// High-precision reference: long double, globally adaptive Gauss-Kronrod over the whitened
/// minor-axis coordinate (tolerance 1e-15), a different quadrature and variable from the fast
/// path of discProbability(), which it checks. About 100x slower.
double discProbabilityReference(const core::Gaussian2& g, const Eigen::Vector2d& p_world,
                                double radius_m);

/// Linearized half-plane upper bound (Zhu & Alonso-Mora, "Chance-constrained collision avoidance
/// for MAVs in dynamic environments", RA-L 2019, as used in CC-MPC): the disc lies in the
/// half-plane {x : n.(x - p) >= -R}, n = (p - mu)/|p - mu|, so
/// P <= Phi((R - |p - mu|) / sqrt(n' Sigma n)). For p = mu any n gives a bound; the major
/// eigenvector gives the tightest, Phi(R / s1) (s1 the largest standard deviation).
double halfPlaneBound(const core::Gaussian2& g, const Eigen::Vector2d& p_world, double radius_m);

/// Mahalanobis annulus upper bound: every x in the disc has |x - mu|_Sigma in
/// [d - R/sqrt(lambda_min), d + R/sqrt(lambda_min)], d = |p - mu|_Sigma, so P is at most the
/// chi-square-2 mass of that range: exp(-lo^2/2) - exp(-hi^2/2), lo = max(0, d - rho).
double annulusBound(const core::Gaussian2& g, const Eigen::Vector2d& p_world, double radius_m);

/// A Monte Carlo estimate with its standard error, for sanity checks only.
struct MonteCarloEstimate {
  double probability = 0.0;  ///< fraction of samples inside the disc
  double std_error = 0.0;    ///< sqrt(p (1 - p) / samples)
  std::size_t samples = 0;   ///< number of samples drawn
};
/// Draws `samples` points from g with a generator seeded by `seed` (deterministic: the same
/// arguments give the same estimate). Throws covnav::Error when samples is 0.
MonteCarloEstimate discProbabilityMonteCarlo(const core::Gaussian2& g,
                                             const Eigen::Vector2d& p_world, double radius_m,
                                             std::size_t samples, std::uint64_t seed);

}  // namespace covnav::collision
