// Eigen inference of SocialLstm (social_lstm_model.h); parity tests in
// tests/prediction/baselines_test.cpp.
#include "networks/eigen_social_lstm.h"

#include <cmath>
#include <vector>

#include "covnav/core/error.h"

namespace covnav::prediction::detail {

namespace {

using Eigen::Index;

/// libtorch's softplus (beta 1, threshold 20).
float softplus(float x) { return x > 20.0f ? x : std::log1p(std::exp(x)); }

void require(bool ok, const std::string& what) {
  if (!ok) throw Error("network weights: social_lstm: " + what);
}

}  // namespace

EigenSocialLstm::EigenSocialLstm(const NamedWeights& p, const Options& options) : opt_(options) {
  pos_embed_ = NnLinear::from(p, "pos_embed");
  social_embed_ = NnLinear::from(p, "social_embed");
  cell_ = NnLstmCell::from(p, "cell");
  head_ = NnLinear::from(p, "head");
  hidden_ = cell_.hidden();
  embed_ = pos_embed_.out();
  const int G = opt_.grid;
  require(G > 0, "grid must be positive");
  require(pos_embed_.in() == 3, "pos_embed is not Linear(3, E)");
  require(social_embed_.in() == G * G * hidden_ && social_embed_.out() == embed_,
          "social_embed is not Linear(G * G * H, E)");
  require(cell_.w_ih.cols() == 2 * embed_, "cell is not LSTMCell(2 E, H)");
  require(head_.in() == hidden_ && head_.out() == 5, "head is not Linear(H, 5)");
  if (!(opt_.sigma_floor_m >= 0.0) || !(opt_.cell_m > 0.0) || !(opt_.step_scale_m > 0.0)) {
    throw Error("EigenSocialLstm: sigma_floor_m, cell_m and step_scale_m come from the model file");
  }
}

EigenSocialLstm::Output EigenSocialLstm::rollout(const SceneSet& scene, int steps, const float* eps,
                                                 int copies) const {
  if (scene.scenes() != 1 || scene.slots != opt_.obs_len || scene.obs_len != opt_.obs_len) {
    throw Error("EigenSocialLstm: expects one scene of " + std::to_string(opt_.obs_len) +
                " observed slots");
  }
  const Index A = static_cast<Index>(scene.agents()), C = A * copies, H = hidden_;
  const int T = opt_.obs_len, G = opt_.grid, L = T + steps - 1;
  const float inv_scale = static_cast<float>(1.0 / opt_.step_scale_m),
              scale = static_cast<float>(opt_.step_scale_m),
              floor_m = static_cast<float>(opt_.sigma_floor_m),
              inv_cell = static_cast<float>(1.0 / opt_.cell_m), half = static_cast<float>(G) / 2.0f;
  std::vector<int> last(A);
  for (Index a = 0; a < A; ++a) last[a] = scene.lastObserved(static_cast<std::size_t>(a));
  auto obs_pos = [&](Index a, int t, int d) { return scene.pos[(a * T + t) * 2 + d]; };
  auto observed = [&](Index a, int t) { return t < T && scene.mask[a * T + t] > 0.5f; };

  Output o;
  for (auto* m : {&o.pos_x, &o.pos_y, &o.mean_x, &o.mean_y, &o.sx, &o.sy, &o.rho}) {
    m->resize(steps, C);
  }
  NnMatrix h = NnMatrix::Zero(H, C), c = NnMatrix::Zero(H, C), h_new, c_new;
  Eigen::ArrayXXf x(2, C), x_pred = Eigen::ArrayXXf::Zero(2, C), d_pred = x_pred;
  std::vector<char> active(C);
  NnMatrix pos_in(3, C), e(2 * embed_, C), soc(embed_, C);
  for (int t = 0; t < L; ++t) {
    for (Index col = 0; col < C; ++col) {
      const Index a = col % A;
      const bool obs = observed(a, t);
      const bool rolled = !obs && last[a] < t;
      active[col] = obs || rolled;
      if (obs) {
        const float prev = t > 0 && observed(a, t - 1) ? 1.0f : 0.0f;
        for (int d = 0; d < 2; ++d) {
          x(d, col) = obs_pos(a, t, d);
          pos_in(d, col) = prev > 0 ? (obs_pos(a, t, d) - obs_pos(a, t - 1, d)) * inv_scale : 0.0f;
        }
        pos_in(2, col) = prev;
      } else {
        x.col(col) = x_pred.col(col);
        pos_in.col(col).head(2) = (d_pred.col(col) * inv_scale).matrix();
        pos_in(2, col) = rolled ? 1.0f : 0.0f;
      }
    }
    // The social embedding: W (sum of neighbours' states per cell) + b, one cell block of W per
    // neighbour (the pooled tensor is mostly zero).
    soc.colwise() = social_embed_.b;
    for (int r = 0; r < copies; ++r) {
      for (Index i = 0; i < A; ++i) {
        const Index ci = r * A + i;
        if (!active[ci]) continue;
        for (Index j = 0; j < A; ++j) {
          const Index cj = r * A + j;
          if (j == i || !active[cj]) continue;
          const float gx = std::floor((x(0, cj) - x(0, ci)) * inv_cell + half);
          const float gy = std::floor((x(1, cj) - x(1, ci)) * inv_cell + half);
          if (gx < 0 || gy < 0 || gx >= static_cast<float>(G) || gy >= static_cast<float>(G)) {
            continue;
          }
          const Index cell = static_cast<Index>(gx) * G + static_cast<Index>(gy);
          soc.col(ci).noalias() += social_embed_.w.middleCols(cell * H, H) * h.col(cj);
        }
      }
    }
    e.topRows(embed_) = pos_embed_(pos_in).cwiseMax(0.0f);
    e.bottomRows(embed_) = soc.cwiseMax(0.0f);
    h_new = h;
    c_new = c;
    cell_.step(e, h_new, c_new);
    for (Index col = 0; col < C; ++col) {
      if (!active[col]) continue;
      h.col(col) = h_new.col(col);
      c.col(col) = c_new.col(col);
    }
    const NnMatrix raw = head_(h);
    for (Index col = 0; col < C; ++col) {
      const float mx = raw(0, col) * scale, my = raw(1, col) * scale;
      const float sx = softplus(raw(2, col)) * scale + floor_m;
      const float sy = softplus(raw(3, col)) * scale + floor_m;
      const float rho = std::tanh(raw(4, col)) * 0.995f;
      float dx = mx, dy = my;
      if (eps) {
        const Index r = col / A, a = col % A;
        const float* z = eps + ((r * A + a) * L + t) * 2;
        dx = mx + sx * z[0];
        dy = my + sy * (rho * z[0] + std::sqrt(1.0f - rho * rho) * z[1]);
      }
      x_pred(0, col) = x(0, col) + dx;
      x_pred(1, col) = x(1, col) + dy;
      d_pred(0, col) = dx;
      d_pred(1, col) = dy;
      if (t + 1 >= T) {
        const int k = t + 1 - T;
        o.pos_x(k, col) = x_pred(0, col);
        o.pos_y(k, col) = x_pred(1, col);
        o.mean_x(k, col) = x(0, col) + mx;
        o.mean_y(k, col) = x(1, col) + my;
        o.sx(k, col) = sx;
        o.sy(k, col) = sy;
        o.rho(k, col) = rho;
      }
    }
  }
  return o;
}

}  // namespace covnav::prediction::detail
