#pragma once

#include <Eigen/Core>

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
double sharedDrawDifference(const Eigen::Vector2d& mu, const Eigen::Matrix2d& cov,
                            const Capsule& a, const Eigen::Vector2d& mu_prev,
                            const Eigen::Matrix2d& cov_prev, const Capsule& b, double tolerance);

}  // namespace covnav::collision
