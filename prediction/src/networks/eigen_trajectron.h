#pragma once

// The Trajectron++-style CVAE at inference with Eigen (private; no torch here): the Trajectron
// of trajectron_model.h, its encoder batched over the agents and its decoder over agents x
// latent categories. Checked against libtorch by tests/prediction/trajectron_test.cpp.

#include <limits>

#include "networks/eigen_nn.h"
#include "networks/nn_data.h"

namespace covnav::prediction::detail {

class EigenTrajectron final {
 public:
  struct Options {
    double dt_s = 0.4;
    double pos_scale_m = 1.0;
    double neighbour_radius_m = 3.0;
    /// The model file's floor; no default (the constructor throws when it is not set).
    double sigma_floor_mps = std::numeric_limits<double>::quiet_NaN();
  };
  /// For n agents and Z categories: weights [Z, n] (the prior), and per step [P, Z * n] (column
  /// z * n + i = category z of agent i) the agent-centric position means (m) and covariance
  /// entries (m^2).
  struct Output {
    Eigen::ArrayXXd weights;
    Eigen::ArrayXXf mean_x, mean_y, xx, xy, yy;
  };

  EigenTrajectron() = default;
  /// Builds from Trajectron's named parameters; throws covnav::Error when one is missing or
  /// misshaped.
  EigenTrajectron(const NamedWeights& p, const Options& options);

  int latent() const { return latent_; }
  /// E_x [hist + edge, n] (Trajectron::encode).
  NnMatrix encode(const SampleSet& s) const;
  /// Trajectron::infer for `steps` steps.
  Output infer(const SampleSet& s, int steps) const;

 private:
  NnMatrix encodeBlock(const SampleSet& s) const;
  Output inferBlock(const SampleSet& s, int steps) const;

  Options opt_;
  int latent_ = 0, x_dim_ = 0, dec_hidden_ = 0;
  NnLstm hist_, edge_;
  NnLinear att_q_, att_k_, att_v_, prior1_, prior2_, dec_init_, head_;
  NnGruCell gru_;
  NnMatrix w_const_, w_a_;  ///< the GRU's input weights split: [E_x, z] and the velocity
};

}  // namespace covnav::prediction::detail
