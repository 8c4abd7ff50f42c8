#pragma once

// The transformer goal network (private; included by goal_transformer.cpp and its tests).
// docs/goal_predictor.md describes it.

#include <cmath>

#include "networks/nn_torch.h"

namespace covnav::prediction::detail {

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
};
// The one field list of the "config" object in goal model files (missing keys: defaults).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GoalNetConfig, obs_len, pred_len, dt_s, d_model,
                                                heads, layers, ff, dropout, pos_scale_m)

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

}  // namespace covnav::prediction::detail
