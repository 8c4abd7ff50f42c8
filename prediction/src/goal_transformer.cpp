// The transformer goal predictor (in the spirit of Giuliari et al. 2020, "Transformer Networks
// for Trajectory Forecasting"): self-attention over the embedded observed track predicts the
// position at +4.8 s as a correction to the constant-velocity endpoint. See docs/goal_predictor.md.
#include <chrono>
#include <cmath>
#include <filesystem>

#include "covnav/core/error.h"
#include "covnav/prediction/splits.h"
#include "networks.h"
#include "nn_torch.h"

namespace covnav::prediction::detail {

namespace {

constexpr const char* kModelName = "goal";

struct GoalNetConfig {
  int obs_len = 8;
  int pred_len = 12;
  double dt_s = 0.4;
  int d_model = 64;
  int heads = 4;
  int layers = 2;
  int ff = 128;
  double dropout = 0.1;
  double pos_scale_m = 1.0;  ///< inputs are divided by it (normalization)

  nlohmann::json toJson() const {
    return {{"obs_len", obs_len}, {"pred_len", pred_len}, {"dt_s", dt_s},
            {"d_model", d_model}, {"heads", heads},       {"layers", layers},
            {"ff", ff},           {"dropout", dropout},   {"pos_scale_m", pos_scale_m}};
  }
  static GoalNetConfig fromJson(const nlohmann::json& j) {
    GoalNetConfig c;
    c.obs_len = j.at("obs_len");
    c.pred_len = j.at("pred_len");
    c.dt_s = j.at("dt_s");
    c.d_model = j.at("d_model");
    c.heads = j.at("heads");
    c.layers = j.at("layers");
    c.ff = j.at("ff");
    c.dropout = j.at("dropout");
    c.pos_scale_m = j.at("pos_scale_m");
    return c;
  }
};

struct GoalNetImpl : torch::nn::Module {
  explicit GoalNetImpl(const GoalNetConfig& c)
      : cfg(c),
        embed(register_module("embed", torch::nn::Linear(5, c.d_model))),
        encoder(register_module(
            "encoder", torch::nn::TransformerEncoder(torch::nn::TransformerEncoderOptions(
                           torch::nn::TransformerEncoderLayer(
                               torch::nn::TransformerEncoderLayerOptions(c.d_model, c.heads)
                                   .dim_feedforward(c.ff)
                                   .dropout(c.dropout)),
                           c.layers)))),
        head1(register_module("head1", torch::nn::Linear(c.d_model, c.d_model))),
        head2(register_module("head2", torch::nn::Linear(c.d_model, 2))) {
    // Sinusoidal positional encoding [T, d], slot T-1 is t0.
    auto pe = torch::zeros({c.obs_len, c.d_model});
    for (int t = 0; t < c.obs_len; ++t) {
      for (int i = 0; i < c.d_model; i += 2) {
        const double f = std::exp(-std::log(10000.0) * i / c.d_model);
        pe[t][i] = std::sin(t * f);
        if (i + 1 < c.d_model) pe[t][i + 1] = std::cos(t * f);
      }
    }
    pos_enc = register_buffer("pos_enc", pe);
  }

  /// Agent-centric constant-velocity goal [B,2] from the last two valid slots.
  torch::Tensor cvGoal(const Batch& b) const {
    const int64_t T = b.obs.size(1);
    const auto last = (T - 1 - b.shift).to(torch::kLong).clamp(0, T - 1);  // [B]
    const auto prev = (last - 1).clamp(0, T - 1);
    auto gather = [&](const torch::Tensor& x, const torch::Tensor& i) {
      return x.gather(1, i.view({-1, 1, 1}).expand({x.size(0), 1, 2})).squeeze(1);
    };
    const auto p_last = gather(b.obs, last), p_prev = gather(b.obs, prev);
    const auto ok =
        (b.obs_mask.gather(1, prev.view({-1, 1})).squeeze(1) * (last > 0).to(torch::kFloat32));
    const auto v = (p_last - p_prev) / cfg.dt_s * ok.unsqueeze(1);
    const auto horizon = (static_cast<double>(cfg.pred_len) + b.shift) * cfg.dt_s;  // [B]
    return p_last + v * horizon.unsqueeze(1);
  }

  /// Predicted goals [B,2], agent-centric, metres.
  torch::Tensor forward(const Batch& b) {
    const auto [vel, acc] = differences(b.obs, b.obs_mask, cfg.dt_s);
    (void)acc;
    const double s = cfg.pos_scale_m;
    const auto x = torch::cat({b.obs / s, vel * (cfg.dt_s / s), b.obs_mask.unsqueeze(-1)}, -1);
    auto h = embed->forward(x) + pos_enc.unsqueeze(0);                 // [B,T,d]
    const auto pad = b.obs_mask < 0.5;                                 // [B,T] true = padding
    h = encoder->forward(h.transpose(0, 1), {}, pad).transpose(0, 1);  // [B,T,d]
    const int64_t T = b.obs.size(1);
    const auto last = (T - 1 - b.shift).to(torch::kLong).clamp(0, T - 1);
    const auto h_last =
        h.gather(1, last.view({-1, 1, 1}).expand({h.size(0), 1, h.size(2)})).squeeze(1);
    const auto offset = head2->forward(torch::relu(head1->forward(h_last))) * s;
    return cvGoal(b) + offset;
  }

  GoalNetConfig cfg;
  torch::nn::Linear embed;
  torch::nn::TransformerEncoder encoder;
  torch::nn::Linear head1, head2;
  torch::Tensor pos_enc;
};
TORCH_MODULE(GoalNet);

class TransformerGoal final : public GoalPredictor {
 public:
  TransformerGoal(const std::string& path, const std::string& split) {
    const auto meta = readModelMeta(path, kModelName, split);
    try {
      cfg_ = GoalNetConfig::fromJson(meta.at("config"));
    } catch (const std::exception& e) {
      throw Error(path + ": bad goal model config: " + e.what());
    }
    net_ = GoalNet(cfg_);
    loadModelWeights(path, *net_);
    net_->eval();
  }
  std::string name() const override { return "transformer_goal"; }
  std::vector<Eigen::Vector2d> predictGoals(const Observation& obs) const override {
    std::vector<Eigen::Vector2d> out;
    if (obs.agents.empty()) return out;
    SampleOptions so;
    so.obs_len = cfg_.obs_len;
    so.pred_len = obs.horizon_steps;
    if (std::abs(obs.dt_s - cfg_.dt_s) > 1e-9 || obs.horizon_steps != cfg_.pred_len) {
      throw Error("transformer goal predictor was trained for dt " + std::to_string(cfg_.dt_s) +
                  " s and " + std::to_string(cfg_.pred_len) + " steps");
    }
    const auto samples = samplesFromObservation(obs, so);
    torch::NoGradGuard ng;
    const auto g = net_->forward(toBatch(samples)).contiguous();
    const auto acc = g.accessor<float, 2>();
    for (std::size_t i = 0; i < samples.size; ++i) {
      out.push_back(samples.origin_world[i] + Eigen::Vector2d(acc[i][0], acc[i][1]));
    }
    return out;
  }

 private:
  GoalNetConfig cfg_;
  mutable GoalNet net_{nullptr};
};


}  // namespace

std::string goalModelPath(const std::string& models_dir, const std::string& split) {
  return (std::filesystem::path(models_dir) / ("goal_" + split + ".pt")).string();
}

std::unique_ptr<GoalPredictor> loadTransformerGoal(const std::string& path,
                                                   const std::string& split) {
  try {
    return std::make_unique<TransformerGoal>(path, split);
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
  TrainLoopConfig lc;
  lc.epochs = o.epochs > 0 ? o.epochs : 60;
  lc.batch_size = 128;
  lc.lr = 1e-3;
  lc.weight_decay = 1e-5;
  lc.patience = 6;
  lc.lr_patience = 3;
  lc.seed = o.seed;
  lc.resume = o.resume;
  lc.progress = o.progress;
  lc.checkpoint_path =
      (std::filesystem::path(o.models_dir) / "checkpoints" / ("goal_" + o.split + ".ckpt"))
          .string();
  lc.label = "goal " + o.split;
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
  nlohmann::json meta = {{"format_version", kModelFormatVersion},
                         {"model", kModelName},
                         {"split", o.split},
                         {"dt_s", cfg.dt_s},
                         {"obs_len", cfg.obs_len},
                         {"pred_len", cfg.pred_len},
                         {"normalization", {{"pos_scale_m", cfg.pos_scale_m}}},
                         {"config", cfg.toJson()},
                         {"seed", o.seed},
                         {"command", o.command},
                         {"train_samples", train_s.size},
                         {"val_samples", val_s.size},
                         {"best_epoch", res.best_epoch + 1},
                         {"val_goal_fde_m", res.best_val},
                         {"val_cv_goal_fde_m", cv_fde},
                         {"train_seconds", res.seconds}};
  saveModelFile(path, meta, *net);
  TrainReport rep;
  rep.model_path = path;
  rep.epochs_run = res.epochs_run;
  rep.best_epoch = res.best_epoch + 1;
  rep.best_val = res.best_val;
  rep.val_metric = "val goal FDE (m)";
  rep.baseline_val = cv_fde;
  rep.seconds = res.seconds;
  rep.resumed = res.resumed;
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
