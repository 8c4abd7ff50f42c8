#include "covnav/prediction/training.h"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>

#include "covnav/core/error.h"
#include "covnav/prediction/kinematic_model.h"
#include "covnav/prediction/splits.h"
#include "networks/learned_baselines.h"
#include "networks/networks.h"
#include "networks/nn_torch.h"
#include "predictors/sfm_registration.h"

namespace covnav::prediction {

namespace {

TrainReport trainKinematic(const TrainOptions& o, KinematicMean mean) {
  const auto start = std::chrono::steady_clock::now();
  const auto train = trainingWindows(o.data_root, o.split, "train");
  KinematicModel model = fitKinematicModel(mean, o.split, train);
  model.training_command = o.command;
  const std::string path = kinematicModelPath(o.models_dir, mean, o.split);
  saveKinematicModel(model, path);
  TrainReport rep;
  rep.model_path = path;
  rep.best_val = model.fit.mean_nll;
  rep.val_metric = "train NLL per step (nats)";
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& g = model.options.growth;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s %s: growth fit on %zu train samples, NLL %.4f, %s: obs %.4f/%.4f m, vel "
                "%.4f/%.4f m/s + %.4f/%.4f x speed, accel psd %.4f/%.4f m^2/s^3 (long/lat)",
                kinematicModelName(mean).c_str(), o.split.c_str(), model.fit.samples,
                model.fit.mean_nll, model.fit.converged ? "converged" : "NOT converged",
                g.obs_noise_long_m, g.obs_noise_lat_m, g.vel_noise_long_mps, g.vel_noise_lat_mps,
                g.vel_noise_per_speed_long, g.vel_noise_per_speed_lat, g.accel_psd_long,
                g.accel_psd_lat);
  rep.summary = buf;
  return rep;
}

/// A trainer of the table: what `covnav train` lists, and the function that runs it.
struct Trainer {
  TrainerInfo info;
  std::function<TrainReport(const TrainOptions&)> train;
};

/// The one table of trainers, in the order the CLI lists them.
const std::vector<Trainer>& trainerTable() {
  static const std::vector<Trainer> kTable = {
      {{"goal", "transformer goal predictor"}, detail::trainGoalTransformer},
      {{"covnet", "CovarianceNet around sfm_goal"},
       [](const TrainOptions& o) {
         return detail::trainCovarianceNet(o, "covnet", detail::covnetVariantBase("covnet"));
       }},
      {{"covnet_cv", "CovarianceNet around cv"},
       [](const TrainOptions& o) {
         return detail::trainCovarianceNet(o, "covnet_cv", detail::covnetVariantBase("covnet_cv"));
       }},
      {{"covnet_mix", "CovarianceNet with a stays / moves mixture head around sfm_goal"},
       detail::trainCovNetMix},
      {{"cv", "covariance growth of the constant-velocity predictor (maximum likelihood)"},
       [](const TrainOptions& o) { return trainKinematic(o, KinematicMean::kConstantVelocity); }},
      {{"linear", "covariance growth of the least-squares linear predictor"},
       [](const TrainOptions& o) { return trainKinematic(o, KinematicMean::kLinearFit); }},
      {{"sfm",
        "Social Force Model, its growth covariance and forward-propagation noise, toward gt, cv "
        "or transformer goals"},
       detail::trainSocialForce},
      {{"social_lstm", "Social-LSTM (Alahi et al. 2016)"}, detail::trainSocialLstm},
      {{"trajectron", "Trajectron++-style CVAE (Salzmann et al. 2020)"}, detail::trainTrajectron},
  };
  return kTable;
}

const Trainer* findTrainer(const std::string& model) {
  for (const auto& t : trainerTable()) {
    if (t.info.model == model) return &t;
  }
  return nullptr;
}

}  // namespace

const std::vector<TrainerInfo>& trainers() {
  static const std::vector<TrainerInfo> kInfo = [] {
    std::vector<TrainerInfo> out;
    for (const auto& t : trainerTable()) out.push_back(t.info);
    return out;
  }();
  return kInfo;
}

std::string TrainOptions::validate() const {
  if (!findTrainer(model)) {
    std::string known;
    for (const auto& i : trainers()) known += (known.empty() ? "" : ", ") + i.model;
    return "unknown model '" + model + "' (known: " + known + ")";
  }
  if (split != "all5" && !isSplitName(split)) return "unknown split '" + split + "'";
  if (models_dir.empty()) return "no models folder given";
  if (epochs < 0) return "epochs must be >= 0";
  if (threads < 1) return "threads must be >= 1";
  if (model == "sfm" && goals != "gt" && goals != "cv" && goals != "transformer") {
    return "sfm goals must be gt, cv or transformer, not '" + goals + "'";
  }
  if (!(sigma_floor_m >= 0.0 && sigma_floor_m < 10.0)) return "sigma floor must be in [0, 10) m";
  if (sigma_floor_m > 0.0 && model != "covnet" && model != "covnet_cv") {
    return "a sigma floor is set only for covnet and covnet_cv, not for '" + model + "'";
  }
  return {};
}

TrainReport trainModel(const TrainOptions& options) {
  if (auto p = options.validate(); !p.empty()) throw Error("train: " + p);
  try {
    return findTrainer(options.model)->train(options);
  } catch (const c10::Error& e) {
    throw Error("train " + options.model + ": libtorch failed: " + e.what_without_backtrace());
  }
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
