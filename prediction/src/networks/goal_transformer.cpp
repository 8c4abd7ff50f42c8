// The transformer goal predictor (in the spirit of Giuliari et al. 2020, "Transformer Networks
// for Trajectory Forecasting"): self-attention over the embedded observed track predicts the
// position at +4.8 s as a correction to the constant-velocity endpoint. See docs/goal_predictor.md.
#include <chrono>
#include <cmath>
#include <filesystem>

#include "covnav/core/error.h"
#include "covnav/prediction/splits.h"
#include "networks/eigen_nn.h"
#include "networks/goal_net_model.h"
#include "networks/networks.h"
#include "networks/nn_torch.h"

namespace covnav::prediction::detail {

namespace {

constexpr const char* kModelName = "goal";

/// The goal predictor; the network runs on the Eigen path (eigen_nn.h) or on libtorch.
class TransformerGoal final : public GoalPredictor {
 public:
  TransformerGoal(const std::string& path, const std::string& split, NetworkBackend backend)
      : backend_(backend) {
    const auto meta = readModelMeta(path, kModelName, split);
    cfg_ = modelConfig<GoalNetConfig>(meta, path, "goal model");
    net_ = loadNetwork<GoalNet>(path, cfg_);
    if (backend_ == NetworkBackend::kEigen) {
      // EigenGoalNet implements the post-norm ReLU layer that GoalNet configures.
      const auto& layer_options = net_->encoder->options.encoder_layer()->options;
      if (!c10::get_if<torch::enumtype::kReLU>(&layer_options.activation())) {
        throw Error(path + ": the Eigen goal network supports ReLU encoder layers only");
      }
      EigenGoalNet::Options eo;
      eo.heads = cfg_.heads;
      eo.dt_s = cfg_.dt_s;
      eo.pos_scale_m = cfg_.pos_scale_m;
      eo.pred_len = cfg_.pred_len;
      eigen_ = eigenTwin<EigenGoalNet>(path, *net_, eo);
    }
  }
  std::string name() const override { return "transformer_goal"; }
  std::vector<Eigen::Vector2d> predictGoals(const Observation& obs) const override {
    if (obs.agents.empty()) return {};
    return goalsOf(samplesFromObservation(obs, sampleOptions(obs)));
  }

  /// Every scene's agents in one sample set and one pass (each agent's goal depends only on its
  /// own sample, so the result is the same bits as scene by scene).
  std::vector<std::vector<Eigen::Vector2d>> predictGoalsMany(
      const std::vector<Observation>& scenes) const override {
    if (backend_ != NetworkBackend::kEigen) return GoalPredictor::predictGoalsMany(scenes);
    SampleSet all;
    std::vector<std::size_t> first;
    for (const Observation& obs : scenes) {
      first.push_back(all.size);
      if (obs.agents.empty()) continue;
      const SampleSet one = samplesFromObservation(obs, sampleOptions(obs));
      if (all.size == 0) {
        all = one;
      } else {
        all.append(one);
      }
    }
    first.push_back(all.size);
    const auto goals = all.size > 0 ? goalsOf(all) : std::vector<Eigen::Vector2d>{};
    std::vector<std::vector<Eigen::Vector2d>> out(scenes.size());
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      out[s].assign(goals.begin() + static_cast<std::ptrdiff_t>(first[s]),
                    goals.begin() + static_cast<std::ptrdiff_t>(first[s + 1]));
    }
    return out;
  }

 private:
  SampleOptions sampleOptions(const Observation& obs) const {
    if (std::abs(obs.dt_s - cfg_.dt_s) > 1e-9 || obs.horizon_steps != cfg_.pred_len) {
      throw Error("transformer goal predictor was trained for dt " + std::to_string(cfg_.dt_s) +
                  " s and " + std::to_string(cfg_.pred_len) + " steps");
    }
    SampleOptions so;
    so.obs_len = cfg_.obs_len;
    so.pred_len = obs.horizon_steps;
    return so;
  }

  /// World-frame goals of every sample.
  std::vector<Eigen::Vector2d> goalsOf(const SampleSet& samples) const {
    std::vector<Eigen::Vector2d> out;
    out.reserve(samples.size);
    if (backend_ == NetworkBackend::kEigen) {
      const NnMatrix g = eigen_.goals(samples);
      for (std::size_t i = 0; i < samples.size; ++i) {
        const auto col = static_cast<Eigen::Index>(i);
        out.push_back(samples.origin_world[i] + g.col(col).cast<double>());
      }
      return out;
    }
    torch::NoGradGuard ng;
    const auto g = net_->forward(toBatch(samples)).contiguous();
    const auto acc = g.accessor<float, 2>();
    for (std::size_t i = 0; i < samples.size; ++i) {
      out.push_back(samples.origin_world[i] + Eigen::Vector2d(acc[i][0], acc[i][1]));
    }
    return out;
  }

  NetworkBackend backend_;
  GoalNetConfig cfg_;
  mutable GoalNet net_{nullptr};
  EigenGoalNet eigen_;
};

}  // namespace

std::string goalModelPath(const std::string& models_dir, const std::string& split) {
  return (std::filesystem::path(models_dir) / ("goal_" + split + ".pt")).string();
}

std::unique_ptr<GoalPredictor> loadTransformerGoal(const std::string& path,
                                                   const std::string& split,
                                                   NetworkBackend backend) {
  try {
    return std::make_unique<TransformerGoal>(path, split, backend);
  } catch (const c10::Error& e) {
    throw Error(path + ": cannot load the goal model: " + e.what_without_backtrace());
  }
}

TrainReport trainGoalTransformer(const TrainOptions& o) {
  torch::set_num_threads(o.threads);
  torch::manual_seed(o.seed);
  GoalNetConfig cfg;
  SampleOptions so;
  const auto train_s = samplesFromWindows(trainingWindows(o.data_root, o.split, "train"), so);
  const auto val_s = samplesFromWindows(trainingWindows(o.data_root, o.split, "val"), so);
  if (train_s.size == 0 || val_s.size == 0) throw Error("goal training: no train or val samples");
  // Normalization: RMS of the agent-centric observed positions over observed slots.
  cfg.pos_scale_m = rmsObservedPosition(train_s);
  GoalNet net(cfg);
  const Batch train = toBatch(train_s), val = toBatch(val_s);
  const auto val_goal = val.fut.select(1, cfg.pred_len - 1);
  double cv_fde;
  {
    torch::NoGradGuard ng;
    cv_fde = (net->cvGoal(val) - val_goal).norm(2, -1).mean().item<double>();
  }
  TrainLoopConfig lc = trainLoopConfigFor(o, "goal");
  lc.epochs = o.epochs > 0 ? o.epochs : 60;
  lc.batch_size = 128;
  lc.lr = 1e-3;
  lc.weight_decay = 1e-5;
  lc.patience = 6;
  lc.lr_patience = 3;
  auto batch_loss = [&](const Batch& b, torch::Generator& gen, int /*epoch*/) {
    const auto angles = torch::rand({b.size()}, gen) * (2 * M_PI);
    const Batch r = truncateHistories(rotate(b, angles), 0.15, gen);
    const auto goal = r.fut.select(1, cfg.pred_len - 1);
    return (net->forward(r) - goal).norm(2, -1).mean();
  };
  auto validate = [&]() {
    return (net->forward(val) - val_goal).norm(2, -1).mean().item<double>();
  };
  const auto res = runTrainLoop(*net, train, batch_loss, validate, lc);
  const std::string path = goalModelPath(o.models_dir, o.split);
  nlohmann::json meta =
      trainedModelMetadata(kModelName, o, cfg.dt_s, cfg.obs_len, cfg.pred_len, cfg.pos_scale_m,
                           nlohmann::json(cfg), train_s.size, val_s.size, res);
  meta["val_goal_fde_m"] = res.best_val;
  meta["val_cv_goal_fde_m"] = cv_fde;
  saveModelFile(path, meta, *net);
  TrainReport rep = trainReportFor(path, res, "val goal FDE (m)");
  rep.baseline_val = cv_fde;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "goal %s: %zu train / %zu val samples, best epoch %d of %d, val goal FDE %.4f m "
                "(cv goal %.4f m), %.0f s%s",
                o.split.c_str(), train_s.size, val_s.size, rep.best_epoch, rep.epochs_run,
                rep.best_val, cv_fde, rep.seconds, res.resumed ? " (this run, resumed)" : "");
  rep.summary = buf;
  return rep;
}

}  // namespace covnav::prediction::detail
