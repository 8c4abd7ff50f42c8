#pragma once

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

/// Whether a predictor may see the future (and must be marked as an oracle in every table).
bool isOracle(const Predictor& predictor);

struct EvaluationOptions {
  bool progress = true;  ///< progress bar on stderr
  std::string label;     ///< shown in the progress bar
};

/// Scores every target agent of every window.
std::vector<SampleScores> scoreWindows(const Predictor& predictor,
                                       const std::vector<Window>& windows,
                                       const EvaluationOptions& options = {});

}  // namespace covnav::prediction
