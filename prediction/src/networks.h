#pragma once

// Entry points into the libtorch networks, without torch headers.

#include <memory>
#include <string>

#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/training.h"

namespace covnav::prediction::detail {

/// models_dir/goal_<split>.pt
std::string goalModelPath(const std::string& models_dir, const std::string& split);
/// Loads the transformer goal predictor of a split; throws covnav::Error naming the file.
std::unique_ptr<GoalPredictor> loadTransformerGoal(const std::string& path,
                                                   const std::string& split);
TrainReport trainGoalTransformer(const TrainOptions& options);

}  // namespace covnav::prediction::detail
