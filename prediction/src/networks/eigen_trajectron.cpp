// Eigen inference of Trajectron (trajectron_model.h); parity tests in
// tests/prediction/trajectron_test.cpp.
#include "networks/eigen_trajectron.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "covnav/core/error.h"
#include "networks/history_steps.h"

namespace covnav::prediction::detail {

namespace {

using Eigen::Index;

/// libtorch's softplus (beta 1, threshold 20).
float softplus(float x) { return x > 20.0f ? x : std::log1p(std::exp(x)); }

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("network weights: trajectron: " + what);
}

}  // namespace

EigenTrajectron::EigenTrajectron(const NamedWeights& p, const Options& options) : opt_(options) {
  hist_ = NnLstm::from(p, "hist");
  edge_ = NnLstm::from(p, "edge");
  att_q_ = NnLinear::from(p, "att_q");
  att_k_ = NnLinear::from(p, "att_k");
  att_v_ = NnLinear::from(p, "att_v");
  prior1_ = NnLinear::from(p, "prior1");
  prior2_ = NnLinear::from(p, "prior2");
  dec_init_ = NnLinear::from(p, "dec_init");
  gru_ = NnGruCell::from(p, "gru");
  head_ = NnLinear::from(p, "head");
  latent_ = prior2_.out();
  x_dim_ = hist_.hidden() + edge_.hidden();
  dec_hidden_ = static_cast<int>(gru_.w_hh.cols());
  require(hist_.w_ih.cols() == 7 && edge_.w_ih.cols() == 7, "encoders are not LSTM(7, .)");
  require(att_q_.in() == hist_.hidden() && att_k_.in() == edge_.hidden() &&
              att_q_.out() == att_k_.out() && att_v_.in() == att_q_.out() && att_v_.out() == 1,
          "attention layers do not fit together");
  require(prior1_.in() == x_dim_ && prior2_.in() == prior1_.out(), "prior shapes");
  require(dec_init_.in() == x_dim_ + latent_ && dec_init_.out() == dec_hidden_, "dec_init shape");
  require(gru_.w_ih.cols() == x_dim_ + latent_ + 2, "gru input is not [E_x, z, a]");
  require(head_.in() == dec_hidden_ && head_.out() == 5, "head is not Linear(H, 5)");
  w_const_ = gru_.w_ih.leftCols(x_dim_ + latent_);
  w_a_ = gru_.w_ih.rightCols(2);
  if (!(opt_.sigma_floor_mps >= 0.0) || !(opt_.pos_scale_m > 0.0)) {
    throw Error("EigenTrajectron: sigma_floor_mps and pos_scale_m come from the model file");
  }
}

NnMatrix EigenTrajectron::encode(const SampleSet& s) const {
  if (s.size <= kNnAgentsPerBlock) return encodeBlock(s);
  NnMatrix out(x_dim_, static_cast<Index>(s.size));
  for (std::size_t a = 0; a < s.size; a += kNnAgentsPerBlock) {
    const std::size_t len = std::min(kNnAgentsPerBlock, s.size - a);
    std::vector<std::size_t> idx(len);
    std::iota(idx.begin(), idx.end(), a);
    out.middleCols(static_cast<Index>(a), static_cast<Index>(len)) = encodeBlock(s.select(idx));
  }
  return out;
}

NnMatrix EigenTrajectron::encodeBlock(const SampleSet& s) const {
  const Index n = static_cast<Index>(s.size), T = static_cast<Index>(s.T()),
              K = static_cast<Index>(s.K());
  const float inv_s = static_cast<float>(1.0 / opt_.pos_scale_m),
              dt = static_cast<float>(opt_.dt_s);
  const float v_scale = static_cast<float>(opt_.dt_s / opt_.pos_scale_m);
  const float a_scale = static_cast<float>(opt_.dt_s * opt_.dt_s / opt_.pos_scale_m);
  const float radius = static_cast<float>(opt_.neighbour_radius_m);
  // Inputs, time-major columns t * n + i (Trajectron::inputs).
  NnMatrix hist_in(7, T * n), edge_in = NnMatrix::Zero(7, T * n);
  for (Index i = 0; i < n; ++i) {
    const float* obs = s.obs.data() + i * T * 2;
    const float* m = s.obs_mask.data() + i * T;
    forEachHistoryStep(obs, m, T, dt, [&](Index t, const HistoryStep& h) {
      const Index c = t * n + i;
      for (int d = 0; d < 2; ++d) {
        hist_in(d, c) = h.p[d] * inv_s;
        hist_in(2 + d, c) = h.v[d] * v_scale;
        hist_in(4 + d, c) = h.a[d] * a_scale;
        edge_in(5 + d, c) = h.v[d] * v_scale;
      }
      hist_in(6, c) = h.mask;
      float sum[4] = {0, 0, 0, 0}, count = 0.0f;
      for (Index k = 0; k < K; ++k) {
        const Index idx = (i * K + k) * T + t;
        const float* nb = s.nb.data() + idx * 2;
        const float nm = s.nb_mask[idx];
        const float rx = nb[0] - obs[t * 2], ry = nb[1] - obs[t * 2 + 1];
        const float near = nm * m[t] * (std::sqrt(rx * rx + ry * ry) <= radius ? 1.0f : 0.0f);
        if (near == 0.0f) continue;
        const float nvm = t > 0 ? nm * s.nb_mask[idx - 1] : 0.0f;
        sum[0] += rx;
        sum[1] += ry;
        for (int d = 0; d < 2; ++d) sum[2 + d] += t > 0 ? (nb[d] - nb[d - 2]) / dt * nvm : 0.0f;
        count += near;
      }
      edge_in(0, c) = sum[0] * inv_s;
      edge_in(1, c) = sum[1] * inv_s;
      edge_in(2, c) = sum[2] * v_scale;
      edge_in(3, c) = sum[3] * v_scale;
      edge_in(4, c) = count / 4.0f;
    });
  }
  NnMatrix e_seq;
  const NnMatrix h_hist = hist_.run(hist_in, static_cast<int>(T));
  edge_.run(edge_in, static_cast<int>(T), &e_seq);
  const NnMatrix q = att_q_(h_hist);  // [A, n]
  NnMatrix k = att_k_(e_seq);         // [A, T n]
  for (Index t = 0; t < T; ++t) k.middleCols(t * n, n) += q;
  k = k.array().tanh();
  const NnMatrix score = att_v_(k);  // [1, T n]
  NnMatrix x(x_dim_, n);
  x.topRows(hist_.hidden()) = h_hist;
  for (Index i = 0; i < n; ++i) {
    float mx = -std::numeric_limits<float>::infinity();
    for (Index t = 0; t < T; ++t) mx = std::max(mx, score(0, t * n + i));
    Eigen::VectorXf w(T);
    for (Index t = 0; t < T; ++t) w[t] = std::exp(score(0, t * n + i) - mx);
    w /= w.sum();
    Eigen::VectorXf ctx = Eigen::VectorXf::Zero(edge_.hidden());
    for (Index t = 0; t < T; ++t) ctx += w[t] * e_seq.col(t * n + i);
    x.col(i).tail(edge_.hidden()) = ctx;
  }
  return x;
}

EigenTrajectron::Output EigenTrajectron::infer(const SampleSet& s, int steps) const {
  if (s.size <= kNnAgentsPerBlock) return inferBlock(s, steps);
  const Index n = static_cast<Index>(s.size), Z = latent_;
  Output o;
  o.weights.resize(Z, n);
  for (auto* m : {&o.mean_x, &o.mean_y, &o.xx, &o.xy, &o.yy}) m->resize(steps, Z * n);
  for (std::size_t a = 0; a < s.size; a += kNnAgentsPerBlock) {
    const std::size_t len = std::min(kNnAgentsPerBlock, s.size - a);
    std::vector<std::size_t> idx(len);
    std::iota(idx.begin(), idx.end(), a);
    const Output b = inferBlock(s.select(idx), steps);
    const Index a0 = static_cast<Index>(a), L = static_cast<Index>(len);
    o.weights.middleCols(a0, L) = b.weights;
    for (Index z = 0; z < Z; ++z) {
      o.mean_x.middleCols(z * n + a0, L) = b.mean_x.middleCols(z * L, L);
      o.mean_y.middleCols(z * n + a0, L) = b.mean_y.middleCols(z * L, L);
      o.xx.middleCols(z * n + a0, L) = b.xx.middleCols(z * L, L);
      o.xy.middleCols(z * n + a0, L) = b.xy.middleCols(z * L, L);
      o.yy.middleCols(z * n + a0, L) = b.yy.middleCols(z * L, L);
    }
  }
  return o;
}

EigenTrajectron::Output EigenTrajectron::inferBlock(const SampleSet& s, int steps) const {
  const Index n = static_cast<Index>(s.size), Z = latent_, D = x_dim_,
              T = static_cast<Index>(s.T());
  const NnMatrix x = encodeBlock(s);
  Output o;
  // Prior weights: softmax of the logits, in double.
  const NnMatrix logits = prior2_(prior1_(x).cwiseMax(0.0f));
  o.weights = logits.cast<double>().array();
  for (Index i = 0; i < n; ++i) {
    o.weights.col(i) = (o.weights.col(i) - o.weights.col(i).maxCoeff()).exp();
    o.weights.col(i) /= o.weights.col(i).sum();
  }
  // Decoder columns z * n + i.
  NnMatrix xz = NnMatrix::Zero(D + Z, Z * n);
  for (Index z = 0; z < Z; ++z) {
    xz.block(0, z * n, D, n) = x;
    xz.block(D, z * n, Z, n).row(z).setOnes();
  }
  NnMatrix h = dec_init_(xz);
  NnMatrix gi_const(3 * dec_hidden_, Z * n);
  gi_const.noalias() = w_const_ * xz;
  gi_const.colwise() += gru_.b_ih;
  // a_{-1}: the last observed velocity, dt / s units.
  const float dt = static_cast<float>(opt_.dt_s);
  const float v_scale = static_cast<float>(opt_.dt_s / opt_.pos_scale_m);
  NnMatrix a(2, Z * n);
  for (Index i = 0; i < n; ++i) {
    const float* obs = s.obs.data() + i * T * 2;
    const float* m = s.obs_mask.data() + i * T;
    const float vm = T > 1 ? m[T - 1] * m[T - 2] : 0.0f;
    for (int d = 0; d < 2; ++d) {
      const float v = T > 1 ? (obs[(T - 1) * 2 + d] - obs[(T - 2) * 2 + d]) / dt * vm : 0.0f;
      for (Index z = 0; z < Z; ++z) a(d, z * n + i) = v * v_scale;
    }
  }
  for (auto* m : {&o.mean_x, &o.mean_y, &o.xx, &o.xy, &o.yy}) m->resize(steps, Z * n);
  const float vs = static_cast<float>(opt_.pos_scale_m / opt_.dt_s),
              floor_v = static_cast<float>(opt_.sigma_floor_mps), dt2 = dt * dt;
  Eigen::ArrayXXf px = Eigen::ArrayXXf::Zero(1, Z * n), py = px, cxx = px, cxy = px, cyy = px;
  NnMatrix gi(3 * dec_hidden_, Z * n);
  for (int k = 0; k < steps; ++k) {
    gi = gi_const;
    gi.noalias() += w_a_ * a;
    gru_.step(gi, h);
    const NnMatrix out = head_(h);
    for (Index c = 0; c < Z * n; ++c) {
      const float mx = out(0, c) * vs, my = out(1, c) * vs;
      const float sx = softplus(out(2, c)) * vs + floor_v, sy = softplus(out(3, c)) * vs + floor_v;
      const float rho = std::tanh(out(4, c)) * 0.995f;
      px(0, c) += mx * dt;
      py(0, c) += my * dt;
      cxx(0, c) += sx * sx * dt2;
      cyy(0, c) += sy * sy * dt2;
      cxy(0, c) += rho * sx * sy * dt2;
      a(0, c) = out(0, c);
      a(1, c) = out(1, c);
    }
    o.mean_x.row(k) = px;
    o.mean_y.row(k) = py;
    o.xx.row(k) = cxx;
    o.xy.row(k) = cxy;
    o.yy.row(k) = cyy;
  }
  return o;
}

}  // namespace covnav::prediction::detail
