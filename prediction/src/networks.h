#pragma once

// Entry points into the libtorch networks, without torch headers.

#include <memory>
#include <string>

#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/training.h"

namespace covnav::prediction::detail {

/// Which implementation runs a trained network at inference: the Eigen path (eigen_nn.h, the
/// default; fast for single scenes) or libtorch (the reference the Eigen path is tested against).
enum class NetworkBackend { kEigen, kLibtorch };
/// The backend predictors use when none is named: $COVNAV_NN_BACKEND (eigen or libtorch) if set,
/// else kEigen. Throws covnav::Error on another value.
NetworkBackend defaultNetworkBackend();
/// options.network_backend ("eigen", "libtorch"), or defaultNetworkBackend() when empty.
NetworkBackend networkBackendFor(const PredictorOptions& options);

/// models_dir/goal_<split>.pt
std::string goalModelPath(const std::string& models_dir, const std::string& split);
/// Loads the transformer goal predictor of a split; throws covnav::Error naming the file.
std::unique_ptr<GoalPredictor> loadTransformerGoal(
    const std::string& path, const std::string& split,
    NetworkBackend backend = defaultNetworkBackend());
TrainReport trainGoalTransformer(const TrainOptions& options);

/// models_dir/<variant>_<split>.pt (variant covnet or covnet_cv).
std::string covnetModelPath(const std::string& models_dir, const std::string& variant,
                            const std::string& split);
/// The registered predictor a CovarianceNet variant is trained around: sfm_goal (covnet,
/// covnet_mix) or cv (covnet_cv); loading checks a file's config.base against it.
std::string covnetVariantBase(const std::string& variant);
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
