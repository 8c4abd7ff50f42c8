#pragma once

// Social-LSTM at inference with Eigen (private; no torch here): the SocialLstm of
// social_lstm_model.h stepped over one scene, batched over its agents (and over several rollout
// copies of the scene at once). Checked against libtorch by tests/prediction/baselines_test.cpp.

#include <limits>

#include "networks/eigen_nn.h"
#include "networks/nn_scene_data.h"

namespace covnav::prediction::detail {

class EigenSocialLstm final {
 public:
  struct Options {
    int obs_len = 8;
    int grid = 4;
    double cell_m = 1.0;
    double step_scale_m = 1.0;
    /// The model file's floor; no default (the constructor throws when it is not set).
    double sigma_floor_m = std::numeric_limits<double>::quiet_NaN();
  };
  /// For the predicted slots obs_len .. obs_len + steps - 1 ([steps, copies * A], column
  /// r * A + a = copy r of agent a): the rolled-out positions, the means of the one-step
  /// Gaussians that produced them (metres from the scene origin), and their sigmas (m) and rho.
  struct Output {
    Eigen::ArrayXXf pos_x, pos_y, mean_x, mean_y, sx, sy, rho;
  };

  EigenSocialLstm() = default;
  /// Builds from SocialLstm's named parameters; throws covnav::Error when one is missing or
  /// misshaped.
  EigenSocialLstm(const NamedWeights& p, const Options& options);

  /// SocialLstm::rollout on `copies` copies of the single scene of `scene` (obs_len slots).
  /// `eps` (nullptr: mean rollouts) holds standard normals [copies, A, obs_len + steps - 1, 2].
  Output rollout(const SceneSet& scene, int steps, const float* eps, int copies) const;

 private:
  Options opt_;
  int hidden_ = 0, embed_ = 0;
  NnLinear pos_embed_, social_embed_, head_;  ///< social_embed_.w: [E, G * G * H]
  NnLstmCell cell_;
};

}  // namespace covnav::prediction::detail
