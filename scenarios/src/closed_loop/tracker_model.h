#pragma once
// The people tracker of a closed-loop episode (private to covnav::scenarios).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/scenarios/tracker_options.h"

namespace covnav::scenarios::detail {

/// What a tracker reports of the true tracks (TrackerOptions): each detection (a person in a
/// frame of the crowd) is missed with probability dropout, unseen beyond range_m of the robot,
/// displaced by noise (white per detection plus a slowly varying bias per person) and reaches
/// the loop latency_ms after it was made, stamped with the time it was made; ghosts are short
/// false tracks near the robot. Noise and misses are functions of (seed, person, frame time), so
/// the tracker reports a detection the same way in every cycle that sees it; ghosts are drawn as
/// the cycles pass. One per episode; deterministic for a seed.
class TrackerModel final {
 public:
  /// Where the robot is at a time (the episode's start position before it).
  using RobotAt = std::function<Eigen::Vector2d(double t_s)>;
  /// `frame_s`: the crowd's time step (ghosts are sampled at it).
  TrackerModel(const TrackerOptions& options, std::uint64_t seed, double frame_s);
  /// The tracks the loop gets at t from the true tracks (samples at or before t).
  std::vector<core::AgentTrack> observe(const std::vector<core::AgentTrack>& truth, double t_s,
                                        const RobotAt& robot_at);
  /// How much more history the true tracks must reach back (the latency), seconds.
  double extraHistoryS() const { return options_.latency_ms * 1e-3; }

 private:
  struct Ghost {
    int id;
    double t0_s;
    Eigen::Vector2d p0_m, v_mps;
  };
  TrackerOptions options_;
  std::uint64_t seed_;
  double frame_s_;
  std::vector<Ghost> ghosts_;
  double ghosts_until_s_ = 0.0;  ///< ghosts are drawn up to this time
  bool started_ = false;
  int next_ghost_id_ = -1000000;
};

}  // namespace covnav::scenarios::detail
