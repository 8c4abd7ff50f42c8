#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "covnav/collision/batch_risk.h"

namespace covnav::scenarios {

/// Evaluations per second of one method.
struct CollisionBenchRate {
  double cpu_per_s = 0.0;   ///< per second of this thread's CPU time
  double wall_per_s = 0.0;  ///< per second of wall-clock time
};

/// One upper bound of the disc probability against the reference quadrature.
struct CollisionBenchBound {
  std::string name;               ///< "halfplane" or "annulus"
  double min_margin = 1.0;        ///< min over cases of bound - reference (>= 0 for a bound)
  double min_ratio = 1e300;       ///< min of bound / reference over cases with reference > 1e-12
  double median_tightness = 0.0;  ///< median bound / reference over reference in [1e-4, 0.1]
  CollisionBenchRate rate;
};

/// The batch API on one instruction set: exact (screening off, then screened by both bounds at
/// screen_below) and the two bounds.
struct CollisionBenchBatch {
  core::Isa isa = core::Isa::kAuto;
  CollisionBenchRate exact, screened, halfplane, annulus;
  double max_err = 0.0, screened_max_overestimate = 0.0;
  collision::BatchInfo info, screened_info;
};

/// What `covnav bench collision` measures on collision::typicalDiscCases(cases, seed).
struct CollisionBenchReport {
  std::size_t cases = 0;
  std::uint64_t seed = 0;
  double screen_below = 0.0;
  double max_err_exact = 0.0;  ///< max |discProbability - reference|
  CollisionBenchRate exact, reference;
  std::vector<CollisionBenchBound> bounds;  ///< halfplane, annulus
  /// The active instruction set first, then every other one the CPU has.
  std::vector<CollisionBenchBatch> batch;
  std::map<std::string, int> exact_paths;   ///< trapezoid, adaptive, flat, trivial: cases each
  double mean_integrand_evaluations = 0.0;  ///< of the exact method, per case
  std::size_t tightness_cases = 0;          ///< cases with reference in [1e-4, 0.1]
};

/// Times the exact disc probability, its two bounds, the reference quadrature and the batch API
/// on every instruction set, each for at least min_seconds of this thread's CPU time (the
/// reference a fifth of it), on the fixed seeded set of 10,000 cases; progress lines go to
/// stderr when `progress`. Throws covnav::Error for min_seconds <= 0.
CollisionBenchReport runCollisionBenchmark(double min_seconds, bool progress = true);

/// The report as JSON (the keys of docs/results.md's collision benchmark).
std::string collisionBenchJson(const CollisionBenchReport& report);

}  // namespace covnav::scenarios
