#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace covnav::collision {

/// The shared-draw model of one agent over time: its position at time t is x(t) = mu(t) + L(t) e
/// with L(t) the Cholesky factor of Sigma(t) and one standard normal e for the whole horizon (the
/// error persists: a walker who keeps a wrong speed or heading). Under it the events "the robot
/// meets the agent during interval k" are strongly correlated, and the chain bound
///   P(A_1 or A_2 or ... or A_n) <= P(A_1) + sum_k P(A_k and not A_k-1)
/// (true for any law) is far below Boole's sum when the robot stays near the agent.

/// A capsule: the points within radius_m of the segment [a_m, b_m] (a disc when a_m == b_m).
struct Capsule {
  Eigen::Vector2d a_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d b_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
};

/// P(A and not B) under the shared-draw model: A = {mu + L e in a}, B = {mu_prev + L_prev e in
/// b}, L and L_prev the Cholesky factors of cov and cov_prev, e one standard normal. With
/// b.radius_m < 0 there is no B: P(A). Metres.
///
/// Computed by adaptive Gauss-Kronrod over the direction in polar coordinates about mu (only the
/// directions that meet the capsule, with a sine substitution for the tangent rays), the radial
/// integral in closed form; the returned value includes the quadrature's error estimate, so it
/// is an upper bound up to that estimate's reliability (measured in tests/collision against an
/// independent reference and Monte Carlo; docs/planner.md). `tolerance` is absolute.
/// Thread-safe. Returns -1 when a covariance is not positive definite.
double sharedDrawDifference(const Eigen::Vector2d& mu, const Eigen::Matrix2d& cov, const Capsule& a,
                            const Eigen::Vector2d& mu_prev, const Eigen::Matrix2d& cov_prev,
                            const Capsule& b, double tolerance);

/// One member of a scale family of Gaussians about one mean: covariance scale * cov (and, in
/// the chain, scale * cov_prev about mu_prev), weighted by weight.
struct ScaleComponent {
  double scale = 1.0;   ///< > 0
  double weight = 1.0;  ///< >= 0
};

/// sum_j weight_j P_j(A and not B) for the scale family `members` (n of them) of (cov, cov_prev):
/// member j draws x = mu + sqrt(scale_j) L e (before: mu_prev + sqrt(scale_j) L_prev e). All
/// members see the same rays (the map from now to before, L_prev L^-1, does not depend on the
/// scale), so one quadrature over the direction serves the whole family, the radial integral of
/// each member in closed form: a Gaussian scale mixture (covnet_gsm) costs about one member's
/// quadrature instead of n. The quadrature stops when its error estimate is below
/// max(tolerance, relative_tolerance * value) (the weighted sum's), and the returned value
/// includes that estimate, as sharedDrawDifference's does, which is the case n = 1, scale 1,
/// weight 1, relative_tolerance 0. Returns -1 when a covariance is not positive definite, there
/// is no member, a scale is not finite and > 0, a weight not finite and >= 0, or the relative
/// tolerance not finite and >= 0.
double sharedDrawDifferenceScaled(const Eigen::Vector2d& mu, const Eigen::Matrix2d& cov,
                                  const Capsule& a, const Eigen::Vector2d& mu_prev,
                                  const Eigen::Matrix2d& cov_prev, const Capsule& b,
                                  const ScaleComponent* members, std::size_t n, double tolerance,
                                  double relative_tolerance = 0.0);

}  // namespace covnav::collision
