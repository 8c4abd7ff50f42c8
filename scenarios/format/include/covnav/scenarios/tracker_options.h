#pragma once

#include <string>

namespace covnav::scenarios {

/// A people tracker between the crowd and the closed loop (docs/closed_loop.md, "Through a
/// tracker"): what the robot's predictor sees instead of the replayed positions. Every field 0
/// (the default) is the perfect tracker of the earlier results: every person, exact, at once.
/// Metres, seconds.
struct TrackerOptions {
  static constexpr double kMaxNoiseM = 2.0;
  static constexpr double kMaxLatencyMs = 2000.0;
  static constexpr double kMaxRangeM = 1000.0;
  static constexpr double kMaxGhostsPerS = 20.0;
  /// Position noise sigma per axis: half the variance white (per detection), half a bias that
  /// varies slowly (per person, over about 10 s).
  double noise_m = 0.0;
  double dropout = 0.0;     ///< probability that one detection (a person in a frame) is missed
  double latency_ms = 0.0;  ///< a detection reaches the loop this long after it was made
  double range_m = 0.0;     ///< people farther than this from the robot are not seen; 0: all
  /// False tracks near the robot (1 to 4 m away, 1.2 s long, walking up to 1 m/s), per second.
  double ghosts_per_s = 0.0;
  /// What the robot does about the noise: > 0 inflates every predicted covariance by a tracker
  /// noise of this sigma (navigation::NavigationLoopOptions::track_noise_m). 0: nothing.
  double inflate_m = 0.0;
  /// True when any of the above is on.
  bool active() const;
  /// Empty when usable, else what is wrong (naming the field's scenario key).
  std::string validate() const;
  /// What an episode records: "" for the perfect tracker, else e.g. "noise 0.1 m, dropout 0.3".
  std::string describe() const;
};

}  // namespace covnav::scenarios
