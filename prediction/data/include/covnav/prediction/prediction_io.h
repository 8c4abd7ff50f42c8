#pragma once

#include <string>

#include "covnav/core/agent_track.h"
#include "covnav/core/predicted_trajectory.h"

namespace covnav::prediction {

/// What one JSON Lines record of a prediction holds besides the distribution itself.
struct PredictionRecordInfo {
  std::string predictor;  ///< registry name
  std::string scene;      ///< the tracks file or the scene name of an evaluation window
  /// Evaluation dumps: the frame id of the window's first observed frame (-1: not a window).
  long long window_first_frame = -1;
  /// Evaluation dumps: the agent's true samples after t0 (nullptr: no truth field).
  const core::AgentTrack* truth = nullptr;
};

/// One line (without the newline) of the prediction JSON Lines format of `covnav predict` and
/// `covnav evaluate --dump` (schema: docs/predictors.md, "Prediction files"): the agent, t0 and
/// dt, and per step its time and the mixture's weights, means [x, y] (m) and covariances
/// [[xx, xy], [xy, yy]] (m^2), world frame.
std::string predictionJsonLine(const core::PredictedTrajectory& prediction,
                               const PredictionRecordInfo& info);

}  // namespace covnav::prediction
