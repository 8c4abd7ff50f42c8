// Registration of the learned baselines (Social-LSTM, the Trajectron++-style CVAE).
#include "networks/learned_baselines.h"

#include <filesystem>

#include "networks/social_lstm_model.h"
#include "networks/trajectron_model.h"

namespace covnav::prediction::detail {

std::string baselineModelPath(const std::string& models_dir, const std::string& model,
                              const std::string& split) {
  return (std::filesystem::path(models_dir) / (model + "_" + split + ".pt")).string();
}

void registerLearnedBaselinePredictors(PredictorRegistry& registry) {
  auto social = [&](const std::string& name, bool sampled, const std::string& what) {
    registry.add(
        {name,
         what,
         false,
         [=](const PredictorConfig& config) {
           const auto& o = config.options;
           const int samples =
               sampled ? (o.samples > 0 ? o.samples : kSocialLstmDefaultSamples) : 0;
           return makeSocialLstmPredictor(
               name, baselineModelPath(config.models_dir, kSocialLstmModelName, config.model_set),
               config.model_set, samples, o.seed > 0 ? o.seed : kSocialLstmDefaultSeed,
               networkBackendFor(o));
         },
         {std::string(kSocialLstmModelName) + "_<set>.pt"}});
  };
  social("social_lstm", false,
         "Social-LSTM (Alahi et al. 2016), mean rollout with the one-step Gaussians (as the paper "
         "reports it; models/social_lstm_<set>.pt)");
  social("social_lstm_sampled", true,
         "Social-LSTM, moment-matched marginal of 20 sampled rollouts (PredictorOptions::samples)");
  auto trajectron = [&](const std::string& name, bool top, const std::string& what) {
    registry.add(
        {name,
         what,
         false,
         [=](const PredictorConfig& config) {
           return makeTrajectronPredictor(
               name, baselineModelPath(config.models_dir, kTrajectronModelName, config.model_set),
               config.model_set, top, networkBackendFor(config.options));
         },
         {std::string(kTrajectronModelName) + "_<set>.pt"}});
  };
  trajectron("trajectron", false,
             "Trajectron++-style CVAE (Salzmann et al. 2020), the mixture over its 25 latent "
             "categories (models/trajectron_<set>.pt)");
  trajectron("trajectron_top", true,
             "Trajectron++-style CVAE, the highest-weight category only (as the paper scores it)");
}

}  // namespace covnav::prediction::detail
