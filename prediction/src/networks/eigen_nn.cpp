// Eigen inference of GoalNet and CovNet; the libtorch modules they mirror are in goal_net_model.h
// and covariance_net_model.h, the parity tests in tests/prediction/eigen_nn_test.cpp.
#include "networks/eigen_nn.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "covnav/core/error.h"
#include "networks/history_steps.h"
#include "networks/network_backend.h"
#include "networks/nn_kernels.h"

namespace covnav::prediction::detail {

namespace {

using Eigen::Index;

/// The parameter `name` with the given shape (-1: any); throws covnav::Error naming it otherwise.
const NnMatrix& param(const NamedWeights& p, const std::string& name, Index rows, Index cols) {
  const auto it = p.find(name);
  if (it == p.end()) throw Error("network weights: parameter '" + name + "' is missing");
  const NnMatrix& m = it->second;
  if ((rows >= 0 && m.rows() != rows) || (cols >= 0 && m.cols() != cols)) {
    throw Error("network weights: parameter '" + name + "' has shape [" + std::to_string(m.rows()) +
                ", " + std::to_string(m.cols()) + "], expected [" + std::to_string(rows) + ", " +
                std::to_string(cols) + "]");
  }
  return m;
}

NnVector vectorParam(const NamedWeights& p, const std::string& name, Index n) {
  return param(p, name, n, 1).col(0);
}

void requireShape(bool ok, const std::string& what) {
  if (!ok) throw Error("network weights: " + what);
}

/// The agents [first, first + count) of a sample set.
SampleSet agentBlock(const SampleSet& s, std::size_t first, std::size_t count) {
  std::vector<std::size_t> idx(count);
  for (std::size_t j = 0; j < count; ++j) idx[j] = first + j;
  return s.select(idx);
}

/// Runs `block` (a SampleSet -> [rows, agents] matrix) on the agents in blocks of
/// kNnAgentsPerBlock and puts the columns side by side (one call when the set fits one block).
template <class Block>
NnMatrix inAgentBlocks(const SampleSet& s, Index rows, const Block& block) {
  if (s.size <= kNnAgentsPerBlock) return block(s);
  NnMatrix out(rows, static_cast<Index>(s.size));
  for (std::size_t a = 0; a < s.size; a += kNnAgentsPerBlock) {
    const std::size_t len = std::min(kNnAgentsPerBlock, s.size - a);
    out.middleCols(static_cast<Index>(a), static_cast<Index>(len)) = block(agentBlock(s, a, len));
  }
  return out;
}

/// y = w x, or y += w x with `accumulate`: the run-time dispatched kernel of nn_kernels.h (every
/// element one sum in a fixed order, so bit-identical between calls on one instruction set).
/// The kernels of this process's instruction set (core::activeIsa()), chosen at the first call.
const NnKernels& kernels() {
  static const NnKernels& k = nnKernels();
  return k;
}

void gemm(const Eigen::Ref<const NnMatrix>& w, const Eigen::Ref<const NnMatrix>& x,
          Eigen::Ref<NnMatrix> y, bool accumulate = false) {
  kernels().gemm(static_cast<int>(w.rows()), static_cast<int>(x.cols()), static_cast<int>(w.cols()),
                 w.data(), static_cast<int>(w.outerStride()), x.data(),
                 static_cast<int>(x.outerStride()), y.data(), static_cast<int>(y.outerStride()),
                 accumulate);
}

float softplus(float x) { return nnSoftplus(x); }

/// x <- tanh(x) or sigmoid(x), elementwise, by the dispatched kernels.
void tanhInPlace(NnMatrix& x) { kernels().tanh(static_cast<int>(x.size()), x.data()); }
void sigmoidInPlace(NnMatrix& x) { kernels().sigmoid(static_cast<int>(x.size()), x.data()); }

}  // namespace

NetworkBackend defaultNetworkBackend() {
  const char* env = std::getenv("COVNAV_NN_BACKEND");
  if (!env || !*env || std::string(env) == "eigen") return NetworkBackend::kEigen;
  if (std::string(env) == "libtorch") return NetworkBackend::kLibtorch;
  throw Error(std::string("COVNAV_NN_BACKEND='") + env + "': expected eigen or libtorch");
}

// ---- layers ------------------------------------------------------------------------------------

NnLinear NnLinear::from(const NamedWeights& p, const std::string& prefix) {
  NnLinear l;
  l.w = param(p, prefix + ".weight", -1, -1);
  l.b = vectorParam(p, prefix + ".bias", l.w.rows());
  return l;
}

NnMatrix NnLinear::operator()(const NnMatrix& x) const {
  NnMatrix y(w.rows(), x.cols());
  gemm(w, x, y);
  y.colwise() += b;
  return y;
}

NnMlp NnMlp::from(const NamedWeights& p, const std::string& prefix) {
  NnMlp m{NnLinear::from(p, prefix + ".l1"), NnLinear::from(p, prefix + ".l2")};
  requireShape(m.l2.in() == m.l1.out(), prefix + ": l2 does not take l1's output");
  return m;
}

NnMatrix NnMlp::operator()(const NnMatrix& x) const {
  NnMatrix h = l1(x);
  sigmoidInPlace(h);
  return l2(h);
}

NnLstm NnLstm::from(const NamedWeights& p, const std::string& prefix) {
  NnLstm l;
  l.w_hh = param(p, prefix + ".weight_hh_l0", -1, -1);
  const Index h = l.w_hh.cols();
  requireShape(l.w_hh.rows() == 4 * h, prefix + ".weight_hh_l0 is not [4H, H]");
  l.w_ih = param(p, prefix + ".weight_ih_l0", 4 * h, -1);
  l.b =
      vectorParam(p, prefix + ".bias_ih_l0", 4 * h) + vectorParam(p, prefix + ".bias_hh_l0", 4 * h);
  if (p.count(prefix + ".weight_ih_l1") || p.count(prefix + ".weight_ih_l0_reverse")) {
    throw Error("network weights: " + prefix + " has more than one layer or direction");
  }
  return l;
}

NnMatrix NnLstm::run(const NnMatrix& x, int steps, NnMatrix* seq) const {
  const Index H = hidden(), n = x.cols() / steps;
  NnMatrix h = NnMatrix::Zero(H, n), c = NnMatrix::Zero(H, n);
  // The input projections of every step in one product; each step then adds W_hh h to its own
  // columns (the same sums in the same order as one step at a time).
  NnMatrix g(4 * H, x.cols());
  gemm(w_ih, x, g);
  if (seq) seq->resize(H, x.cols());
  for (int t = 0; t < steps; ++t) {
    auto gt = g.middleCols(t * n, n);
    if (t > 0) gemm(w_hh, h, gt, true);
    kernels().lstm(static_cast<int>(H), static_cast<int>(n), gt.data(), b.data(), h.data(),
                   c.data());
    if (seq) seq->middleCols(t * n, n) = h;
  }
  return h;
}

NnLstmCell NnLstmCell::from(const NamedWeights& p, const std::string& prefix) {
  NnLstmCell l;
  l.w_hh = param(p, prefix + ".weight_hh", -1, -1);
  const Index h = l.w_hh.cols();
  requireShape(l.w_hh.rows() == 4 * h, prefix + ".weight_hh is not [4H, H]");
  l.w_ih = param(p, prefix + ".weight_ih", 4 * h, -1);
  l.b = vectorParam(p, prefix + ".bias_ih", 4 * h) + vectorParam(p, prefix + ".bias_hh", 4 * h);
  return l;
}

void NnLstmCell::step(const NnMatrix& x, NnMatrix& h, NnMatrix& c) const {
  const Index H = hidden();
  NnMatrix g(4 * H, x.cols());
  gemm(w_ih, x, g);
  gemm(w_hh, h, g, true);
  kernels().lstm(static_cast<int>(H), static_cast<int>(x.cols()), g.data(), b.data(), h.data(),
                 c.data());
}

NnGruCell NnGruCell::from(const NamedWeights& p, const std::string& prefix) {
  NnGruCell g;
  g.w_hh = param(p, prefix + ".weight_hh", -1, -1);
  const Index h = g.w_hh.cols();
  requireShape(g.w_hh.rows() == 3 * h, prefix + ".weight_hh is not [3H, H]");
  g.w_ih = param(p, prefix + ".weight_ih", 3 * h, -1);
  g.b_ih = vectorParam(p, prefix + ".bias_ih", 3 * h);
  g.b_hh = vectorParam(p, prefix + ".bias_hh", 3 * h);
  return g;
}

void NnGruCell::step(const Eigen::Ref<const NnMatrix>& gi, NnMatrix& h) const {
  const Index H = w_hh.cols();
  NnMatrix gh(3 * H, h.cols());
  gemm(w_hh, h, gh);
  gh.colwise() += b_hh;
  if (gi.outerStride() == 3 * H) {
    kernels().gru(static_cast<int>(H), static_cast<int>(h.cols()), gi.data(), gh.data(), h.data());
  } else {
    const NnMatrix dense = gi;
    kernels().gru(static_cast<int>(H), static_cast<int>(h.cols()), dense.data(), gh.data(),
                  h.data());
  }
}

// ---- CovNet ------------------------------------------------------------------------------------

EigenCovNet::EigenCovNet(const NamedWeights& p, const Options& options) : opt_(options) {
  pos_enc_ = NnLstm::from(p, "pos_enc");
  vel_enc_ = NnLstm::from(p, "vel_enc");
  acc_enc_ = NnLstm::from(p, "acc_enc");
  nb_lstm_ = NnLstm::from(p, "nb_lstm");
  hidden_ = pos_enc_.hidden();
  const int H = hidden_;
  nb_embed_ = NnLinear::from(p, "nb_embed");
  att_q_ = NnLinear::from(p, "att_q");
  att_k_ = NnLinear::from(p, "att_k");
  att_v_ = NnLinear::from(p, "att_v");
  prior_ = NnMlp::from(p, "prior");
  dec_in_ = NnLinear::from(p, "dec_in");
  gru_ = NnGruCell::from(p, "gru");
  head_ = NnMlp::from(p, "head");
  z_dim_ = prior_.l2.out() / 2;
  requireShape(pos_enc_.w_ih.cols() == 3 && vel_enc_.w_ih.cols() == 3 &&
                   acc_enc_.w_ih.cols() == 3 && vel_enc_.hidden() == H && acc_enc_.hidden() == H,
               "covnet: trajectory encoders are not LSTM(3, H)");
  requireShape(nb_embed_.in() == 2 && nb_embed_.out() == H && att_q_.in() == H &&
                   att_k_.in() == H && att_k_.out() == att_q_.out() &&
                   att_v_.in() == att_q_.out() && att_v_.out() == 1,
               "covnet: attention layers do not fit together");
  requireShape(nb_lstm_.w_ih.cols() == H + 1 && nb_lstm_.hidden() == H,
               "covnet: nb_lstm is not LSTM(H + 1, H)");
  requireShape(prior_.l1.in() == H && prior_.l2.out() == 2 * z_dim_, "covnet: prior shape");
  requireShape(dec_in_.in() == 2 + z_dim_ && dec_in_.out() == H && gru_.w_ih.cols() == H &&
                   gru_.w_hh.cols() == H && head_.l1.in() == H &&
                   head_.l2.out() == opt_.head_outputs,
               "covnet: decoder shapes");
  // Checked after the weights, so a bad weight file is reported as such first.
  if (!(opt_.sigma_floor_m >= 0.0))
    throw Error("EigenCovNet: sigma_floor_m not set (it comes from the model file)");
}

NnMatrix EigenCovNet::encode(const SampleSet& s) const {
  return inAgentBlocks(s, hidden_, [this](const SampleSet& b) { return encodeBlock(b); });
}

NnMatrix EigenCovNet::encodeBlock(const SampleSet& s) const {
  const Index n = static_cast<Index>(s.size), T = static_cast<Index>(s.T()),
              K = static_cast<Index>(s.K());
  const float inv_s = static_cast<float>(1.0 / opt_.pos_scale_m);
  const float dt = static_cast<float>(opt_.dt_s);
  const float v_scale = static_cast<float>(opt_.dt_s / opt_.pos_scale_m);
  const float a_scale = static_cast<float>(opt_.dt_s * opt_.dt_s / opt_.pos_scale_m);
  // Trajectory inputs, time-major columns t * n + i: [pos / s, mask], [vel dt / s, mask],
  // [acc dt^2 / s, mask] with nn_torch's differences() (zero where an operand is missing).
  NnMatrix pos_in(3, T * n), vel_in(3, T * n), acc_in(3, T * n);
  for (Index i = 0; i < n; ++i) {
    forEachHistoryStep(s.obs.data() + i * T * 2, s.obs_mask.data() + i * T, T, dt,
                       [&](Index t, const HistoryStep& h) {
                         const Index c = t * n + i;
                         for (int d = 0; d < 2; ++d) {
                           pos_in(d, c) = h.p[d] * inv_s;
                           vel_in(d, c) = h.v[d] * v_scale;
                           acc_in(d, c) = h.a[d] * a_scale;
                         }
                         pos_in(2, c) = vel_in(2, c) = acc_in(2, c) = h.mask;
                       });
  }
  NnMatrix pos_seq;
  const NnMatrix h_traj = pos_enc_.run(pos_in, static_cast<int>(T), &pos_seq);
  const NnMatrix e_hist = h_traj + vel_enc_.run(vel_in, static_cast<int>(T)) +
                          acc_enc_.run(acc_in, static_cast<int>(T));

  // Additive attention over the present neighbours only (masked ones have exactly zero weight in
  // CovNet, so leaving them out changes nothing), one time slot at a time (small matrices).
  const NnMatrix q = att_q_(pos_seq);                 // [A, T n], time-major
  NnMatrix ctx = NnMatrix::Zero(hidden_ + 1, T * n);  // [context; any neighbour present]
  std::vector<Index> group_start(n + 1), col_agent;
  std::vector<float> nb_xy;
  col_agent.reserve(n * K);
  nb_xy.reserve(2 * n * K);
  NnMatrix keys, kp;
  Eigen::RowVectorXf score;
  Eigen::VectorXf w;
  for (Index t = 0; t < T; ++t) {
    col_agent.clear();
    nb_xy.clear();
    for (Index i = 0; i < n; ++i) {
      group_start[i] = static_cast<Index>(col_agent.size());
      for (Index k = 0; k < K; ++k) {
        const Index idx = (i * K + k) * T + t;
        if (!(s.nb_mask[idx] > 0.5f)) continue;
        nb_xy.push_back(s.nb[idx * 2] * inv_s);
        nb_xy.push_back(s.nb[idx * 2 + 1] * inv_s);
        col_agent.push_back(i);
      }
    }
    const Index C = static_cast<Index>(col_agent.size());
    group_start[n] = C;
    if (C == 0) continue;
    keys.resize(hidden_, C);
    gemm(nb_embed_.w, Eigen::Map<const NnMatrix>(nb_xy.data(), 2, C), keys);
    keys.colwise() += nb_embed_.b;
    tanhInPlace(keys);
    kp.resize(att_k_.out(), C);
    gemm(att_k_.w, keys, kp);
    for (Index c = 0; c < C; ++c) kp.col(c) += att_k_.b + q.col(t * n + col_agent[c]);
    tanhInPlace(kp);
    score.noalias() = att_v_.w * kp;
    score.array() += att_v_.b(0);
    for (Index i = 0; i < n; ++i) {
      const Index c0 = group_start[i], len = group_start[i + 1] - c0;
      if (len == 0) continue;
      const auto sg = score.segment(c0, len).array();
      w = (sg - sg.maxCoeff()).exp().matrix().transpose();
      w /= w.sum() + 1e-12f;
      ctx.col(t * n + i).head(hidden_).noalias() = keys.middleCols(c0, len) * w;
      ctx(hidden_, t * n + i) = 1.0f;
    }
  }
  return e_hist + nb_lstm_.run(ctx, static_cast<int>(T));
}

std::pair<NnMatrix, NnMatrix> EigenCovNet::prior(const NnMatrix& e_scene) const {
  const NnMatrix out = prior_(e_scene);
  return {out.topRows(z_dim_), out.middleRows(z_dim_, z_dim_).cwiseMax(-8.0f).cwiseMin(8.0f)};
}

EigenCovNet::Output EigenCovNet::decode(const NnMatrix& e_scene, const NnMatrix& z,
                                        const float* base, int steps) const {
  const Index n = e_scene.cols(), block = static_cast<Index>(kNnAgentsPerBlock);
  if (n <= block) return decodeBlock(e_scene, z, base, steps);
  Output o;
  o.sx.resize(steps, n);
  o.sy.resize(steps, n);
  o.rho.resize(steps, n);
  for (Index a = 0; a < n; a += block) {
    const Index len = std::min(block, n - a);
    const Output b =
        decodeBlock(e_scene.middleCols(a, len), z.middleCols(a, len), base + a * steps * 2, steps);
    o.sx.middleCols(a, len) = b.sx;
    o.sy.middleCols(a, len) = b.sy;
    o.rho.middleCols(a, len) = b.rho;
  }
  return o;
}

NnMatrix EigenCovNet::decodeHeadBlock(const NnMatrix& e_scene, const NnMatrix& z, const float* base,
                                      int steps) const {
  const Index n = e_scene.cols(), P = steps, H = hidden_;
  const float inv_s = static_cast<float>(1.0 / opt_.pos_scale_m);
  // The decoder's inputs do not depend on its state: [base_{t-1} / s, z] for every step at once,
  // time-major columns t * n + i.
  NnMatrix x(2 + z_dim_, P * n);
  for (Index t = 0; t < P; ++t) {
    for (Index i = 0; i < n; ++i) {
      const Index c = t * n + i;
      x(0, c) = t > 0 ? base[(i * P + t - 1) * 2] * inv_s : 0.0f;
      x(1, c) = t > 0 ? base[(i * P + t - 1) * 2 + 1] * inv_s : 0.0f;
    }
    x.block(2, t * n, z_dim_, n) = z;
  }
  const NnMatrix in = dec_in_(x).cwiseMax(0.0f);
  // The GRU's input projections of every step in one product.
  NnMatrix h = e_scene, gi(3 * H, P * n), hs(H, P * n);
  gemm(gru_.w_ih, in, gi);
  gi.colwise() += gru_.b_ih;
  for (Index t = 0; t < P; ++t) {
    gru_.step(gi.middleCols(t * n, n), h);
    hs.middleCols(t * n, n) = h;
  }
  return head_(hs);  // [out, P n]
}

EigenCovNet::Output EigenCovNet::decodeBlock(const NnMatrix& e_scene, const NnMatrix& z,
                                             const float* base, int steps) const {
  if (opt_.head_outputs != 3) throw Error("EigenCovNet::decode needs a 3-output head");
  const Index n = e_scene.cols(), P = steps;
  const NnMatrix out = decodeHeadBlock(e_scene, z, base, steps);  // [3, P n]
  const float s = static_cast<float>(opt_.pos_scale_m),
              floor_m = static_cast<float>(opt_.sigma_floor_m);
  Output o;
  o.sx.resize(P, n);
  o.sy.resize(P, n);
  o.rho.resize(P, n);
  for (Index t = 0; t < P; ++t) {
    for (Index i = 0; i < n; ++i) {
      const Index c = t * n + i;
      o.sx(t, i) = softplus(out(0, c)) * s + floor_m;
      o.sy(t, i) = softplus(out(1, c)) * s + floor_m;
      o.rho(t, i) = std::tanh(out(2, c)) * 0.995f;
    }
  }
  return o;
}

NnMatrix EigenCovNet::inferPriorMeanHead(const SampleSet& s) const {
  if (s.base.size() != s.size * s.P() * 2) throw Error("EigenCovNet: samples have no base means");
  const NnMatrix e = encode(s);
  const NnMatrix z = prior(e).first;
  const Index n = e.cols(), block = static_cast<Index>(kNnAgentsPerBlock), P = s.P();
  const int steps = static_cast<int>(P);
  if (n <= block) return decodeHeadBlock(e, z, s.base.data(), steps);
  NnMatrix out(opt_.head_outputs, P * n);
  for (Index a = 0; a < n; a += block) {
    const Index len = std::min(block, n - a);
    const NnMatrix b = decodeHeadBlock(e.middleCols(a, len), z.middleCols(a, len),
                                       s.base.data() + a * P * 2, steps);
    for (Index t = 0; t < P; ++t) out.middleCols(t * n + a, len) = b.middleCols(t * len, len);
  }
  return out;
}

EigenCovNet::Output EigenCovNet::inferPriorMean(const SampleSet& s) const {
  if (s.base.size() != s.size * s.P() * 2) throw Error("EigenCovNet: samples have no base means");
  const NnMatrix e = encode(s);  // both run in blocks of kNnAgentsPerBlock agents
  return decode(e, prior(e).first, s.base.data(), static_cast<int>(s.P()));
}

// ---- GoalNet -----------------------------------------------------------------------------------

EigenGoalNet::EigenGoalNet(const NamedWeights& p, const Options& options) : opt_(options) {
  embed_ = NnLinear::from(p, "embed");
  d_ = embed_.out();
  requireShape(embed_.in() == 5, "goal: embed is not Linear(5, d)");
  requireShape(opt_.heads > 0 && d_ % opt_.heads == 0, "goal: d_model not divisible by heads");
  pos_enc_ = param(p, "pos_enc", -1, d_);
  for (int l = 0;; ++l) {
    const std::string pre = "encoder.layers." + std::to_string(l) + ".";
    if (!p.count(pre + "self_attn.in_proj_weight")) break;
    Layer L;
    L.in_w = param(p, pre + "self_attn.in_proj_weight", 3 * d_, d_);
    L.in_b = vectorParam(p, pre + "self_attn.in_proj_bias", 3 * d_);
    L.out = NnLinear::from(p, pre + "self_attn.out_proj");
    L.ff1 = NnLinear::from(p, pre + "linear1");
    L.ff2 = NnLinear::from(p, pre + "linear2");
    requireShape(L.out.in() == d_ && L.out.out() == d_ && L.ff1.in() == d_ &&
                     L.ff2.in() == L.ff1.out() && L.ff2.out() == d_,
                 "goal: encoder layer " + std::to_string(l) + " shapes");
    L.norm1_w = vectorParam(p, pre + "norm1.weight", d_);
    L.norm1_b = vectorParam(p, pre + "norm1.bias", d_);
    L.norm2_w = vectorParam(p, pre + "norm2.weight", d_);
    L.norm2_b = vectorParam(p, pre + "norm2.bias", d_);
    layers_.push_back(std::move(L));
  }
  requireShape(!layers_.empty(), "goal: no encoder layer");
  head1_ = NnLinear::from(p, "head1");
  head2_ = NnLinear::from(p, "head2");
  requireShape(head1_.in() == d_ && head2_.in() == head1_.out() && head2_.out() == 2,
               "goal: head shapes");
}

namespace {

/// LayerNorm over the rows of every column (eps 1e-5, biased variance), in place.
void layerNorm(NnMatrix& x, const NnVector& w, const NnVector& b) {
  const Eigen::RowVectorXf mean = x.colwise().mean();
  x.rowwise() -= mean;
  const Eigen::RowVectorXf inv_std =
      ((x.array().square().colwise().sum() / static_cast<float>(x.rows())) + 1e-5f).rsqrt();
  x = ((x.array().rowwise() * inv_std.array()).colwise() * w.array()).colwise() + b.array();
}

}  // namespace

NnMatrix EigenGoalNet::layer(const Layer& l, const NnMatrix& x,
                             const Eigen::Array<bool, -1, -1>& pad, int T,
                             const std::vector<int>& query) const {
  const Index d = d_, nq = static_cast<Index>(query.size()), heads = opt_.heads, hd = d / heads;
  NnMatrix xq(d, nq);
  for (Index j = 0; j < nq; ++j) xq.col(j) = x.col(query[j]);
  // Projections: queries for the query columns only, keys and values for all tokens.
  NnMatrix q(d, nq);
  gemm(l.in_w.topRows(d), xq, q);
  q.colwise() += l.in_b.head(d);
  q *= static_cast<float>(1.0 / std::sqrt(static_cast<double>(hd)));
  NnMatrix kv(2 * d, x.cols());
  gemm(l.in_w.bottomRows(2 * d), x, kv);
  kv.colwise() += l.in_b.tail(2 * d);
  NnMatrix att(d, nq);
  Eigen::VectorXf sc(T);
  const float neg_inf = -std::numeric_limits<float>::infinity();
  for (Index j = 0; j < nq; ++j) {
    const Index i = query[j] / T;  // the sample: its tokens are columns i T .. i T + T - 1
    for (Index h = 0; h < heads; ++h) {
      const auto keys = kv.block(h * hd, i * T, hd, T);
      const auto vals = kv.block(d + h * hd, i * T, hd, T);
      sc.noalias() = keys.transpose() * q.col(j).segment(h * hd, hd);
      for (int t = 0; t < T; ++t) {
        if (pad(t, i)) sc[t] = neg_inf;
      }
      sc = (sc.array() - sc.maxCoeff()).exp();
      sc /= sc.sum();
      att.col(j).segment(h * hd, hd).noalias() = vals * sc;
    }
  }
  NnMatrix r = xq + l.out(att);
  layerNorm(r, l.norm1_w, l.norm1_b);
  NnMatrix f = l.ff1(r).cwiseMax(0.0f);
  r += l.ff2(f);
  layerNorm(r, l.norm2_w, l.norm2_b);
  return r;
}

NnMatrix EigenGoalNet::goals(const SampleSet& s) const {
  return inAgentBlocks(s, 2, [this](const SampleSet& b) { return goalsBlock(b); });
}

NnMatrix EigenGoalNet::goalsBlock(const SampleSet& s) const {
  const Index n = static_cast<Index>(s.size), T = static_cast<Index>(s.T());
  if (pos_enc_.rows() < T) throw Error("EigenGoalNet: more observed slots than positions");
  const float inv_s = static_cast<float>(1.0 / opt_.pos_scale_m);
  const float dt = static_cast<float>(opt_.dt_s);
  const float v_scale = static_cast<float>(opt_.dt_s / opt_.pos_scale_m);
  // Tokens, sample-major columns i * T + t: [pos / s, vel dt / s, mask].
  NnMatrix x(5, n * T);
  Eigen::Array<bool, -1, -1> pad(T, n);
  std::vector<int> all(n * T), last_col(n);
  NnMatrix cv(2, n);
  for (Index i = 0; i < n; ++i) {
    const float* obs = s.obs.data() + i * T * 2;
    const float* m = s.obs_mask.data() + i * T;
    for (Index t = 0; t < T; ++t) {
      const Index c = i * T + t;
      const float vm = t > 0 ? m[t] * m[t - 1] : 0.0f;
      for (int k = 0; k < 2; ++k) {
        const float v = t > 0 ? (obs[t * 2 + k] - obs[(t - 1) * 2 + k]) / dt * vm : 0.0f;
        x(k, c) = obs[t * 2 + k] * inv_s;
        x(2 + k, c) = v * v_scale;
      }
      x(4, c) = m[t];
      pad(t, i) = m[t] < 0.5f;
      all[c] = static_cast<int>(c);
    }
    // The constant-velocity goal from the last two slots (GoalNet::cvGoal).
    const float shift = s.horizon_shift[i];
    const Index last =
        std::clamp<Index>(static_cast<Index>(static_cast<float>(T - 1) - shift), 0, T - 1);
    const Index prev = std::clamp<Index>(last - 1, 0, T - 1);
    last_col[i] = static_cast<int>(i * T + last);
    const float ok = m[prev] * (last > 0 ? 1.0f : 0.0f);
    const float horizon = (static_cast<float>(opt_.pred_len) + shift) * dt;
    for (int k = 0; k < 2; ++k) {
      const float v = (obs[last * 2 + k] - obs[prev * 2 + k]) / dt * ok;
      cv(k, i) = obs[last * 2 + k] + v * horizon;
    }
  }
  NnMatrix h = embed_(x);
  for (Index i = 0; i < n; ++i) h.middleCols(i * T, T) += pos_enc_.topRows(T).transpose();
  // All tokens through every layer but the last; of the last only the agents' last slots (the
  // only outputs used; attention, norm and feed-forward act per query column).
  for (std::size_t l = 0; l + 1 < layers_.size(); ++l) {
    h = layer(layers_[l], h, pad, static_cast<int>(T), all);
  }
  const NnMatrix h_last = layer(layers_.back(), h, pad, static_cast<int>(T), last_col);
  const NnMatrix offset =
      head2_(head1_(h_last).cwiseMax(0.0f)) * static_cast<float>(opt_.pos_scale_m);
  return cv + offset;
}

}  // namespace covnav::prediction::detail
