#pragma once

#include <string>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/prediction/observation.h"

namespace covnav::prediction {

/// The observation grid every predictor is trained for: t0, t0 - dt, ..., t0 - (obs_len - 1) dt.
struct GridOptions {
  double dt_s = 0.4;       ///< grid step (the models' step)
  int obs_len = 8;         ///< grid times kept per agent, the last one t0
  int horizon_steps = 12;  ///< Observation::horizon_steps of the result
  /// Samples further apart than this are not interpolated between (the grid times in the gap
  /// stay empty, as in a recording with a missed detection).
  double max_gap_s = 1.2;
  /// Empty when valid, else what is wrong.
  std::string validate() const;
};

/// One track on the grid ending at t0 (docs/predictors.md, "Tracks at another rate"):
/// - samples after t0 are dropped;
/// - each grid time inside the span of the remaining samples gets the linear interpolation of the
///   two samples around it (a sample within 1e-6 s of a grid time is taken as it is, so a track
///   already on the grid comes back unchanged), unless they are more than max_gap_s apart;
/// - a track none of whose grid times falls inside its span (one sample, or samples all between
///   two grid times) keeps its latest sample, moved to the nearest grid time (at most dt/2 away).
/// Returns an empty track when nothing is left on the grid (all samples after t0, or the latest
/// one more than dt/2 before the first grid time). Throws covnav::Error on invalid options.
core::AgentTrack resampleTrack(const core::AgentTrack& track, double t0_s,
                               const GridOptions& options = {});

/// The observation at t0 of tracks at any rate: every track resampled with resampleTrack; agents
/// with nothing left on the grid are left out. Agents with 2..obs_len grid samples are kept as
/// partial tracks (predictors handle them), one sample as an agent seen once.
Observation resampleObservation(const std::vector<core::AgentTrack>& tracks, double t0_s,
                                const GridOptions& options = {});

}  // namespace covnav::prediction
