#include "covnav/core/quantile.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "covnav/core/error.h"

namespace covnav::core {

double quantile(std::vector<double> values, double q, QuantileRule rule) {
  if (values.empty()) throw Error("quantile of an empty set");
  if (!(q >= 0.0 && q <= 1.0))
    throw Error("quantile: q = " + std::to_string(q) + " is not in [0, 1]");
  if (std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); }))
    throw Error("quantile: a value is NaN");
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  if (rule == QuantileRule::kNearestRank) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(n)));
    return values[std::min(n - 1, rank == 0 ? 0 : rank - 1)];
  }
  const double pos = q * static_cast<double>(n - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, n - 1);
  const double frac = pos - static_cast<double>(lo);
  if (frac == 0.0) return values[lo];  // exact at an order statistic, also for an infinite one
  return values[lo] * (1.0 - frac) + values[hi] * frac;
}

}  // namespace covnav::core
