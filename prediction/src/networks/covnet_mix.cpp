// covnet_mix: CovarianceNet with a mixture head (beyond the paper). Per future step the decoder
// emits K = 3 Gaussian components: "stays" (mean at the agent's last observed position),
// "moves" (mean at the base predictor's mean) and "moves elsewhere" (the base mean plus a
// learned offset), each with its own sigma_x, sigma_y, rho (floored at the model's sigma floor)
// and a weight from the decoder state, i.e. from the agent's observed motion and neighbours.
// Trained with the mixture NLL in libtorch, warm-started from covnet_<set>.pt, early-stopped on
// the calibration half of val (docs/covariance_net.md, "Mixture head").
#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "covnav/core/error.h"
#include "covnav/prediction/calibration_split.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"
#include "networks/covnet_mix.h"
#include "networks/eigen_nn.h"
#include "networks/networks.h"
#include "networks/nn_torch.h"

namespace covnav::prediction::detail {

MixOut mixOf(const CovNetConfig& cfg, const torch::Tensor& raw, const torch::Tensor& base) {
  const int64_t B = raw.size(0), P = raw.size(1), K = raw.size(2) / kOutputsPerComponent;
  const auto r = raw.view({B, P, K, kOutputsPerComponent});
  const double s = cfg.pos_scale_m;
  std::vector<float> on_base(K, 1.0f), with_offset(K, 1.0f);
  on_base[0] = 0.0f;  // stays: at the origin, the last observed position
  with_offset[0] = with_offset[1] = 0.0f;
  const auto base_mask = torch::tensor(on_base).view({1, 1, K, 1});
  const auto off_mask = torch::tensor(with_offset).view({1, 1, K, 1});
  MixOut m;
  m.mean = base.unsqueeze(2) * base_mask + r.narrow(3, 0, 2) * s * off_mask;
  m.sx = torch::nn::functional::softplus(r.select(3, 2)) * s + cfg.sigma_floor_m;
  m.sy = torch::nn::functional::softplus(r.select(3, 3)) * s + cfg.sigma_floor_m;
  m.rho = torch::tanh(r.select(3, 4)) * 0.995;
  m.log_w = torch::log_softmax(r.select(3, 5), 2);
  return m;
}

torch::Tensor mixtureNll(const MixOut& m, const torch::Tensor& fut) {
  const auto d = fut.unsqueeze(2) - m.mean;  // [B,P,K,2]
  const auto ex = d.select(3, 0) / m.sx, ey = d.select(3, 1) / m.sy;
  const auto one_m = 1.0 - m.rho * m.rho;
  const auto q = (ex * ex + ey * ey - 2.0 * m.rho * ex * ey) / one_m;
  const auto log_n = -(std::log(2 * M_PI) + torch::log(m.sx) + torch::log(m.sy) +
                       0.5 * torch::log(one_m) + 0.5 * q);
  return -torch::logsumexp(m.log_w + log_n, 2);
}

namespace {

torch::Tensor mixLoss(CovNet& net, const Batch& b, torch::Generator& gen, int epoch) {
  const auto angles = torch::rand({b.size()}, gen) * (2 * M_PI);
  const Batch r = truncateHistories(rotate(b, angles), 0.15, gen);
  const auto out = net->trainForwardRaw(r, gen);
  const auto& cfg = net->cfg;
  const auto nll =
      (1.0 - kCovNetPriorNllWeight) * mixtureNll(mixOf(cfg, out.posterior, r.base), r.fut).sum(1) +
      kCovNetPriorNllWeight * mixtureNll(mixOf(cfg, out.prior_mean, r.base), r.fut).sum(1);
  const double beta = std::min(1.0, static_cast<double>(epoch + 1) / kCovNetKlWarmupEpochs);
  return (kCovNetAlpha * nll + beta * out.kl).mean();
}

}  // namespace

void warmStart(CovNet& mix, const std::string& covnet_path, const std::string& model_set) {
  const auto meta = readModelMeta(covnet_path, kCovNetModelName, model_set);
  CovNet src(meta.at("config").get<CovNetConfig>());
  loadModelWeights(covnet_path, *src);
  torch::NoGradGuard ng;
  auto src_params = src->named_parameters(true);
  for (auto& p : mix->named_parameters(true)) {
    const std::string& k = p.key();
    const auto* from = src_params.find(k);
    if (from == nullptr) throw Error(covnet_path + ": warm start lacks tensor " + k);
    if (k == "head.l2.weight" || k == "head.l2.bias") {
      auto& dst = p.value();
      dst.zero_();
      for (int j = 0; j < kMixComponents; ++j) {
        const int64_t o = j * kOutputsPerComponent;
        dst.narrow(0, o + 2, 3).copy_(from->narrow(0, 0, 3));
        if (k == "head.l2.bias") dst[o + 5].fill_(kInitialLogits[j]);
      }
      continue;
    }
    if (from->sizes() != p.value().sizes()) throw Error(covnet_path + ": shape of " + k);
    p.value().copy_(*from);
  }
}

core::GaussianMixture2 mixtureFromRaw(const CovNetConfig& cfg, const float* r, int K,
                                      const Eigen::Vector2d& base_m,
                                      const Eigen::Vector2d& origin_world) {
  const double s = cfg.pos_scale_m, floor_m = cfg.sigma_floor_m;
  std::vector<double> logits(K);
  double mx = -1e300;
  for (int j = 0; j < K; ++j) mx = std::max(mx, logits[j] = r[j * kOutputsPerComponent + 5]);
  double sum = 0.0;
  for (auto& l : logits) sum += (l = std::exp(l - mx));
  std::vector<core::GaussianMixture2::Component> comps;
  double wsum = 0.0;
  for (int j = 0; j < K; ++j) {
    const float* c = r + j * kOutputsPerComponent;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    if (j >= 1) mean = base_m;
    if (j >= 2) mean += s * Eigen::Vector2d(c[0], c[1]);
    const double sx = nnSoftplus(c[2]) * s + floor_m, sy = nnSoftplus(c[3]) * s + floor_m;
    const double rho = std::tanh(static_cast<double>(c[4])) * 0.995;
    const double w = std::max(logits[j] / sum, 1e-12);
    wsum += w;
    comps.push_back({w, core::Gaussian2::fromSigmaRho(origin_world + mean, sx, sy, rho)});
  }
  for (auto& c : comps) c.weight /= wsum;
  return core::GaussianMixture2(std::move(comps));
}

namespace {

class CovNetMixPredictor final : public Predictor {
 public:
  CovNetMixPredictor(const std::string& path, const PredictorConfig& config, NetworkBackend backend)
      : backend_(backend) {
    LoadedCovNet m = loadCovNetModel(path, kMixModelName, config, backend);
    cfg_ = m.cfg;
    if (cfg_.head_outputs % kOutputsPerComponent != 0 || cfg_.head_outputs < 12) {
      throw Error(path + ": bad covnet_mix metadata: head_outputs " +
                  std::to_string(cfg_.head_outputs));
    }
    net_ = m.net;
    eigen_ = std::move(m.eigen);
    base_ = std::move(m.base);
  }

  std::string name() const override { return kMixModelName; }

  /// The base predictor's stages, then "covnet_mix": the network, timed as the rest.
  std::vector<PredictorStage> stages() const override {
    auto out = base_->stages();
    if (!out.empty()) out.push_back({kMixModelName, "the CovarianceNet mixture head", {}, {}});
    return out;
  }

  std::vector<core::PredictedTrajectory> predict(const Observation& obs) const override {
    auto preds = base_->predict(obs);
    if (obs.agents.empty()) return preds;
    if (std::abs(obs.dt_s - cfg_.dt_s) > 1e-9 || obs.horizon_steps != cfg_.pred_len) {
      throw Error("covnet_mix: trained for dt " + std::to_string(cfg_.dt_s) + " s and " +
                  std::to_string(cfg_.pred_len) + " steps");
    }
    SampleOptions so;
    so.obs_len = cfg_.obs_len;
    so.pred_len = cfg_.pred_len;
    auto samples = samplesFromObservation(obs, so);
    setBaseMeans(samples, preds);
    const int P = cfg_.pred_len, out = cfg_.head_outputs, K = out / kOutputsPerComponent;
    const auto n = static_cast<Eigen::Index>(samples.size);
    // raw(:, t * n + i): outputs of step t of agent i.
    NnMatrix raw;
    if (backend_ == NetworkBackend::kEigen) {
      raw = eigen_.inferPriorMeanHead(samples);
    } else {
      torch::NoGradGuard ng;
      const auto t = net_->inferRaw(toBatch(samples), false).contiguous();  // [n,P,out]
      raw.resize(out, P * n);
      const float* d = t.data_ptr<float>();
      for (Eigen::Index i = 0; i < n; ++i) {
        for (int k = 0; k < P; ++k) {
          for (int o = 0; o < out; ++o) raw(o, k * n + i) = d[(i * P + k) * out + o];
        }
      }
    }
    for (Eigen::Index i = 0; i < n; ++i) {
      for (int k = 0; k < P; ++k) {
        const float* b = &samples.base[(i * P + k) * 2];
        preds[i].steps[k] = mixtureFromRaw(cfg_, raw.col(k * n + i).data(), K,
                                           Eigen::Vector2d(b[0], b[1]), samples.origin_world[i]);
      }
    }
    return preds;
  }

 private:
  NetworkBackend backend_;
  CovNetConfig cfg_;
  mutable CovNet net_{nullptr};
  EigenCovNet eigen_;
  std::unique_ptr<Predictor> base_;
};

}  // namespace

void registerCovNetMixPredictor(PredictorRegistry& registry) {
  registry.add(
      {kMixModelName,
       "CovarianceNet with a 3-component mixture head per step (stays / moves / moves "
       "elsewhere) around sfm_goal, trained with the mixture NLL (models/covnet_mix_<set>.pt)",
       false,
       [](const PredictorConfig& config) -> std::unique_ptr<Predictor> {
         const auto path = covnetModelPath(config.models_dir, kMixModelName, config.model_set);
         try {
           return std::make_unique<CovNetMixPredictor>(path, config,
                                                       networkBackendFor(config.options));
         } catch (const c10::Error& e) {
           throw Error(std::string(kMixModelName) +
                       ": libtorch failed: " + e.what_without_backtrace());
         }
       },
       {std::string(kMixModelName) + "_<set>.pt"},
       covnetVariantBase(kMixModelName)});
}

namespace {

/// The validation metric: the mixture NLL per step with z at the prior mean. Logged beside it
/// (round `round`): the mean component weights and the worst per-step NLL.
double mixValidation(const CovNetConfig& cfg, CovNet& net, const Batch& val,
                     const std::string& split, int round) {
  const auto m = mixOf(cfg, net->inferRaw(val, false), val.base);
  const auto nll = mixtureNll(m, val.fut);
  const double v = nll.mean().item<double>();
  const auto w = m.log_w.exp().mean(std::vector<int64_t>{0, 1});
  std::fprintf(stderr,
               "covnet_mix %s validation %d: mixture NLL %.4f (z at the prior mean), mean "
               "weights stays %.3f moves %.3f elsewhere %.3f, max step NLL %.1f\n",
               split.c_str(), round, v, w[0].template item<double>(), w[1].template item<double>(),
               w[2].template item<double>(), nll.max().template item<double>());
  return v;
}

/// The model file's metadata: the shared fields, the components, the warm start (file and its
/// val NLL), the val part, the loss and the best val NLL.
nlohmann::json mixMetadata(const TrainOptions& o, const CovNetConfig& cfg, const CovNetSamples& s,
                           const TrainLoopResult& res, const std::string& covnet_path,
                           double warm_val) {
  nlohmann::json meta =
      trainedModelMetadata(kMixModelName, o, cfg.dt_s, cfg.obs_len, cfg.pred_len, cfg.pos_scale_m,
                           nlohmann::json(cfg), s.train.size, s.val.size, res);
  meta["components"] = {"stays", "moves", "moves elsewhere"};
  meta["warm_start"] = covnet_path.substr(covnet_path.find_last_of('/') + 1);
  meta["warm_start_val_nll"] = warm_val;
  meta["val_part"] = "calibration half of val (seed " + std::to_string(kValHalfSeed) + ")";
  meta["loss"] = {{"alpha", kCovNetAlpha},
                  {"kl_warmup_epochs", kCovNetKlWarmupEpochs},
                  {"prior_nll_weight", kCovNetPriorNllWeight}};
  meta["val_nll"] = res.best_val;
  return meta;
}

}  // namespace

TrainReport trainCovNetMix(const TrainOptions& o) {
  torch::set_num_threads(o.threads);
  torch::manual_seed(o.seed);
  CovNetConfig cfg;
  cfg.base = "sfm_goal";
  cfg.head_outputs = kMixComponents * kOutputsPerComponent;
  const auto train_w = trainingWindows(o.data_root, o.split, "train");
  // Early stopping on the calibration half: the selection half stays unseen for the choice of
  // the recommended predictor (docs/calibration.md).
  const auto val_w = valHalfWindows(o.data_root, o.split, ValHalf::kCalibration);
  const CovNetSamples s = covnetTrainingSamples(o, cfg.base, train_w, val_w, "covnet_mix");
  const std::string covnet_path = covnetModelPath(o.models_dir, "covnet", o.split);
  {
    const auto meta = readModelMeta(covnet_path, kCovNetModelName, o.split);
    cfg.pos_scale_m = meta.at("config").at("pos_scale_m").get<double>();
  }
  CovNet net(cfg);
  warmStart(net, covnet_path, o.split);
  const Batch train = toBatch(s.train), val = toBatch(s.val);
  TrainLoopConfig lc = trainLoopConfigFor(o, kMixModelName);
  lc.epochs = o.epochs > 0 ? o.epochs : 8;
  lc.batch_size = 256;
  lc.lr = 5e-4;
  lc.weight_decay = 1e-5;
  lc.patience = 3;
  lc.lr_patience = 2;
  auto batch_loss = [&](const Batch& b, torch::Generator& gen, int epoch) {
    return mixLoss(net, b, gen, epoch);
  };
  int round = 0;
  auto validate = [&]() { return mixValidation(cfg, net, val, o.split, ++round); };
  double warm_val;
  {
    torch::NoGradGuard ng;
    net->eval();
    warm_val = validate();
  }
  const auto res = runTrainLoop(*net, train, batch_loss, validate, lc);
  const std::string path = covnetModelPath(o.models_dir, kMixModelName, o.split);
  saveModelFile(path, mixMetadata(o, cfg, s, res, covnet_path, warm_val), *net);
  TrainReport rep = trainReportFor(path, res, "val (calibration half) mixture NLL per step");
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "covnet_mix %s: %zu train / %zu val-calibration samples, warm start %.4f, best "
                "epoch %d of %d, val mixture NLL %.4f, %.0f s%s",
                o.split.c_str(), s.train.size, s.val.size, warm_val, rep.best_epoch, rep.epochs_run,
                rep.best_val, rep.seconds, res.resumed ? " (this run, resumed)" : "");
  rep.summary = buf;
  return rep;
}

}  // namespace covnav::prediction::detail
