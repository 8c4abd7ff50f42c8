#pragma once

// Inference of covnav's small trained networks with Eigen (private; no torch here). One scene of
// 1-50 agents is far too small for eager libtorch, whose per-operator overhead (microseconds)
// dominates; these classes run the same arithmetic as GoalNet (goal_net_model.h) and CovNet
// (covariance_net_model.h) as a few matrix products batched over the agents, in float32.
// They are built once from the libtorch modules' parameters (namedWeights() in nn_torch.h) and
// checked against libtorch by tests/prediction/eigen_nn_test.cpp. Layout: activations are
// column-major matrices [features, columns], one column per agent (and time slot or neighbour);
// weights are stored as libtorch stores them, [out, in].

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <string>

#include "networks/nn_data.h"

namespace covnav::prediction::detail {

using NnMatrix = Eigen::MatrixXf;
using NnVector = Eigen::VectorXf;
/// A network's parameters and buffers by libtorch name: a 2-D tensor [r, c] as an r x c matrix,
/// a 1-D tensor [n] as an n x 1 matrix.
using NamedWeights = std::map<std::string, NnMatrix>;

/// torch::nn::Linear: y = W x + b, W [out, in].
struct NnLinear {
  NnMatrix w;
  NnVector b;
  /// Reads <prefix>.weight and <prefix>.bias; throws covnav::Error when missing or misshaped.
  static NnLinear from(const NamedWeights& p, const std::string& prefix);
  int in() const { return static_cast<int>(w.cols()); }
  int out() const { return static_cast<int>(w.rows()); }
  /// y [out, n] = W x + b for x [in, n].
  NnMatrix operator()(const NnMatrix& x) const;
};

/// covnav's Mlp: l2(sigmoid(l1(x))) (dropout is the identity at inference).
struct NnMlp {
  NnLinear l1, l2;
  static NnMlp from(const NamedWeights& p, const std::string& prefix);
  NnMatrix operator()(const NnMatrix& x) const;
};

/// One-layer unidirectional torch::nn::LSTM from zero state, gate order i, f, g, o, both biases.
struct NnLstm {
  NnMatrix w_ih, w_hh;
  NnVector b;  ///< b_ih + b_hh
  static NnLstm from(const NamedWeights& p, const std::string& prefix);
  int hidden() const { return static_cast<int>(w_hh.cols()); }
  /// Runs over x [in, T * n] (time-major: columns t * n .. t * n + n - 1 are step t). Returns the
  /// final hidden state [H, n]; with `seq`, also every step's hidden state [H, T * n].
  NnMatrix run(const NnMatrix& x, int steps, NnMatrix* seq = nullptr) const;
};

/// torch::nn::LSTMCell, gate order i, f, g, o, both biases.
struct NnLstmCell {
  NnMatrix w_ih, w_hh;
  NnVector b;  ///< b_ih + b_hh
  static NnLstmCell from(const NamedWeights& p, const std::string& prefix);
  int hidden() const { return static_cast<int>(w_hh.cols()); }
  /// One step of n columns: x [in, n]; h, c [H, n] updated in place.
  void step(const NnMatrix& x, NnMatrix& h, NnMatrix& c) const;
};

/// torch::nn::GRUCell, gate order r, z, n; n = tanh(W_in x + b_in + r * (W_hn h + b_hn)).
struct NnGruCell {
  NnMatrix w_ih, w_hh;
  NnVector b_ih, b_hh;
  static NnGruCell from(const NamedWeights& p, const std::string& prefix);
  /// One step: h [H, n] <- cell(gi, h), with gi = W_ih x + b_ih [3H, n] precomputed.
  void step(const Eigen::Ref<const NnMatrix>& gi, NnMatrix& h) const;
};

/// libtorch's softplus (beta 1, threshold 20).
inline float nnSoftplus(float x) { return x > 20.0f ? x : std::log1p(std::exp(x)); }

/// Scenes with more agents run in blocks of this many (the matrices of one block stay in cache
/// and below the allocator's trim threshold; every agent's result is the same either way).
inline constexpr std::size_t kNnAgentsPerBlock = 32;

/// CovarianceNet at inference (the CovNet of covariance_net_model.h; posterior and future encoder
/// are training-only and left out). Sizes come from the weights.
class EigenCovNet final {
 public:
  struct Options {
    double dt_s = 0.4;
    double pos_scale_m = 1.0;
    /// The model file's sigma floor (CovNetConfig::sigma_floor_m); no default, the constructor
    /// throws when it is not set.
    double sigma_floor_m = std::numeric_limits<double>::quiet_NaN();
    /// Outputs of the decoder head per step (CovNetConfig::head_outputs): 3 for CovarianceNet;
    /// decode() needs 3, decodeHead() takes any.
    int head_outputs = 3;
  };
  /// Outputs for n agents, each [P, n] (column i = agent i): sigma_x, sigma_y (m), rho.
  struct Output {
    Eigen::ArrayXXf sx, sy, rho;
  };

  EigenCovNet() = default;
  /// Builds from CovNet's named parameters; throws covnav::Error when one is missing or
  /// misshaped.
  EigenCovNet(const NamedWeights& p, const Options& options);

  int zDim() const { return z_dim_; }
  /// E_scene [H, n] of the samples (observation grid, neighbours; base and future unused).
  NnMatrix encode(const SampleSet& s) const;
  /// Prior mean and log variance (clamped to [-8, 8]) of z, each [Z, n].
  std::pair<NnMatrix, NnMatrix> prior(const NnMatrix& e_scene) const;
  /// Decodes n columns: e_scene [H, n], z [Z, n], base means `base` [n, P, 2] row-major,
  /// agent-centric metres (SampleSet::base layout).
  Output decode(const NnMatrix& e_scene, const NnMatrix& z, const float* base, int steps) const;
  /// z at the prior mean (deterministic): CovNet::infer(batch, false).
  Output inferPriorMean(const SampleSet& s) const;
  /// The head's raw outputs [head_outputs, P * n], time-major (column t * n + i is step t of
  /// agent i), with z at the prior mean: CovNet::inferRaw(batch, false).
  NnMatrix inferPriorMeanHead(const SampleSet& s) const;

 private:
  NnMatrix encodeBlock(const SampleSet& s) const;
  NnMatrix decodeHeadBlock(const NnMatrix& e_scene, const NnMatrix& z, const float* base,
                           int steps) const;
  Output decodeBlock(const NnMatrix& e_scene, const NnMatrix& z, const float* base,
                     int steps) const;

  Options opt_;
  int hidden_ = 0, z_dim_ = 0;
  NnLstm pos_enc_, vel_enc_, acc_enc_, nb_lstm_;
  NnLinear nb_embed_, att_q_, att_k_, att_v_, dec_in_;
  NnMlp prior_, head_;
  NnGruCell gru_;
};

/// The transformer goal network at inference (GoalNet of goal_net_model.h): post-norm
/// torch::nn::TransformerEncoderLayer (ReLU feed-forward, LayerNorm eps 1e-5), key padding mask
/// on missing slots.
class EigenGoalNet final {
 public:
  struct Options {
    int heads = 4;
    double dt_s = 0.4;
    double pos_scale_m = 1.0;
    int pred_len = 12;
  };

  EigenGoalNet() = default;
  /// Builds from GoalNet's named parameters and buffers (pos_enc); throws covnav::Error when one
  /// is missing or misshaped.
  EigenGoalNet(const NamedWeights& p, const Options& options);

  /// Predicted goals [2, n], agent-centric metres: GoalNet::forward.
  NnMatrix goals(const SampleSet& s) const;

 private:
  NnMatrix goalsBlock(const SampleSet& s) const;

  struct Layer {
    NnMatrix in_w;  ///< [3d, d]: query, key, value projections
    NnVector in_b;
    NnLinear out, ff1, ff2;
    NnVector norm1_w, norm1_b, norm2_w, norm2_b;
  };
  /// One encoder layer over x [d, n * T] (sample-major: sample i owns columns i * T ..), keys
  /// with pad(i, t) true ignored; returns the outputs of the query columns `query` (one index
  /// into x per output column).
  NnMatrix layer(const Layer& l, const NnMatrix& x, const Eigen::Array<bool, -1, -1>& pad, int T,
                 const std::vector<int>& query) const;

  Options opt_;
  int d_ = 0;
  NnLinear embed_, head1_, head2_;
  NnMatrix pos_enc_;  ///< [T, d]
  std::vector<Layer> layers_;
};

}  // namespace covnav::prediction::detail
