#pragma once

// Entry points of the learned baselines (Social-LSTM, Trajectron++-style CVAE), without torch
// headers: their trainers, predictor factories and registration.

#include <memory>
#include <string>

#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/training.h"
#include "networks/network_backend.h"

namespace covnav::prediction::detail {

/// models_dir/<model>_<split>.pt (model social_lstm or trajectron).
std::string baselineModelPath(const std::string& models_dir, const std::string& model,
                              const std::string& split);

/// Trains Social-LSTM on the windows of options.split (docs/social_lstm.md).
TrainReport trainSocialLstm(const TrainOptions& options);
/// The Social-LSTM predictor of a model file: with samples == 0 the mean rollout with the
/// one-step Gaussians (`social_lstm`), else the moment-matched marginal of `samples` sampled
/// rollouts drawn from std::mt19937(seed) (`social_lstm_sampled`). Throws covnav::Error naming
/// the file on a bad model.
std::unique_ptr<Predictor> makeSocialLstmPredictor(const std::string& name, const std::string& path,
                                                   const std::string& model_set, int samples,
                                                   unsigned seed, NetworkBackend backend);

/// Trains the Trajectron++-style CVAE on the windows of options.split (docs/trajectron.md).
TrainReport trainTrajectron(const TrainOptions& options);
/// The Trajectron++-style predictor of a model file: the mixture over the latent's categories
/// (`trajectron`), or only the highest-weight category (`top`, `trajectron_top`).
std::unique_ptr<Predictor> makeTrajectronPredictor(const std::string& name, const std::string& path,
                                                   const std::string& model_set, bool top,
                                                   NetworkBackend backend);

/// Registers social_lstm, social_lstm_sampled, trajectron and trajectron_top.
void registerLearnedBaselinePredictors(PredictorRegistry& registry);

}  // namespace covnav::prediction::detail
