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

/// The sizes and constants of one rollout: A agents, C = A * copies columns, H hidden units, T
/// observed slots, a G x G grid, L steps; step and cell scales as floats.
struct RolloutShape {
  Index A = 0, C = 0, H = 0;
  int T = 0, G = 0, L = 0, copies = 0;
  float inv_scale = 0.0f, scale = 0.0f, floor_m = 0.0f, inv_cell = 0.0f, half = 0.0f;
};

bool observedAt(const SceneSet& scene, int T, Index a, int t) {
  return t < T && scene.mask[a * T + t] > 0.5f;
}

/// Step t's inputs of every column: its position into *x (observed, else the last prediction),
/// the scaled displacement and whether it is known into *pos_in, and whether the column takes
/// part (observed now, or rolled out past its last observation) into *active.
void gatherInputs(const SceneSet& scene, const std::vector<int>& last, const RolloutShape& k, int t,
                  const Eigen::ArrayXXf& x_pred, const Eigen::ArrayXXf& d_pred, Eigen::ArrayXXf* x,
                  NnMatrix* pos_in, std::vector<char>* active) {
  const int T = k.T;
  auto obs_pos = [&](Index a, int s, int d) { return scene.pos[(a * T + s) * 2 + d]; };
  for (Index col = 0; col < k.C; ++col) {
    const Index a = col % k.A;
    const bool obs = observedAt(scene, T, a, t);
    const bool rolled = !obs && last[a] < t;
    (*active)[col] = obs || rolled;
    if (obs) {
      const float prev = t > 0 && observedAt(scene, T, a, t - 1) ? 1.0f : 0.0f;
      for (int d = 0; d < 2; ++d) {
        (*x)(d, col) = obs_pos(a, t, d);
        (*pos_in)(d, col) =
            prev > 0 ? (obs_pos(a, t, d) - obs_pos(a, t - 1, d)) * k.inv_scale : 0.0f;
      }
      (*pos_in)(2, col) = prev;
    } else {
      x->col(col) = x_pred.col(col);
      pos_in->col(col).head(2) = (d_pred.col(col) * k.inv_scale).matrix();
      (*pos_in)(2, col) = rolled ? 1.0f : 0.0f;
    }
  }
}

/// The social embedding into *soc: W (sum of neighbours' states per cell) + b, one cell block of
/// W per neighbour (the pooled tensor is mostly zero); neighbours within the same copy only.
void socialEmbedding(const NnLinear& social_embed, const RolloutShape& k, const Eigen::ArrayXXf& x,
                     const NnMatrix& h, const std::vector<char>& active, NnMatrix* soc) {
  const Index A = k.A, H = k.H;
  const int G = k.G;
  soc->colwise() = social_embed.b;
  for (int r = 0; r < k.copies; ++r) {
    for (Index i = 0; i < A; ++i) {
      const Index ci = r * A + i;
      if (!active[ci]) continue;
      for (Index j = 0; j < A; ++j) {
        const Index cj = r * A + j;
        if (j == i || !active[cj]) continue;
        const float gx = std::floor((x(0, cj) - x(0, ci)) * k.inv_cell + k.half);
        const float gy = std::floor((x(1, cj) - x(1, ci)) * k.inv_cell + k.half);
        if (gx < 0 || gy < 0 || gx >= static_cast<float>(G) || gy >= static_cast<float>(G)) {
          continue;
        }
        const Index cell = static_cast<Index>(gx) * G + static_cast<Index>(gy);
        soc->col(ci).noalias() += social_embed.w.middleCols(cell * H, H) * h.col(cj);
      }
    }
  }
}

/// Step t's head outputs `raw` ([5, C]) turned into each column's next position (the mean step,
/// or a draw with eps) into *x_pred and *d_pred, and from the first predicted slot on into *o.
void emitStep(const NnMatrix& raw, const RolloutShape& k, int t, const float* eps,
              const Eigen::ArrayXXf& x, Eigen::ArrayXXf* x_pred, Eigen::ArrayXXf* d_pred,
              EigenSocialLstm::Output* o) {
  const Index A = k.A;
  const float scale = k.scale, floor_m = k.floor_m;
  for (Index col = 0; col < k.C; ++col) {
    const float mx = raw(0, col) * scale, my = raw(1, col) * scale;
    const float sx = softplus(raw(2, col)) * scale + floor_m;
    const float sy = softplus(raw(3, col)) * scale + floor_m;
    const float rho = std::tanh(raw(4, col)) * 0.995f;
    float dx = mx, dy = my;
    if (eps) {
      const Index r = col / A, a = col % A;
      const float* z = eps + ((r * A + a) * k.L + t) * 2;
      dx = mx + sx * z[0];
      dy = my + sy * (rho * z[0] + std::sqrt(1.0f - rho * rho) * z[1]);
    }
    (*x_pred)(0, col) = x(0, col) + dx;
    (*x_pred)(1, col) = x(1, col) + dy;
    (*d_pred)(0, col) = dx;
    (*d_pred)(1, col) = dy;
    if (t + 1 >= k.T) {
      const int s = t + 1 - k.T;
      o->pos_x(s, col) = (*x_pred)(0, col);
      o->pos_y(s, col) = (*x_pred)(1, col);
      o->mean_x(s, col) = x(0, col) + mx;
      o->mean_y(s, col) = x(1, col) + my;
      o->sx(s, col) = sx;
      o->sy(s, col) = sy;
      o->rho(s, col) = rho;
    }
  }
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
  RolloutShape k;
  k.A = static_cast<Index>(scene.agents());
  k.C = k.A * copies;
  k.H = hidden_;
  k.T = opt_.obs_len;
  k.G = opt_.grid;
  k.L = k.T + steps - 1;
  k.copies = copies;
  k.inv_scale = static_cast<float>(1.0 / opt_.step_scale_m);
  k.scale = static_cast<float>(opt_.step_scale_m);
  k.floor_m = static_cast<float>(opt_.sigma_floor_m);
  k.inv_cell = static_cast<float>(1.0 / opt_.cell_m);
  k.half = static_cast<float>(k.G) / 2.0f;
  std::vector<int> last(k.A);
  for (Index a = 0; a < k.A; ++a) last[a] = scene.lastObserved(static_cast<std::size_t>(a));

  Output o;
  for (auto* m : {&o.pos_x, &o.pos_y, &o.mean_x, &o.mean_y, &o.sx, &o.sy, &o.rho}) {
    m->resize(steps, k.C);
  }
  const Index C = k.C, H = k.H;
  NnMatrix h = NnMatrix::Zero(H, C), c = NnMatrix::Zero(H, C), h_new, c_new;
  Eigen::ArrayXXf x(2, C), x_pred = Eigen::ArrayXXf::Zero(2, C), d_pred = x_pred;
  std::vector<char> active(C);
  NnMatrix pos_in(3, C), e(2 * embed_, C), soc(embed_, C);
  for (int t = 0; t < k.L; ++t) {
    gatherInputs(scene, last, k, t, x_pred, d_pred, &x, &pos_in, &active);
    socialEmbedding(social_embed_, k, x, h, active, &soc);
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
    emitStep(head_(h), k, t, eps, x, &x_pred, &d_pred, &o);
  }
  return o;
}

}  // namespace covnav::prediction::detail
