#pragma once

#include <vector>

namespace covnav::core {

/// Which order statistic a quantile names.
enum class QuantileRule {
  /// Linear interpolation between the order statistics around position q (n - 1), counted from 0
  /// (Hyndman and Fan's type 7, the default of R and NumPy): the metrics' medians and intervals.
  kLinear,
  /// The smallest value with at least q n of the values at or below it, the ceil(q n)-th order
  /// statistic (type 1): a latency p95 that is one of the measured cycles.
  kNearestRank,
};

/// The q-quantile of values, q in [0, 1], by the rule; the vector is copied and sorted. Infinite
/// values take part as their order places them (a run that never finished counts as infinitely
/// slow). Throws covnav::Error for an empty set, a q outside [0, 1] and a NaN value, so every
/// caller decides what an empty set means for it. The one quantile of the library.
double quantile(std::vector<double> values, double q, QuantileRule rule);

}  // namespace covnav::core
