#pragma once

// Entry points into the libtorch networks (loading, training, registration), without torch
// headers; the backend choice is network_backend.h, the model paths network_paths.h.

#include <memory>
#include <string>

#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/training.h"
#include "networks/network_backend.h"
#include "networks/network_paths.h"

namespace covnav::prediction::detail {

/// Loads the transformer goal predictor of a split; throws covnav::Error naming the file.
std::unique_ptr<GoalPredictor> loadTransformerGoal(
    const std::string& path, const std::string& split,
    NetworkBackend backend = defaultNetworkBackend());
TrainReport trainGoalTransformer(const TrainOptions& options);

/// Trains CovarianceNet around the means of the registered predictor `base_name`.
TrainReport trainCovarianceNet(const TrainOptions& options, const std::string& variant,
                               const std::string& base_name);
/// How CovNetPredictor turns the network into covariances (docs/covariance_net.md).
enum class CovNetMode { kPriorMean, kSampled, kCalibrated };
/// The CovarianceNet predictor of a model file (what the registry's covnet* entries build);
/// `samples` is K for kSampled; the base predictor is built from `config` (the same model set).
/// Throws covnav::Error naming the file on a bad model.
std::unique_ptr<Predictor> makeCovNetPredictor(const std::string& name, const std::string& path,
                                               const PredictorConfig& config, CovNetMode mode,
                                               int samples,
                                               NetworkBackend backend = defaultNetworkBackend());
/// Registers covnet, covnet_k, covnet_cal and covnet_cv.
void registerCovarianceNetPredictors(PredictorRegistry& registry);
/// Registers covnet_mix (covnet_mix.cpp).
void registerCovNetMixPredictor(PredictorRegistry& registry);
/// Trains covnet_mix around sfm_goal, warm-started from covnet_<set>.pt.
TrainReport trainCovNetMix(const TrainOptions& options);

}  // namespace covnav::prediction::detail
