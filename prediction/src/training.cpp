#include "covnav/prediction/training.h"

#include <torch/torch.h>

#include "covnav/core/error.h"
#include "covnav/prediction/splits.h"
#include "networks.h"
#include "nn_torch.h"

namespace covnav::prediction {

std::string TrainOptions::validate() const {
  if (model != "goal" && model != "covnet" && model != "covnet_cv") {
    return "unknown model '" + model + "' (known: goal, covnet, covnet_cv)";
  }
  if (split != "all5" && !isSplitName(split)) return "unknown split '" + split + "'";
  if (models_dir.empty()) return "no models folder given";
  if (epochs < 0) return "epochs must be >= 0";
  if (threads < 1) return "threads must be >= 1";
  return {};
}

TrainReport trainModel(const TrainOptions& options) {
  if (auto p = options.validate(); !p.empty()) throw Error("train: " + p);
  try {
    if (options.model == "goal") return detail::trainGoalTransformer(options);
    if (options.model == "covnet") return detail::trainCovarianceNet(options, "covnet", "sfm_goal");
    if (options.model == "covnet_cv") return detail::trainCovarianceNet(options, "covnet_cv", "cv");
  } catch (const c10::Error& e) {
    throw Error("train " + options.model + ": libtorch failed: " + e.what_without_backtrace());
  }
  throw Error("train: unknown model '" + options.model + "'");
}

std::string readModelMetadata(const std::string& path, const std::string& model,
                              const std::string& split) {
  try {
    return detail::readModelMeta(path, model, split).dump();
  } catch (const c10::Error& e) {
    throw Error(path + ": cannot read model file: " + e.what_without_backtrace());
  }
}

void setNetworkThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

}  // namespace covnav::prediction
