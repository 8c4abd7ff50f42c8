#pragma once

// Social-LSTM's network (private; included by social_lstm.cpp and its tests). Alahi et al.,
// "Social LSTM: Human Trajectory Prediction in Crowded Spaces", CVPR 2016. docs/social_lstm.md
// describes the architecture, the differences from the paper and every setting.

#include <string>
#include <vector>

#include "networks/covariance_net_model.h"  // gaussianNll, mahalanobisSq, CovOut
#include "networks/nn_scene_data.h"
#include "networks/nn_torch.h"

namespace covnav::prediction::detail {

inline constexpr const char* kSocialLstmModelName = "social_lstm";
/// Epochs of `covnav train social_lstm` without --epochs (sized to about 20 minutes per split on
/// one thread of the shared machine; models/README.md has each run's time).
inline constexpr int kSocialLstmDefaultEpochs = 6;
/// Rollouts of social_lstm_sampled without PredictorOptions::samples.
inline constexpr int kSocialLstmDefaultSamples = 20;
/// Seed of social_lstm_sampled's normals without PredictorOptions::seed.
inline constexpr unsigned kSocialLstmDefaultSeed = 12345;

struct SocialLstmConfig {
  int obs_len = 8;
  int pred_len = 12;
  double dt_s = 0.4;
  int embed = 32;               ///< spatial and social embedding sizes
  int hidden = 64;              ///< LSTM state
  int grid = 4;                 ///< the social grid is grid x grid cells centred on the agent
  double cell_m = 1.0;          ///< cell side (the grid spans grid * cell_m metres)
  double sigma_floor_m = 0.01;  ///< floor of the one-step standard deviations
  double step_scale_m = 1.0;    ///< displacements are divided by it (the train set's RMS step)
};
// The one field list of the "config" object in social_lstm model files (missing keys: defaults).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(SocialLstmConfig, obs_len, pred_len, dt_s, embed,
                                                hidden, grid, cell_m, sigma_floor_m, step_scale_m)

/// Scenes padded to their largest agent count. pos [S,N,L,2] metres from the scene origin,
/// mask [S,N,L], target [S,N], present [S,N] (1 for a real agent, 0 for padding).
struct SceneBatch {
  torch::Tensor pos, mask, target, present;
  int64_t scenes() const { return pos.size(0); }
};

/// The scenes `scenes` of a set as one padded batch.
SceneBatch toSceneBatch(const SceneSet& set, const std::vector<std::size_t>& scenes);
/// Every scene as copies: copy r of scene s is batch scene s * copies + r.
SceneBatch replicateScenes(const SceneBatch& b, int64_t copies);
/// Rotates each scene about its origin by its own angle [S] (rad).
SceneBatch rotateScenes(const SceneBatch& b, const torch::Tensor& angles);

/// What a rollout gives for the predicted slots obs_len .. obs_len + steps - 1 of every agent:
/// pos [S,N,P,2] the rolled-out positions (means, or samples with noise), cond_mean [S,N,P,2] the
/// mean of the one-step Gaussian that produced each (equal to pos without noise), and its
/// sigma_x, sigma_y (m) and rho [S,N,P].
struct SocialRollout {
  torch::Tensor pos, cond_mean, sx, sy, rho;
};

struct SocialLstmImpl : torch::nn::Module {
  explicit SocialLstmImpl(const SocialLstmConfig& c)
      : cfg(c),
        pos_embed(register_module("pos_embed", torch::nn::Linear(3, c.embed))),
        social_embed(register_module("social_embed",
                                     torch::nn::Linear(c.grid * c.grid * c.hidden, c.embed))),
        cell(register_module("cell", torch::nn::LSTMCell(2 * c.embed, c.hidden))),
        head(register_module("head", torch::nn::Linear(c.hidden, 5))) {}

  /// The social pooling tensor [S*N, G*G*H]: for agent i, the sum of the hidden states h
  /// [S*N, H] of the other active agents j of its scene whose position x [S,N,2] lies in cell
  /// (gx, gy) of the grid centred on i, gx = floor((x_j - x_i) / cell + G / 2) (column block
  /// gx * G + gy). `active` [S,N] bool.
  torch::Tensor pool(const torch::Tensor& h, const torch::Tensor& x, const torch::Tensor& active) {
    const int64_t S = x.size(0), N = x.size(1), G = cfg.grid, H = cfg.hidden;
    const auto rel = x.unsqueeze(1) - x.unsqueeze(2);  // [S,i,j,2] = x_j - x_i
    const auto g =
        torch::floor(rel * static_cast<float>(1.0 / cfg.cell_m) + static_cast<float>(G) / 2.0f);
    const auto inside = ((g >= 0) & (g < static_cast<float>(G))).all(-1);
    const auto not_self = ~torch::eye(N, torch::kBool).unsqueeze(0);
    const auto valid = inside & active.unsqueeze(2) & active.unsqueeze(1) & not_self;
    auto pooled = torch::zeros({S * N * G * G, H});
    const auto idx = valid.nonzero();  // [Q, 3]: s, i, j
    if (idx.size(0) > 0) {
      const auto s = idx.select(1, 0), i = idx.select(1, 1), j = idx.select(1, 2);
      const auto gs = g.index({s, i, j}).to(torch::kLong);  // [Q, 2]
      const auto row = (s * N + i) * (G * G) + gs.select(1, 0) * G + gs.select(1, 1);
      pooled = pooled.index_add(0, row, h.index_select(0, s * N + j));
    }
    return pooled.view({S * N, G * G * H});
  }

  /// One step of every agent: inputs x [S,N,2] (positions), d [S,N,2] (displacement from the
  /// previous slot, m), flag [S,N] (1 where d is known), active [S,N] bool. Updates h, c [S*N, H]
  /// of the active agents and returns the raw head outputs [S*N, 5].
  torch::Tensor step(const torch::Tensor& x, const torch::Tensor& d, const torch::Tensor& flag,
                     const torch::Tensor& active, torch::Tensor& h, torch::Tensor& c) {
    const int64_t SN = x.size(0) * x.size(1);
    const auto pooled = pool(h, x, active);
    const auto in_pos = torch::cat(
        {d.reshape({SN, 2}) * static_cast<float>(1.0 / cfg.step_scale_m), flag.reshape({SN, 1})},
        -1);
    const auto e = torch::cat(
        {torch::relu(pos_embed->forward(in_pos)), torch::relu(social_embed->forward(pooled))}, -1);
    const auto [h2, c2] = cell->forward(e, std::make_tuple(h, c));
    const auto a = active.reshape({SN, 1});
    h = torch::where(a, h2, h);
    c = torch::where(a, c2, c);
    return head->forward(h);
  }

  /// The one-step Gaussian of raw outputs [.., 5]: mean displacement (m), sigmas (m), rho.
  CovOut gaussian(const torch::Tensor& raw, torch::Tensor* mu) const {
    const float s = static_cast<float>(cfg.step_scale_m);
    *mu = raw.narrow(-1, 0, 2) * s;
    CovOut g;
    g.sx = torch::nn::functional::softplus(raw.select(-1, 2)) * s + cfg.sigma_floor_m;
    g.sy = torch::nn::functional::softplus(raw.select(-1, 3)) * s + cfg.sigma_floor_m;
    g.rho = torch::tanh(raw.select(-1, 4)) * 0.995;
    return g;
  }

  /// Training: teacher forcing over every slot; returns the summed one-step NLL of the next
  /// displacement over the agent-slots present at t and t + 1, and their count.
  std::pair<torch::Tensor, torch::Tensor> teacherForcedNll(const SceneBatch& b) {
    const int64_t S = b.scenes(), N = b.pos.size(1), L = b.pos.size(2);
    auto h = torch::zeros({S * N, cfg.hidden}), c = torch::zeros({S * N, cfg.hidden});
    auto total = torch::zeros({});
    auto count = torch::zeros({});
    for (int64_t t = 0; t + 1 < L; ++t) {
      const auto m = b.mask.select(2, t);
      const auto x = b.pos.select(2, t);
      const auto flag = t > 0 ? m * b.mask.select(2, t - 1) : torch::zeros_like(m);
      const auto d =
          t > 0 ? (x - b.pos.select(2, t - 1)) * flag.unsqueeze(-1) : torch::zeros_like(x);
      const auto raw = step(x, d, flag, m > 0.5, h, c);
      torch::Tensor mu;
      CovOut g = gaussian(raw, &mu);
      const auto w = (m * b.mask.select(2, t + 1)).reshape({S * N, 1});
      const auto e = (b.pos.select(2, t + 1) - x).reshape({S * N, 1, 2}) - mu.unsqueeze(1);
      g.sx = g.sx.unsqueeze(1);
      g.sy = g.sy.unsqueeze(1);
      g.rho = g.rho.unsqueeze(1);
      total = total + (gaussianNll(g, e) * w).sum();
      count = count + w.sum();
    }
    return {total, count};
  }

  /// Inference: the observed slots 0 .. obs_len - 1 of b as inputs where observed, then every
  /// agent rolled out from its last observed slot for `steps` slots after obs_len - 1, each new
  /// position the previous one plus the predicted displacement (its mean, plus the Cholesky
  /// factor times the standard normals `eps` [S,N,obs_len + steps - 1,2] when given).
  SocialRollout rollout(const SceneBatch& b, int steps, const torch::Tensor& eps = {}) {
    const int64_t S = b.scenes(), N = b.pos.size(1), T = cfg.obs_len;
    auto h = torch::zeros({S * N, cfg.hidden}), c = torch::zeros({S * N, cfg.hidden});
    // The last observed slot of every agent (-1 for padding).
    const auto slots = torch::arange(T).to(torch::kFloat32).view({1, 1, T});
    const auto obs_mask = b.mask.narrow(2, 0, T);
    const auto last = torch::where(b.present > 0.5, (obs_mask * (slots + 1)).amax(2) - 1.0,
                                   torch::full({S, N}, -1.0));
    const auto present = b.present > 0.5;
    auto x_prev = torch::zeros({S, N, 2}), x_pred = torch::zeros({S, N, 2}),
         d_pred = torch::zeros({S, N, 2});
    std::vector<torch::Tensor> pos, cond, sx, sy, rho;
    for (int64_t t = 0; t + 1 < T + steps; ++t) {
      const auto observed = t < T ? b.mask.select(2, t) > 0.5 : torch::zeros({S, N}, torch::kBool);
      const auto rolled = present & (last < static_cast<float>(t)) & ~observed;
      const auto active = observed | rolled;
      const auto x_obs = t < T ? b.pos.select(2, t) : torch::zeros({S, N, 2});
      const auto prev_obs =
          t > 0 && t < T ? b.mask.select(2, t) * b.mask.select(2, t - 1) : torch::zeros({S, N});
      const auto x = torch::where(observed.unsqueeze(-1), x_obs, x_pred);
      const auto flag = torch::where(observed, prev_obs, rolled.to(torch::kFloat32));
      const auto d =
          torch::where(observed.unsqueeze(-1), (x_obs - x_prev) * prev_obs.unsqueeze(-1), d_pred);
      const auto raw = step(x, d, flag, active, h, c).view({S, N, 5});
      torch::Tensor mu;
      const CovOut g = gaussian(raw, &mu);
      auto disp = mu;
      if (eps.defined()) {
        const auto e0 = eps.select(2, t).select(-1, 0), e1 = eps.select(2, t).select(-1, 1);
        const auto nx = g.sx * e0;
        const auto ny = g.sy * (g.rho * e0 + torch::sqrt(1.0 - g.rho * g.rho) * e1);
        disp = mu + torch::stack({nx, ny}, -1);
      }
      x_prev = torch::where(active.unsqueeze(-1), x, x_prev);
      x_pred = x + disp;
      d_pred = disp;
      if (t + 1 >= T) {
        pos.push_back(x_pred);
        cond.push_back(x + mu);
        sx.push_back(g.sx);
        sy.push_back(g.sy);
        rho.push_back(g.rho);
      }
    }
    return {torch::stack(pos, 2), torch::stack(cond, 2), torch::stack(sx, 2), torch::stack(sy, 2),
            torch::stack(rho, 2)};
  }

  SocialLstmConfig cfg;
  torch::nn::Linear pos_embed, social_embed;
  torch::nn::LSTMCell cell;
  torch::nn::Linear head;
};
TORCH_MODULE(SocialLstm);

/// The training loss of a batch: the mean one-step NLL per agent-slot (teacher forcing); with
/// `augment`, every scene rotated by a random angle first.
inline torch::Tensor socialLstmLoss(SocialLstm& net, const SceneBatch& b, torch::Generator& gen,
                                    bool augment) {
  const SceneBatch r = augment ? rotateScenes(b, torch::rand({b.scenes()}, gen) * (2 * M_PI)) : b;
  const auto [total, count] = net->teacherForcedNll(r);
  return total / count.clamp_min(1.0);
}

}  // namespace covnav::prediction::detail
