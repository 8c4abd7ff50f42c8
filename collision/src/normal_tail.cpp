#include "covnav/collision/normal_tail.h"

#include "mills_ratio.h"

#include <array>
#include <cmath>

namespace covnav::collision {

namespace {

constexpr double kInvSqrt2Pi = 0.398942280401432677939946059934381868;

/// Taylor coefficients of M about each interval's centre, computed in long double (where erfc
/// does not underflow) with the exact derivative recurrence
/// M' = x M - 1, M^(k+1) = x M^(k) + k M^(k-1).
struct MillsTable {
  std::array<double, detail::kMillsIntervals*(detail::kMillsDegree + 1)> c{};
  MillsTable() {
    constexpr int kDegree = detail::kMillsDegree;
    const long double sqrt2 = std::sqrt(2.0L);
    const long double sqrt2pi = std::sqrt(2.0L * 3.14159265358979323846264L);
    for (int i = 0; i < detail::kMillsIntervals; ++i) {
      const long double x = (static_cast<long double>(i) + 0.5L) * detail::kMillsStep;
      long double d[kDegree + 1];
      d[0] = 0.5L * std::erfc(x / sqrt2) * sqrt2pi * std::exp(0.5L * x * x);
      d[1] = x * d[0] - 1.0L;
      for (int k = 1; k < kDegree; ++k) d[k + 1] = x * d[k] + k * d[k - 1];
      long double factorial = 1.0L;
      for (int k = 0; k <= kDegree; ++k) {
        if (k > 0) factorial *= k;
        c[static_cast<std::size_t>(i * (kDegree + 1) + k)] = static_cast<double>(d[k] / factorial);
      }
    }
  }
};

}  // namespace

const double* detail::millsTable() {
  static const MillsTable t;
  return t.c.data();
}

double millsRatio(double x) {
  if (!(x > 0.0)) return x == x ? 1.2533141373155002512 : x;  // M(0) = sqrt(pi/2); NaN passes
  return detail::millsRatioFast(detail::millsTable(), x);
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
