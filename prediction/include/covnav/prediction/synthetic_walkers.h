#pragma once

#include <cstdint>

#include "covnav/prediction/dataset.h"
#include "covnav/prediction/observation.h"

namespace covnav::prediction {

/// The one seeded synthetic crowd of tracks for tests, benchmarks and `covnav bench predict` (no
/// dataset needed): walkers placed uniformly in an area_m x area_m square, each at a constant
/// speed uniform in [speed_min_mps, speed_max_mps] with a uniform heading that turns at a
/// constant rate uniform in [-turn_rad_per_s / 2, turn_rad_per_s / 2], positions sampled every
/// dt_s with uniform noise of total width noise_m per axis. std::mt19937_64 with 53-bit uniforms:
/// the same crowd on every platform.
struct SyntheticWalkersOptions {
  int agents = 10;
  std::uint64_t seed = 1;
  double area_m = 15.0;
  double speed_min_mps = 0.8, speed_max_mps = 1.6;
  double turn_rad_per_s = 0.2;
  double noise_m = 0.01;
  double dt_s = 0.4;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// Every walker observed over obs_len steps ending at t0_s (its position at t0 uniform in the
/// square), to be predicted over horizon_steps steps of dt_s: the scene of `covnav bench
/// predict`. Throws covnav::Error for invalid options.
Observation syntheticObservation(const SyntheticWalkersOptions& options, double t0_s = 100.0,
                                 int obs_len = 8, int horizon_steps = 12);

/// A recording of `frames` frames (frame ids 0, 10, 20, ... at dt_s; DatasetFormat's grid) in
/// which walker i (starting uniform in the square) enters i % 4 frames late and leaves
/// 3 * (i % 3) frames early: windows see agents arrive and leave. Throws covnav::Error for
/// invalid options or fewer than 8 frames.
RecordedScene syntheticRecording(const SyntheticWalkersOptions& options, int frames = 40);

}  // namespace covnav::prediction
