#pragma once

#include <functional>
#include <string>
#include <vector>

#include "covnav/prediction/metrics.h"
#include "covnav/prediction/predictor.h"
#include "covnav/prediction/windows.h"

namespace covnav::prediction {

/// Runs a predictor on one window: an OraclePredictor gets the window's future, any other only
/// the observation. Checks the contract (one trajectory per agent, same ids and order, the
/// window's horizon and t0) and throws covnav::Error naming the predictor when it is broken.
std::vector<core::PredictedTrajectory> predictWindow(const Predictor& predictor,
                                                     const Window& window);

/// The net observed speed of a track (m/s): |last - first position| / (last - first time); 0 for
/// a single sample. Below kStandingSpeedMps an agent counts as standing (metrics.h).
double observedNetSpeed(const core::AgentTrack& track);

/// Whether a predictor may see the future (and must be marked as an oracle in every table).
bool isOracle(const Predictor& predictor);

struct EvaluationOptions {
  bool progress = true;  ///< progress bar on stderr
  std::string label;     ///< shown in the progress bar
  /// Score each step's HDR level (SampleScores::hdr_level). For a mixture of many non-concentric
  /// components (trajectron: 25) this is most of the scoring time; false leaves it NaN, for
  /// figures that do not use it.
  bool hdr_levels = true;
  /// Online protocol: also reveal each step of a pending window once its own time has passed
  /// (OnlinePredictor::revealSoFar), not only the whole window once its horizon has.
  bool reveal_each_step = false;
};

/// Whether a predictor adapts to revealed outcomes (an OnlinePredictor).
bool isOnline(const Predictor& predictor);

/// Called for every target agent of every window with its prediction.
using PredictionVisitor = std::function<void(const Window& window, std::size_t agent_index,
                                             const core::PredictedTrajectory& prediction)>;

/// Runs a predictor over windows and visits every target's prediction. An offline predictor sees
/// the windows in the given order. An OnlinePredictor runs under the online protocol
/// (docs/calibration.md): it is reset at the start of every scene, the scene's windows are walked
/// in time order (by t0), and before predicting at t0 it is shown, through reveal(), the
/// predictions and true futures of every earlier window of the scene whose future has ended,
/// t0' + horizon * dt <= t0 (the position at t0 is part of the observation at t0), in t0 order;
/// with `reveal_each_step`, also, through revealSoFar(), the steps of the windows still pending
/// whose times are at most t0. Nothing else of the future ever reaches it. After the call the
/// predictor holds the state of the last scene's walk.
void visitPredictions(Predictor& predictor, const std::vector<Window>& windows,
                      const PredictionVisitor& visit, const EvaluationOptions& options = {});

/// Scores every target agent of every window (visitPredictions; online predictors run under
/// the online protocol).
std::vector<SampleScores> scoreWindows(Predictor& predictor, const std::vector<Window>& windows,
                                       const EvaluationOptions& options = {});
/// The same for an offline predictor; throws covnav::Error for an OnlinePredictor, which needs
/// the non-const overload.
std::vector<SampleScores> scoreWindows(const Predictor& predictor,
                                       const std::vector<Window>& windows,
                                       const EvaluationOptions& options = {});

}  // namespace covnav::prediction
