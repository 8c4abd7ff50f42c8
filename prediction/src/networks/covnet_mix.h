#pragma once

// covnet_mix's mixture head (private; covnet_mix.cpp and the network tests): CovarianceNet whose
// decoder head emits kMixComponents Gaussians per step (covnet_mix.cpp has the design).

#include <string>

#include "covnav/core/gaussian_mixture.h"
#include "networks/covariance_net_model.h"

namespace covnav::prediction::detail {

inline constexpr const char* kMixModelName = "covnet_mix";
inline constexpr int kMixComponents = 3;        ///< stays, moves, moves elsewhere
inline constexpr int kOutputsPerComponent = 6;  ///< offset x, y, sigma_x, sigma_y, rho, logit
/// Initial logits of the warm start: weights about 0.03 / 0.86 / 0.12.
inline constexpr double kInitialLogits[kMixComponents] = {-2.0, 1.5, -0.5};

/// Mixture parameters in agent-centric metres: log weights [B,P,K], means [B,P,K,2], sigma_x,
/// sigma_y (floored), rho [B,P,K].
struct MixOut {
  torch::Tensor log_w, mean, sx, sy, rho;
};

/// From raw head outputs [B,P,6K] and base means [B,P,2]: component 0 at the origin (the last
/// observed position), 1 at the base mean, 2.. at the base mean plus offset * pos_scale.
MixOut mixOf(const CovNetConfig& cfg, const torch::Tensor& raw, const torch::Tensor& base);

/// The mixture NLL [B,P] (nats) of the true positions fut [B,P,2], log-sum-exp over components:
/// the libtorch loss, checked against core::GaussianMixture2::logPdf by the network tests.
torch::Tensor mixtureNll(const MixOut& mix, const torch::Tensor& fut);

/// The same mixture for one agent and step from its 6K raw floats (the inference path), world
/// frame: base_m is the agent-centric base mean, origin_world the last observed position.
core::GaussianMixture2 mixtureFromRaw(const CovNetConfig& cfg, const float* raw, int components,
                                      const Eigen::Vector2d& base_m,
                                      const Eigen::Vector2d& origin_world);

/// Copies a trained covnet (file `covnet_path` of `model_set`) into a mixture network: every
/// tensor but the head's last layer as it is; that layer's sigma and rho rows into every
/// component, zero offsets, kInitialLogits as the logit biases.
void warmStart(CovNet& mix, const std::string& covnet_path, const std::string& model_set);

}  // namespace covnav::prediction::detail
