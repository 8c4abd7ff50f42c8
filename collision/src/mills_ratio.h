#pragma once

// The Mills-ratio table of normal_tail.cpp for inline use in the quadrature loops.

namespace covnav::collision::detail {

constexpr double kMillsStep = 1.0 / 16.0;
constexpr double kMillsMax = 20.0;
constexpr int kMillsIntervals = 320;  // [0, 20] in steps of 1/16
constexpr int kMillsDegree = 7;

/// Degree-7 Taylor coefficients of M(x) = Q(x) / phi(x) about the centre of each 1/16-wide
/// interval of [0, 20], 8 per interval, contiguous (built on first use, thread-safe).
const double* millsTable();

/// M(x) for x > 0 from `table` = millsTable() (hoisted out of loops by the caller).
inline double millsRatioFast(const double* table, double x) {
  if (x >= kMillsMax) {
    // Asymptotic series; the omitted term bounds the error: 2027025 / x^16 < 3e-15 for x >= 20.
    const double r = 1.0 / (x * x);
    const double s =
        1.0 -
        r * (1.0 -
             r * (3.0 - r * (15.0 - r * (105.0 - r * (945.0 - r * (10395.0 - r * 135135.0))))));
    return s / x;
  }
  const int i = static_cast<int>(x * (1.0 / kMillsStep));
  const double dx = x - (i + 0.5) * kMillsStep;
  const double* c = table + (kMillsDegree + 1) * i;
  // Estrin's scheme: shorter dependency chains than Horner.
  const double dx2 = dx * dx, dx4 = dx2 * dx2;
  const double p01 = c[0] + dx * c[1], p23 = c[2] + dx * c[3];
  const double p45 = c[4] + dx * c[5], p67 = c[6] + dx * c[7];
  return (p01 + dx2 * p23) + dx4 * (p45 + dx2 * p67);
}

}  // namespace covnav::collision::detail
