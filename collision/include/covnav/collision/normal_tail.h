#pragma once

namespace covnav::collision {

/// Mills ratio M(x) = Q(x) / phi(x) for x >= 0 (Q the standard normal upper tail, phi its
/// density), relative error below 1e-13: degree-7 Taylor polynomials on 1/16-wide intervals of
/// [0, 20] (coefficients from the exact recurrence M' = x M - 1, M^(k+1) = x M^(k) + k M^(k-1)),
/// an asymptotic series beyond. Error bound: docs/collision.md. Negative x is clamped to 0.
double millsRatio(double x);

/// Standard normal upper tail Q(x) = P(N(0, 1) > x) = phi(x) M(x), relative error below 1e-12
/// in both tails (0 below about 1e-308). NaN in, NaN out.
double normalUpperTail(double x);

/// Standard normal CDF Phi(x) = Q(-x).
inline double normalCdf(double x) { return normalUpperTail(-x); }

}  // namespace covnav::collision
