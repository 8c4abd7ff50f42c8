#include "covnav/collision/normal_tail.h"

#include <array>
#include <cmath>

namespace covnav::collision {

namespace {

constexpr double kStep = 1.0 / 16.0;
constexpr double kTableMax = 20.0;
constexpr int kIntervals = 320;  // [0, 20] in steps of 1/16
constexpr int kDegree = 7;
constexpr double kInvSqrt2Pi = 0.398942280401432677939946059934381868;

/// Degree-7 Taylor coefficients of M about each interval's centre, computed in long double
/// (where erfc does not underflow) with the exact derivative recurrence
/// M' = x M - 1, M^(k+1) = x M^(k) + k M^(k-1).
struct MillsTable {
  std::array<std::array<double, kDegree + 1>, kIntervals> c{};
  MillsTable() {
    const long double sqrt2 = std::sqrt(2.0L);
    const long double sqrt2pi = std::sqrt(2.0L * 3.14159265358979323846264L);
    for (int i = 0; i < kIntervals; ++i) {
      const long double x = (static_cast<long double>(i) + 0.5L) * kStep;
      long double d[kDegree + 1];
      d[0] = 0.5L * std::erfc(x / sqrt2) * sqrt2pi * std::exp(0.5L * x * x);
      d[1] = x * d[0] - 1.0L;
      for (int k = 1; k < kDegree; ++k) d[k + 1] = x * d[k] + k * d[k - 1];
      long double factorial = 1.0L;
      for (int k = 0; k <= kDegree; ++k) {
        if (k > 0) factorial *= k;
        c[i][k] = static_cast<double>(d[k] / factorial);
      }
    }
  }
};

const MillsTable& table() {
  static const MillsTable t;
  return t;
}

}  // namespace

double millsRatio(double x) {
  if (!(x > 0.0)) return x == x ? 1.2533141373155002512 : x;  // M(0) = sqrt(pi/2); NaN passes
  if (x >= kTableMax) {
    // Asymptotic series; the omitted term bounds the error: 2027025 / x^16 < 3e-15 for x >= 20.
    const double r = 1.0 / (x * x);
    const double s =
        1.0 -
        r * (1.0 -
             r * (3.0 - r * (15.0 - r * (105.0 - r * (945.0 - r * (10395.0 - r * 135135.0))))));
    return s / x;
  }
  const int i = static_cast<int>(x * (1.0 / kStep));
  const double dx = x - (i + 0.5) * kStep;
  const auto& c = table().c[i];
  return c[0] +
         dx * (c[1] +
               dx * (c[2] + dx * (c[3] + dx * (c[4] + dx * (c[5] + dx * (c[6] + dx * c[7]))))));
}

double normalUpperTail(double x) {
  if (x != x) return x;
  if (x >= 0.0) {
    if (x > 38.5) return 0.0;  // below the smallest normal double
    return kInvSqrt2Pi * std::exp(-0.5 * x * x) * millsRatio(x);
  }
  if (x < -8.5) return 1.0;  // Q(8.5) < 1e-17: 1 - that is 1 in double
  return 1.0 - kInvSqrt2Pi * std::exp(-0.5 * x * x) * millsRatio(-x);
}

}  // namespace covnav::collision
