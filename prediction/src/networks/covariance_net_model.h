#pragma once

// CovarianceNet's network (private; included by covariance_net.cpp and its tests).

#include <string>
#include <vector>

#include "covnav/prediction/predictor_registry.h"
#include "networks/networks.h"
#include "networks/nn_torch.h"

namespace covnav::prediction::detail {

inline constexpr const char* kCovNetModelName = "covnet";
/// The sigma floor (m) new CovarianceNet models are trained with (docs/covariance_net.md).
/// Inference always reads the floor of the model file.
inline constexpr double kCovNetTrainingSigmaFloorM = 0.05;

struct CovNetConfig {
  int obs_len = 8;
  int pred_len = 12;
  double dt_s = 0.4;
  int hidden = 64;
  int attention = 32;
  int z_dim = 16;
  double dropout = 0.1;
  double sigma_floor_m = kCovNetTrainingSigmaFloorM;
  double pos_scale_m = 1.0;
  std::string base = "sfm_goal";  ///< the mean predictor the covariances are trained around
  /// Outputs of the decoder head per step: 3 (sigma_x, sigma_y, rho) for CovarianceNet,
  /// 6 per component for the mixture head of covnet_mix (covnet_mix.h).
  int head_outputs = 3;
};
// The one field list of the "config" object in covnet model files (missing keys: defaults).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(CovNetConfig, obs_len, pred_len, dt_s, hidden,
                                                attention, z_dim, dropout, sigma_floor_m,
                                                pos_scale_m, base, head_outputs)

/// The paper's MLP: two fully connected layers with dropout and a sigmoid between them.
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, int hid, int out, double p)
      : l1(register_module("l1", torch::nn::Linear(in, hid))),
        l2(register_module("l2", torch::nn::Linear(hid, out))),
        drop(register_module("drop", torch::nn::Dropout(p))) {}
  torch::Tensor forward(const torch::Tensor& x) {
    return l2->forward(torch::sigmoid(drop->forward(l1->forward(x))));
  }
  torch::nn::Linear l1, l2;
  torch::nn::Dropout drop;
};
TORCH_MODULE(Mlp);

inline torch::nn::LSTM lstm(int in, int hidden) {
  return torch::nn::LSTM(torch::nn::LSTMOptions(in, hidden).batch_first(true));
}

/// Outputs of the network for a batch: sigma_x, sigma_y [B,P] in metres, rho [B,P].
struct CovOut {
  torch::Tensor sx, sy, rho;
};

struct CovNetImpl : torch::nn::Module {
  explicit CovNetImpl(const CovNetConfig& c)
      : cfg(c),
        pos_enc(register_module("pos_enc", lstm(3, c.hidden))),
        vel_enc(register_module("vel_enc", lstm(3, c.hidden))),
        acc_enc(register_module("acc_enc", lstm(3, c.hidden))),
        nb_embed(register_module("nb_embed", torch::nn::Linear(2, c.hidden))),
        att_q(register_module("att_q", torch::nn::Linear(c.hidden, c.attention))),
        att_k(register_module("att_k", torch::nn::Linear(c.hidden, c.attention))),
        att_v(register_module("att_v", torch::nn::Linear(c.attention, 1))),
        nb_lstm(register_module("nb_lstm", lstm(c.hidden + 1, c.hidden))),
        fut_enc(register_module("fut_enc", lstm(2, c.hidden))),
        prior(register_module("prior", Mlp(c.hidden, c.hidden, 2 * c.z_dim, c.dropout))),
        posterior(
            register_module("posterior", Mlp(2 * c.hidden, c.hidden, 2 * c.z_dim, c.dropout))),
        dec_in(register_module("dec_in", torch::nn::Linear(2 + c.z_dim, c.hidden))),
        gru(register_module("gru", torch::nn::GRUCell(c.hidden, c.hidden))),
        head(register_module("head", Mlp(c.hidden, c.hidden, c.head_outputs, c.dropout))) {}

  /// Final hidden state [B,H] of an LSTM over [B,T,F].
  static torch::Tensor lastHidden(torch::nn::LSTM& l, const torch::Tensor& x) {
    auto out = l->forward(x);
    return std::get<0>(std::get<1>(out)).squeeze(0);
  }

  /// E_scene [B,H] and the trajectory encoder's outputs.
  torch::Tensor encode(const Batch& b) {
    const double s = cfg.pos_scale_m;
    const auto m = b.obs_mask.unsqueeze(-1);  // [B,T,1]
    const auto [vel, acc] = differences(b.obs, b.obs_mask, cfg.dt_s);
    const auto pos_in = torch::cat({b.obs / s, m}, -1);
    auto pos_out = pos_enc->forward(pos_in);
    const auto pos_seq = std::get<0>(pos_out);  // [B,T,H]
    const auto h_traj = std::get<0>(std::get<1>(pos_out)).squeeze(0);
    const auto v_mask = (vel.abs().sum(-1, true) > 0).to(torch::kFloat32);
    const auto h_vel = lastHidden(vel_enc, torch::cat({vel * (cfg.dt_s / s), m}, -1));
    const auto h_acc = lastHidden(acc_enc, torch::cat({acc * (cfg.dt_s * cfg.dt_s / s), m}, -1));
    (void)v_mask;
    const auto e_hist = h_traj + h_vel + h_acc;
    // Additive attention of the agent (query: its trajectory state at t) over its neighbours'
    // relative positions at t; masked neighbours get exactly zero weight.
    const auto keys = torch::tanh(nb_embed->forward(b.nb / s));                      // [B,K,T,H]
    const auto q = att_q->forward(pos_seq).unsqueeze(1);                             // [B,1,T,A]
    auto score = att_v->forward(torch::tanh(q + att_k->forward(keys))).squeeze(-1);  // [B,K,T]
    const auto valid = b.nb_mask > 0.5;
    const auto masked = score.masked_fill(~valid, -1e30);
    const auto mx = std::get<0>(masked.max(1, true));                        // [B,1,T]
    const auto w = torch::exp((score - mx).masked_fill(~valid, -INFINITY));  // 0 where masked
    const auto alpha = w / (w.sum(1, true) + 1e-12);
    const auto ctx = (alpha.unsqueeze(-1) * keys).sum(1);                // [B,T,H]
    const auto any_nb = valid.any(1).to(torch::kFloat32).unsqueeze(-1);  // [B,T,1]
    const auto e_neigh = lastHidden(nb_lstm, torch::cat({ctx, any_nb}, -1));
    return e_hist + e_neigh;
  }

  static std::pair<torch::Tensor, torch::Tensor> split(const torch::Tensor& x, int z) {
    return {x.narrow(-1, 0, z), x.narrow(-1, z, z).clamp(-8.0, 8.0)};  // mu, log variance
  }

  /// The head's raw outputs [B,P,head_outputs] for codes z and base means [B,P,2].
  torch::Tensor decodeRaw(const torch::Tensor& e_scene, const torch::Tensor& z,
                          const torch::Tensor& base) {
    const double s = cfg.pos_scale_m;
    auto h = e_scene;
    auto prev = torch::zeros({e_scene.size(0), 2});
    std::vector<torch::Tensor> o;
    for (int t = 0; t < cfg.pred_len; ++t) {
      const auto in = torch::relu(dec_in->forward(torch::cat({prev / s, z}, -1)));
      h = gru->forward(in, h);
      o.push_back(head->forward(h));
      prev = base.select(1, t);
    }
    return torch::stack(o, 1);  // [B,P,out]
  }

  /// sigma_x, sigma_y (positive, floored, metres) and rho from three raw outputs [B,P,>=3]
  /// starting at column `first`.
  CovOut covOutOf(const torch::Tensor& out, int64_t first = 0) const {
    const double s = cfg.pos_scale_m;
    CovOut c;
    c.sx = torch::nn::functional::softplus(out.select(2, first)) * s + cfg.sigma_floor_m;
    c.sy = torch::nn::functional::softplus(out.select(2, first + 1)) * s + cfg.sigma_floor_m;
    c.rho = torch::tanh(out.select(2, first + 2)) * 0.995;
    return c;
  }

  CovOut decode(const torch::Tensor& e_scene, const torch::Tensor& z, const torch::Tensor& base) {
    return covOutOf(decodeRaw(e_scene, z, base));
  }

  /// Raw head outputs with z at the prior mean (deterministic), or a sample of the prior.
  torch::Tensor inferRaw(const Batch& b, bool sample, torch::Generator* gen = nullptr) {
    const auto e = encode(b);
    auto [mu, logvar] = split(prior->forward(e), cfg.z_dim);
    auto z = mu;
    if (sample) z = mu + torch::exp(0.5 * logvar) * torch::randn(mu.sizes(), *gen);
    return decodeRaw(e, z, b.base);
  }

  /// Inference with z at the prior mean (deterministic), or a sample of the prior.
  CovOut infer(const Batch& b, bool sample, torch::Generator* gen = nullptr) {
    return covOutOf(inferRaw(b, sample, gen));
  }

  /// One training pass in raw outputs: z from the posterior (reparametrized), z at the prior
  /// mean (the inference path), and the KL [B] between posterior and prior.
  struct RawTrainOut {
    torch::Tensor posterior, prior_mean, kl;
  };
  RawTrainOut trainForwardRaw(const Batch& b, torch::Generator& gen) {
    const auto e = encode(b);
    const auto e_fut = lastHidden(fut_enc, b.fut / cfg.pos_scale_m);
    auto [mu_p, lv_p] = split(prior->forward(e), cfg.z_dim);
    auto [mu_q, lv_q] = split(posterior->forward(torch::cat({e, e_fut}, -1)), cfg.z_dim);
    const auto z = mu_q + torch::exp(0.5 * lv_q) * torch::randn(mu_q.sizes(), gen);
    const auto kl =
        0.5 *
        (lv_p - lv_q + (torch::exp(lv_q) + (mu_q - mu_p).pow(2)) / torch::exp(lv_p) - 1.0).sum(-1);
    return {decodeRaw(e, z, b.base), decodeRaw(e, mu_p, b.base), kl};
  }

  /// What one training pass gives: the outputs with z drawn from the posterior, the outputs
  /// with z at the prior mean (the inference path) and the KL [B] between the two.
  struct TrainOut {
    CovOut posterior, prior_mean;
    torch::Tensor kl;
  };

  /// Training: z from the posterior (reparametrized) and at the prior mean, and the KL.
  TrainOut trainForward(const Batch& b, torch::Generator& gen) {
    const auto r = trainForwardRaw(b, gen);
    return {covOutOf(r.posterior), covOutOf(r.prior_mean), r.kl};
  }

  CovNetConfig cfg;
  torch::nn::LSTM pos_enc, vel_enc, acc_enc;
  torch::nn::Linear nb_embed, att_q, att_k, att_v;
  torch::nn::LSTM nb_lstm, fut_enc;
  Mlp prior, posterior;
  torch::nn::Linear dec_in;
  torch::nn::GRUCell gru;
  Mlp head;
};
TORCH_MODULE(CovNet);

/// Gaussian NLL [B,P] of the true offsets e = fut - base under (sx, sy, rho).
inline torch::Tensor gaussianNll(const CovOut& c, const torch::Tensor& e) {
  const auto ex = e.select(2, 0) / c.sx, ey = e.select(2, 1) / c.sy;
  const auto one_m = 1.0 - c.rho * c.rho;
  const auto q = (ex * ex + ey * ey - 2.0 * c.rho * ex * ey) / one_m;
  return std::log(2 * M_PI) + torch::log(c.sx) + torch::log(c.sy) + 0.5 * torch::log(one_m) +
         0.5 * q;
}

/// Squared Mahalanobis distance [B,P].
inline torch::Tensor mahalanobisSq(const CovOut& c, const torch::Tensor& e) {
  const auto ex = e.select(2, 0) / c.sx, ey = e.select(2, 1) / c.sy;
  return (ex * ex + ey * ey - 2.0 * c.rho * ex * ey) / (1.0 - c.rho * c.rho);
}

constexpr double kCovNetAlpha = 1.0;      ///< NLL weight of the loss alpha * NLL + beta * KL
constexpr int kCovNetKlWarmupEpochs = 5;  ///< beta ramps linearly from 1/5 to 1 over these epochs
/// Weight of the NLL with z at the prior mean in the hybrid objective (Sohn et al. 2015, sec. 4.2):
/// NLL = (1 - g) NLL(z ~ posterior) + g NLL(z = prior mean). Without it the decoder only ever
/// sees posterior codes, which know the future, and the prior-mean path used at inference grows
/// overconfident (docs/covariance_net.md).
constexpr double kCovNetPriorNllWeight = 0.5;

/// The training loss of one batch: alpha * hybrid NLL (summed over the steps) + beta(epoch) * KL,
/// averaged over the batch; with `augment`, a random rotation and random history truncation first.
inline torch::Tensor covnetLoss(CovNet& net, const Batch& b, torch::Generator& gen, int epoch,
                                bool augment) {
  Batch r = b;
  if (augment) {
    const auto angles = torch::rand({b.size()}, gen) * (2 * M_PI);
    r = truncateHistories(rotate(b, angles), 0.15, gen);
  }
  const auto out = net->trainForward(r, gen);
  const auto err = r.fut - r.base;
  const auto nll = (1.0 - kCovNetPriorNllWeight) * gaussianNll(out.posterior, err).sum(1) +
                   kCovNetPriorNllWeight * gaussianNll(out.prior_mean, err).sum(1);
  const double beta = std::min(1.0, static_cast<double>(epoch + 1) / kCovNetKlWarmupEpochs);
  return (kCovNetAlpha * nll + beta * out.kl).mean();
}

/// A CovarianceNet-family model file loaded for inference: its metadata, config (the sigma
/// floor from the file), the libtorch network in eval mode, its Eigen twin (backend kEigen
/// only) and the base predictor of the same model set. Throws covnav::Error naming the file.
struct LoadedCovNet {
  nlohmann::json meta;
  CovNetConfig cfg;
  CovNet net{nullptr};
  EigenCovNet eigen;
  std::unique_ptr<Predictor> base;
};
LoadedCovNet loadCovNetModel(const std::string& path, const std::string& model_name,
                             const PredictorConfig& config, NetworkBackend backend);

/// The samples a CovarianceNet-family trainer learns from: the targets of the train and val
/// windows, each with the agent-centric means of the base predictor `base_name` of o.split.
struct CovNetSamples {
  SampleSet train, val;
};
/// Throws covnav::Error "<what> training: no samples" when either set is empty.
CovNetSamples covnetTrainingSamples(const TrainOptions& o, const std::string& base_name,
                                    const std::vector<Window>& train_w,
                                    const std::vector<Window>& val_w, const std::string& what);

}  // namespace covnav::prediction::detail
