#pragma once

#include <vector>

#include "covnav/core/agent_track.h"

namespace covnav::prediction {

/// What a predictor may see: every agent's track up to and including t0, nothing after.
/// Tracks may be partial (agents that appeared late have fewer samples); a track of a single
/// sample is allowed (the predictor must still predict it). Seconds and metres, world frame.
struct Observation {
  double t0_s = 0.0;       ///< the current time: the last instant any track may contain
  double dt_s = 0.4;       ///< the prediction step
  int horizon_steps = 12;  ///< number of future steps to predict
  std::vector<core::AgentTrack> agents;

  /// Throws covnav::Error when a track is empty, has a sample after t0, repeats an agent id, or
  /// when dt or the horizon is not positive.
  void validate() const;
};

}  // namespace covnav::prediction
