#pragma once

// The Trajectron++-style CVAE (private; included by trajectron.cpp and its tests). Salzmann,
// Ivanovic, Chakravarty, Pavone, "Trajectron++: Dynamically-Feasible Trajectory Forecasting with
// Heterogeneous Data", ECCV 2020. docs/trajectron.md describes the architecture, what differs
// from the original and every setting.

#include <cmath>

#include "networks/nn_torch.h"

namespace covnav::prediction::detail {

inline constexpr const char* kTrajectronModelName = "trajectron";
/// Epochs of `covnav train trajectron` without --epochs (about 20 minutes per split on one
/// thread of the shared machine; models/README.md has each run's time).
inline constexpr int kTrajectronDefaultEpochs = 4;
/// Per-step log-likelihood cap of the training objective (Trajectron++'s log_p_yt_xz_max).
inline constexpr double kTrajectronLogLikelihoodCap = 6.0;
/// Epochs over which the KL weight ramps linearly from 1/kTrajectronKlWarmupEpochs to 1.
inline constexpr int kTrajectronKlWarmupEpochs = 3;

struct TrajectronConfig {
  int obs_len = 8;
  int pred_len = 12;
  double dt_s = 0.4;
  int hist_hidden = 64;             ///< history LSTM
  int edge_hidden = 32;             ///< neighbour (edge) LSTM
  int attention = 32;               ///< additive attention over the edge LSTM's steps
  int future_hidden = 32;           ///< per direction of the future bi-LSTM (posterior only)
  int latent = 25;                  ///< categories of the discrete latent
  int latent_mlp = 32;              ///< hidden layer of the prior and posterior MLPs
  int dec_hidden = 32;              ///< decoder GRU
  double neighbour_radius_m = 3.0;  ///< neighbours within this distance at a slot are summed
  double sigma_floor_mps = 0.05;    ///< floor of the velocity standard deviations
  double pos_scale_m = 1.0;         ///< inputs are divided by it (the train set's RMS position)
};
// The one field list of the "config" object in trajectron model files (missing keys: defaults).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(TrajectronConfig, obs_len, pred_len, dt_s,
                                                hist_hidden, edge_hidden, attention, future_hidden,
                                                latent, latent_mlp, dec_hidden, neighbour_radius_m,
                                                sigma_floor_mps, pos_scale_m)

/// Per-category position Gaussians of a batch: mean [B,Z,P,2] (agent-centric m), covariance
/// entries xx, xy, yy [B,Z,P] (m^2), and the velocity Gaussians they integrate: vel_mean
/// [B,Z,P,2] (m/s), vel_sx, vel_sy, vel_rho [B,Z,P].
struct TrajectronOut {
  torch::Tensor mean, xx, xy, yy, vel_mean, vel_sx, vel_sy, vel_rho;
};

/// Single-integrator dynamics: p_k = p_0 + dt sum_{j<=k} v_j and, the steps' velocities
/// independent, Sigma_p,k = Sigma_p,k-1 + dt^2 Sigma_v,k (Trajectron++'s integrate_distribution
/// with F = [I dt I]). Velocity Gaussians [..., P] (sigmas, rho) and means [..., P, 2]; p_0 = 0.
inline TrajectronOut integrateSingleIntegrator(const torch::Tensor& vel_mean,
                                               const torch::Tensor& sx, const torch::Tensor& sy,
                                               const torch::Tensor& rho, double dt) {
  TrajectronOut o;
  o.vel_mean = vel_mean;
  o.vel_sx = sx;
  o.vel_sy = sy;
  o.vel_rho = rho;
  o.mean = torch::cumsum(vel_mean * dt, -2);
  o.xx = torch::cumsum(sx * sx * (dt * dt), -1);
  o.yy = torch::cumsum(sy * sy * (dt * dt), -1);
  o.xy = torch::cumsum(rho * sx * sy * (dt * dt), -1);
  return o;
}

/// log N(e; 0, [[xx, xy], [xy, yy]]) elementwise for e [..., 2] and entries [...].
inline torch::Tensor gaussianLogPdf(const torch::Tensor& e, const torch::Tensor& xx,
                                    const torch::Tensor& xy, const torch::Tensor& yy) {
  const auto det = xx * yy - xy * xy;
  const auto ex = e.select(-1, 0), ey = e.select(-1, 1);
  const auto q = (yy * ex * ex - 2.0 * xy * ex * ey + xx * ey * ey) / det;
  return -std::log(2 * M_PI) - 0.5 * torch::log(det) - 0.5 * q;
}

struct TrajectronImpl : torch::nn::Module {
  explicit TrajectronImpl(const TrajectronConfig& c)
      : cfg(c),
        hist(register_module("hist", lstm(7, c.hist_hidden))),
        edge(register_module("edge", lstm(7, c.edge_hidden))),
        att_q(register_module("att_q", torch::nn::Linear(c.hist_hidden, c.attention))),
        att_k(register_module("att_k", torch::nn::Linear(c.edge_hidden, c.attention))),
        att_v(register_module("att_v", torch::nn::Linear(c.attention, 1))),
        future(register_module(
            "future",
            torch::nn::LSTM(
                torch::nn::LSTMOptions(4, c.future_hidden).batch_first(true).bidirectional(true)))),
        prior1(register_module("prior1", torch::nn::Linear(xDim(), c.latent_mlp))),
        prior2(register_module("prior2", torch::nn::Linear(c.latent_mlp, c.latent))),
        post1(register_module("post1",
                              torch::nn::Linear(xDim() + 2 * c.future_hidden, c.latent_mlp))),
        post2(register_module("post2", torch::nn::Linear(c.latent_mlp, c.latent))),
        dec_init(register_module("dec_init", torch::nn::Linear(xDim() + c.latent, c.dec_hidden))),
        gru(register_module("gru", torch::nn::GRUCell(xDim() + c.latent + 2, c.dec_hidden))),
        head(register_module("head", torch::nn::Linear(c.dec_hidden, 5))) {}

  int xDim() const { return cfg.hist_hidden + cfg.edge_hidden; }

  static torch::nn::LSTM lstm(int in, int hidden) {
    return torch::nn::LSTM(torch::nn::LSTMOptions(in, hidden).batch_first(true));
  }

  /// The encoder inputs from a batch, observed data only: history [B,T,7] = [pos / s,
  /// vel dt / s, acc dt^2 / s, mask] and edge [B,T,7] = [sum over neighbours within the radius
  /// of their position relative to the agent / s, of their velocity dt / s, their count / 4,
  /// the agent's own vel dt / s]; velocities and accelerations are backward differences of
  /// observed positions (zero where an operand is missing), as nn_torch's differences().
  std::pair<torch::Tensor, torch::Tensor> inputs(const Batch& b) const {
    const double s = cfg.pos_scale_m, dt = cfg.dt_s;
    const auto m = b.obs_mask.unsqueeze(-1);
    const auto [vel, acc] = differences(b.obs, b.obs_mask, dt);
    const auto hist_in = torch::cat({b.obs / s, vel * (dt / s), acc * (dt * dt / s), m}, -1);
    const int64_t B = b.size(), K = b.nb.size(1), T = b.nb.size(2);
    const auto nb_vel = differences(b.nb.reshape({B * K, T, 2}), b.nb_mask.reshape({B * K, T}), dt)
                            .first.reshape({B, K, T, 2});
    const auto rel = b.nb - b.obs.unsqueeze(1);  // [B,K,T,2]
    const auto near = b.nb_mask * b.obs_mask.unsqueeze(1) *
                      (rel.norm(2, -1) <= cfg.neighbour_radius_m).to(torch::kFloat32);  // [B,K,T]
    const auto w = near.unsqueeze(-1);
    const auto edge_in = torch::cat({(rel * w).sum(1) / s, (nb_vel * w).sum(1) * (dt / s),
                                     near.sum(1).unsqueeze(-1) / 4.0, vel * (dt / s)},
                                    -1);
    return {hist_in, edge_in};
  }

  /// E_x [B, hist + edge]: the history LSTM's last state and the attention context over the
  /// edge LSTM's states at every slot (query: the history state).
  torch::Tensor encode(const Batch& b) {
    const auto [hist_in, edge_in] = inputs(b);
    const auto h_hist = std::get<0>(std::get<1>(hist->forward(hist_in))).squeeze(0);  // [B,Hh]
    const auto e_seq = std::get<0>(edge->forward(edge_in));                           // [B,T,He]
    const auto score =
        att_v->forward(torch::tanh(att_q->forward(h_hist).unsqueeze(1) + att_k->forward(e_seq)))
            .squeeze(-1);  // [B,T]
    const auto alpha = torch::softmax(score, -1);
    const auto ctx = (alpha.unsqueeze(-1) * e_seq).sum(1);
    return torch::cat({h_hist, ctx}, -1);
  }

  /// Prior logits [B,Z].
  torch::Tensor priorLogits(const torch::Tensor& x) {
    return prior2->forward(torch::relu(prior1->forward(x)));
  }
  /// Posterior logits [B,Z] from E_x and the future [B,P,2] (agent-centric m).
  torch::Tensor posteriorLogits(const torch::Tensor& x, const torch::Tensor& fut) {
    const double s = cfg.pos_scale_m;
    const auto prev =
        torch::cat({torch::zeros_like(fut.narrow(1, 0, 1)), fut.narrow(1, 0, fut.size(1) - 1)}, 1);
    const auto in = torch::cat({fut / s, (fut - prev) / s}, -1);
    const auto hn = std::get<0>(std::get<1>(future->forward(in)));  // [2,B,Hf]
    const auto e_y = torch::cat({hn[0], hn[1]}, -1);
    return post2->forward(torch::relu(post1->forward(torch::cat({x, e_y}, -1))));
  }

  /// The decoder for every category: Z copies of each sample, z one-hot; the GRU starts at
  /// dec_init([E_x, z]), its input at step k is [E_x, z, a_{k-1} dt / s] with a_{-1} the
  /// agent's last observed velocity and a_k the predicted mean velocity of step k.
  TrajectronOut decode(const torch::Tensor& x, const torch::Tensor& v0, int steps) {
    const int64_t B = x.size(0), Z = cfg.latent, D = xDim(), H = cfg.dec_hidden;
    const double s = cfg.pos_scale_m, dt = cfg.dt_s;
    const auto z = torch::eye(Z).unsqueeze(0).expand({B, Z, Z});
    const auto xz = torch::cat({x.unsqueeze(1).expand({B, Z, D}), z}, -1).reshape({B * Z, D + Z});
    auto h = dec_init->forward(xz);
    // The GRU cell by hand: the input projection of [E_x, z] does not change over the steps.
    const auto w_ih = gru->weight_ih, w_hh = gru->weight_hh;
    const auto gi_const =
        torch::nn::functional::linear(xz, w_ih.narrow(1, 0, D + Z), gru->bias_ih);  // [BZ,3H]
    const auto w_a = w_ih.narrow(1, D + Z, 2);
    auto a = v0.unsqueeze(1).expand({B, Z, 2}).reshape({B * Z, 2}) * (dt / s);
    std::vector<torch::Tensor> raw;
    for (int k = 0; k < steps; ++k) {
      const auto gi = gi_const + torch::nn::functional::linear(a, w_a);
      const auto gh = torch::nn::functional::linear(h, w_hh, gru->bias_hh);
      const auto r = torch::sigmoid(gi.narrow(1, 0, H) + gh.narrow(1, 0, H));
      const auto u = torch::sigmoid(gi.narrow(1, H, H) + gh.narrow(1, H, H));
      const auto n = torch::tanh(gi.narrow(1, 2 * H, H) + r * gh.narrow(1, 2 * H, H));
      h = (1 - u) * n + u * h;
      const auto o = head->forward(h);
      raw.push_back(o);
      a = o.narrow(1, 0, 2);  // the mean velocity, already in units of s / dt
    }
    const auto out = torch::stack(raw, 1).view({B, Z, steps, 5});
    const double v_scale = s / dt;
    const auto mu = out.narrow(-1, 0, 2) * v_scale;
    const auto sx =
        torch::nn::functional::softplus(out.select(-1, 2)) * v_scale + cfg.sigma_floor_mps;
    const auto sy =
        torch::nn::functional::softplus(out.select(-1, 3)) * v_scale + cfg.sigma_floor_mps;
    const auto rho = torch::tanh(out.select(-1, 4)) * 0.995;
    return integrateSingleIntegrator(mu, sx, sy, rho, dt);
  }

  /// The agent's last observed velocity [B,2] (m/s; zero when its last two slots are not both
  /// observed).
  torch::Tensor lastVelocity(const Batch& b) const {
    const auto vel = differences(b.obs, b.obs_mask, cfg.dt_s).first;
    return vel.select(1, vel.size(1) - 1);
  }

  /// Inference: the prior's mixture weights [B,Z] and every category's Gaussians for `steps`
  /// steps (0: pred_len).
  std::pair<torch::Tensor, TrajectronOut> infer(const Batch& b, int steps = 0) {
    const auto x = encode(b);
    return {torch::softmax(priorLogits(x), -1),
            decode(x, lastVelocity(b), steps > 0 ? steps : cfg.pred_len)};
  }

  TrajectronConfig cfg;
  torch::nn::LSTM hist, edge;
  torch::nn::Linear att_q, att_k, att_v;
  torch::nn::LSTM future;
  torch::nn::Linear prior1, prior2, post1, post2, dec_init;
  torch::nn::GRUCell gru;
  torch::nn::Linear head;
};
TORCH_MODULE(Trajectron);

/// Per-step log-likelihoods [B,Z,P] of the true future [B,P,2] under every category.
inline torch::Tensor categoryLogLikelihoods(const TrajectronOut& o, const torch::Tensor& fut) {
  return gaussianLogPdf(fut.unsqueeze(1) - o.mean, o.xx, o.xy, o.yy);
}

/// The per-step mixture NLL [B,P] under weights [B,Z] (what covnav's metrics score).
inline torch::Tensor mixtureNll(const torch::Tensor& weights, const TrajectronOut& o,
                                const torch::Tensor& fut) {
  return -torch::logsumexp(categoryLogLikelihoods(o, fut) + torch::log(weights).unsqueeze(-1), 1);
}

/// The negative ELBO of a batch, averaged over its samples: -(sum_z q(z) sum_k min(log
/// p(y_k | x, z), cap)) + beta(epoch) KL(q || p), the expectation over the 25 categories taken
/// exactly; with `augment`, a random rotation and random history truncation first.
inline torch::Tensor trajectronLoss(Trajectron& net, const Batch& b, torch::Generator& gen,
                                    int epoch, bool augment) {
  Batch r = b;
  if (augment) {
    const auto angles = torch::rand({b.size()}, gen) * (2 * M_PI);
    r = truncateHistories(rotate(b, angles), 0.15, gen);
  }
  const auto x = net->encode(r);
  const auto log_p = torch::log_softmax(net->priorLogits(x), -1);
  const auto log_q = torch::log_softmax(net->posteriorLogits(x, r.fut), -1);
  const auto q = log_q.exp();
  const auto out = net->decode(x, net->lastVelocity(r), net->cfg.pred_len);
  const auto ll = categoryLogLikelihoods(out, r.fut).clamp_max(kTrajectronLogLikelihoodCap).sum(-1);
  const auto kl = (q * (log_q - log_p)).sum(-1);
  const double beta = std::min(1.0, static_cast<double>(epoch + 1) / kTrajectronKlWarmupEpochs);
  return (-(q * ll).sum(-1) + beta * kl).mean();
}

}  // namespace covnav::prediction::detail
