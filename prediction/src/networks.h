#pragma once

// Entry points into the libtorch networks, without torch headers.

#include <memory>
#include <string>

#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/training.h"

namespace covnav::prediction::detail {

/// models_dir/goal_<split>.pt
std::string goalModelPath(const std::string& models_dir, const std::string& split);
/// Loads the transformer goal predictor of a split; throws covnav::Error naming the file.
std::unique_ptr<GoalPredictor> loadTransformerGoal(const std::string& path,
                                                   const std::string& split);
TrainReport trainGoalTransformer(const TrainOptions& options);

/// models_dir/<variant>_<split>.pt (variant covnet or covnet_cv).
std::string covnetModelPath(const std::string& models_dir, const std::string& variant,
                            const std::string& split);
/// Trains CovarianceNet around the means of the registered predictor `base_name`.
TrainReport trainCovarianceNet(const TrainOptions& options, const std::string& variant,
                               const std::string& base_name);
/// Registers covnet, covnet_k, covnet_cal and covnet_cv.
void registerCovarianceNetPredictors(PredictorRegistry& registry);

}  // namespace covnav::prediction::detail
