// Social-LSTM (Alahi et al. 2016): one LSTM per agent with shared weights and social pooling of
// the neighbours' hidden states on a grid, trained by the one-step NLL, rolled out at test time.
// Architecture, settings and what differs from the paper: docs/social_lstm.md.
#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

#include "covnav/core/error.h"
#include "covnav/prediction/splits.h"
#include "networks/eigen_social_lstm.h"
#include "networks/learned_baselines.h"
#include "networks/social_lstm_model.h"

namespace covnav::prediction::detail {

SceneBatch toSceneBatch(const SceneSet& set, const std::vector<std::size_t>& scenes) {
  const int64_t S = static_cast<int64_t>(scenes.size()), L = set.slots;
  int64_t N = 1;
  for (std::size_t s : scenes) N = std::max<int64_t>(N, static_cast<int64_t>(set.agentsIn(s)));
  std::vector<float> pos(S * N * L * 2, 0.0f), mask(S * N * L, 0.0f), target(S * N, 0.0f),
      present(S * N, 0.0f);
  for (int64_t b = 0; b < S; ++b) {
    const std::size_t first = set.first_agent[scenes[b]], n = set.agentsIn(scenes[b]);
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t a = first + k, row = b * N + k;
      std::copy_n(set.pos.begin() + a * L * 2, L * 2, pos.begin() + row * L * 2);
      std::copy_n(set.mask.begin() + a * L, L, mask.begin() + row * L);
      target[row] = set.target[a];
      present[row] = 1.0f;
    }
  }
  auto tensor = [](std::vector<float>& v, std::vector<int64_t> shape) {
    return torch::from_blob(v.data(), shape, torch::kFloat32).clone();
  };
  return {tensor(pos, {S, N, L, 2}), tensor(mask, {S, N, L}), tensor(target, {S, N}),
          tensor(present, {S, N})};
}

SceneBatch replicateScenes(const SceneBatch& b, int64_t copies) {
  auto rep = [copies](const torch::Tensor& t) { return t.repeat_interleave(copies, 0); };
  return {rep(b.pos), rep(b.mask), rep(b.target), rep(b.present)};
}

SceneBatch rotateScenes(const SceneBatch& b, const torch::Tensor& angles) {
  const auto c = torch::cos(angles), s = torch::sin(angles);
  const auto rt = torch::stack({torch::stack({c, s}, -1), torch::stack({-s, c}, -1)}, 1);
  SceneBatch o = b;
  const auto shape = b.pos.sizes().vec();
  o.pos = torch::bmm(b.pos.reshape({shape[0], -1, 2}), rt).reshape(shape);
  return o;
}

namespace {

/// The predictor: every agent of the observation rolled out together (docs/social_lstm.md).
class SocialLstmPredictor final : public Predictor {
 public:
  SocialLstmPredictor(std::string name, const std::string& path, const std::string& model_set,
                      int samples, unsigned seed, NetworkBackend backend)
      : name_(std::move(name)), samples_(samples), seed_(seed), backend_(backend) {
    if (samples_ < 0) throw Error(name_ + ": samples must be >= 0");
    const auto meta = readModelMeta(path, kSocialLstmModelName, model_set);
    cfg_ =
        modelConfig<SocialLstmConfig>(meta, path, "social_lstm", {"sigma_floor_m", "step_scale_m"});
    net_ = loadNetwork<SocialLstm>(path, cfg_);
    if (backend_ == NetworkBackend::kEigen) {
      EigenSocialLstm::Options eo;
      eo.obs_len = cfg_.obs_len;
      eo.grid = cfg_.grid;
      eo.cell_m = cfg_.cell_m;
      eo.step_scale_m = cfg_.step_scale_m;
      eo.sigma_floor_m = cfg_.sigma_floor_m;
      eigen_ = eigenTwin<EigenSocialLstm>(path, *net_, eo);
    }
  }

  std::string name() const override { return name_; }

  std::vector<core::PredictedTrajectory> predict(const Observation& obs) const override {
    std::vector<core::PredictedTrajectory> out;
    if (obs.agents.empty()) return out;
    if (std::abs(obs.dt_s - cfg_.dt_s) > 1e-9) {
      throw Error(name_ + ": trained for dt " + std::to_string(cfg_.dt_s) + " s");
    }
    const int P = obs.horizon_steps;
    const SceneSet scene = sceneFromObservation(obs, cfg_.obs_len);
    const int copies = std::max(1, samples_);
    const Eigen::Index A = static_cast<Eigen::Index>(scene.agents());
    std::vector<float> eps;
    if (samples_ > 0) {
      // Standard normals [copies, A, obs_len + P - 1, 2], the same for both backends.
      std::mt19937 rng(seed_);
      std::normal_distribution<float> normal;
      eps.resize(static_cast<std::size_t>(copies) * A * (cfg_.obs_len + P - 1) * 2);
      for (float& e : eps) e = normal(rng);
    }
    const EigenSocialLstm::Output r =
        backend_ == NetworkBackend::kEigen
            ? eigen_.rollout(scene, P, eps.empty() ? nullptr : eps.data(), copies)
            : rolloutLibtorch(scene, P, eps, copies);
    const Eigen::Vector2d origin = scene.origin_world[0];
    for (Eigen::Index a = 0; a < A; ++a) {
      core::PredictedTrajectory traj;
      traj.agent_id = obs.agents[a].id;
      traj.t0_s = obs.t0_s;
      traj.dt_s = obs.dt_s;
      for (int k = 0; k < P; ++k) {
        // Moment matching over the copies (one copy: the mean rollout's one-step Gaussian): the
        // mean of the conditional means, and the mean conditional covariance plus the spread of
        // the conditional means (law of total covariance).
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
        for (int c = 0; c < copies; ++c) {
          const Eigen::Index col = c * A + a;
          mean += Eigen::Vector2d(r.mean_x(k, col), r.mean_y(k, col));
        }
        mean /= copies;
        for (int c = 0; c < copies; ++c) {
          const Eigen::Index col = c * A + a;
          const double sx = r.sx(k, col), sy = r.sy(k, col), rho = r.rho(k, col);
          Eigen::Matrix2d s;
          s << sx * sx, rho * sx * sy, rho * sx * sy, sy * sy;
          const Eigen::Vector2d dm = Eigen::Vector2d(r.mean_x(k, col), r.mean_y(k, col)) - mean;
          cov += (s + dm * dm.transpose()) / copies;
        }
        traj.steps.emplace_back(core::Gaussian2(origin + mean, cov));
      }
      out.push_back(std::move(traj));
    }
    return out;
  }

 private:
  EigenSocialLstm::Output rolloutLibtorch(const SceneSet& scene, int P, std::vector<float> eps,
                                          int copies) const {
    torch::NoGradGuard ng;
    const int64_t A = static_cast<int64_t>(scene.agents()), L = cfg_.obs_len + P - 1;
    const SceneBatch b = replicateScenes(toSceneBatch(scene, {0}), copies);
    torch::Tensor e;
    if (!eps.empty()) e = torch::from_blob(eps.data(), {copies, A, L, 2}, torch::kFloat32).clone();
    const auto r = net_->rollout(b, P, e);
    // [copies, A, P] row-major is [P, copies * A] column-major.
    auto arr = [&](const torch::Tensor& t) {
      const auto c = t.contiguous();
      return Eigen::ArrayXXf(Eigen::Map<const Eigen::ArrayXXf>(c.data_ptr<float>(), P, copies * A));
    };
    EigenSocialLstm::Output o;
    o.pos_x = arr(r.pos.select(-1, 0));
    o.pos_y = arr(r.pos.select(-1, 1));
    o.mean_x = arr(r.cond_mean.select(-1, 0));
    o.mean_y = arr(r.cond_mean.select(-1, 1));
    o.sx = arr(r.sx);
    o.sy = arr(r.sy);
    o.rho = arr(r.rho);
    return o;
  }

  std::string name_;
  int samples_;
  unsigned seed_;
  NetworkBackend backend_;
  SocialLstmConfig cfg_;
  mutable SocialLstm net_{nullptr};
  EigenSocialLstm eigen_;
};

/// Groups of scenes of similar size holding at most `budget` padded agents each (a scene larger
/// than the budget is a group of its own): scenes sorted by agent count, ties in a seeded random
/// order, then cut into consecutive groups.
std::vector<std::vector<std::size_t>> sceneGroups(const SceneSet& set, std::size_t budget,
                                                  unsigned seed) {
  std::vector<std::size_t> order(set.scenes());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return set.agentsIn(a) < set.agentsIn(b); });
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::size_t> cur;
  for (std::size_t s : order) {
    // Sorted ascending, so the newest scene is the largest: padded size = count * its size.
    if (!cur.empty() && (cur.size() + 1) * set.agentsIn(s) > budget) {
      groups.push_back(std::move(cur));
      cur.clear();
    }
    cur.push_back(s);
  }
  if (!cur.empty()) groups.push_back(std::move(cur));
  return groups;
}

constexpr std::size_t kSocialLstmAgentsPerBatch = 256;  ///< padded agents per training batch

/// Validation figures of the mean rollout over the target agents.
struct SocialLstmVal {
  double ade = 0, fde = 0, nll = 0, ppei1 = 0;
};

SocialLstmVal validateSocialLstm(SocialLstm& net, const std::vector<SceneBatch>& val) {
  const int64_t T = net->cfg.obs_len, P = net->cfg.pred_len;
  double disp = 0, fde = 0, n_steps = 0, n_targets = 0, nll = 0, n_nll = 0, inside = 0;
  for (const auto& b : val) {
    const auto r = net->rollout(b, static_cast<int>(P));
    const auto truth = b.pos.narrow(2, T, P);
    const auto tgt = b.target;                   // [S,N]
    const auto d = (r.pos - truth).norm(2, -1);  // [S,N,P]
    disp += (d * tgt.unsqueeze(-1)).sum().item<double>();
    fde += (d.select(2, P - 1) * tgt).sum().item<double>();
    n_steps += tgt.sum().item<double>() * P;
    n_targets += tgt.sum().item<double>();
    const CovOut g{r.sx, r.sy, r.rho};
    const auto e = truth - r.cond_mean;
    const auto d2 = mahalanobisSq({g.sx.flatten(0, 1), g.sy.flatten(0, 1), g.rho.flatten(0, 1)},
                                  e.flatten(0, 1));
    inside += ((d2 < 1.0).to(torch::kFloat32).view_as(d) * tgt.unsqueeze(-1)).sum().item<double>();
    const auto [total, count] = net->teacherForcedNll(b);
    nll += total.item<double>();
    n_nll += count.item<double>();
  }
  return {disp / n_steps, fde / n_targets, nll / std::max(1.0, n_nll), inside / n_steps};
}

}  // namespace

std::unique_ptr<Predictor> makeSocialLstmPredictor(const std::string& name, const std::string& path,
                                                   const std::string& model_set, int samples,
                                                   unsigned seed, NetworkBackend backend) {
  try {
    return std::make_unique<SocialLstmPredictor>(name, path, model_set, samples, seed, backend);
  } catch (const c10::Error& e) {
    throw Error(name + ": libtorch failed: " + e.what_without_backtrace());
  }
}

TrainReport trainSocialLstm(const TrainOptions& o) {
  torch::set_num_threads(o.threads);
  torch::manual_seed(o.seed);
  SocialLstmConfig cfg;
  const auto train_w = trainingWindows(o.data_root, o.split, "train");
  const auto val_w = trainingWindows(o.data_root, o.split, "val");
  const SceneSet train_s = scenesFromWindows(train_w, cfg.obs_len, cfg.pred_len);
  const SceneSet val_s = scenesFromWindows(val_w, cfg.obs_len, cfg.pred_len);
  if (train_s.scenes() == 0 || val_s.scenes() == 0) throw Error("social_lstm training: no scenes");
  cfg.step_scale_m = rmsStepDisplacement(train_s);
  SocialLstm net(cfg);
  std::vector<SceneBatch> train_b, val_b;
  for (const auto& g : sceneGroups(train_s, kSocialLstmAgentsPerBatch, o.seed)) {
    train_b.push_back(toSceneBatch(train_s, g));
  }
  for (const auto& g : sceneGroups(val_s, kSocialLstmAgentsPerBatch, o.seed)) {
    val_b.push_back(toSceneBatch(val_s, g));
  }
  std::size_t val_targets = 0;
  for (float t : val_s.target) val_targets += t > 0;
  TrainLoopConfig lc = trainLoopConfigFor(o, "social_lstm");
  lc.epochs = o.epochs > 0 ? o.epochs : kSocialLstmDefaultEpochs;
  lc.batch_size = 1;  // one group of scenes per step
  lc.lr = 1e-3;
  lc.patience = 3;
  lc.lr_patience = 2;
  auto batch_loss = [&](const torch::Tensor& idx, torch::Generator& gen, int) {
    return socialLstmLoss(net, train_b[idx[0].item<int64_t>()], gen, /*augment=*/true);
  };
  int round = 0;
  auto validate = [&]() {
    const auto v = validateSocialLstm(net, val_b);
    std::fprintf(stderr,
                 "social_lstm %s validation %d: mean-rollout ADE %.4f m, FDE %.4f m, one-step "
                 "PPEI1 %.1f %%, teacher-forced NLL %.4f\n",
                 o.split.c_str(), ++round, v.ade, v.fde, 100 * v.ppei1, v.nll);
    return v.ade;
  };
  const auto res =
      runTrainLoop(*net, static_cast<int64_t>(train_b.size()), batch_loss, validate, lc);
  SocialLstmVal v;
  {
    torch::NoGradGuard ng;
    v = validateSocialLstm(net, val_b);
  }
  const std::string path = baselineModelPath(o.models_dir, kSocialLstmModelName, o.split);
  std::size_t train_targets = 0;
  for (float t : train_s.target) train_targets += t > 0;
  nlohmann::json meta =
      trainedModelMetadata(kSocialLstmModelName, o, cfg.dt_s, cfg.obs_len, cfg.pred_len,
                           cfg.step_scale_m, nlohmann::json(cfg), train_targets, val_targets, res);
  meta["train_scenes"] = train_s.scenes();
  meta["train_agents"] = train_s.agents();
  meta["val_ade_m"] = v.ade;
  meta["val_fde_m"] = v.fde;
  meta["val_one_step_ppei1"] = 100 * v.ppei1;
  meta["val_teacher_forced_nll"] = v.nll;
  saveModelFile(path, meta, *net);
  TrainReport rep = trainReportFor(path, res, "val ADE of the mean rollout (m)");
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "social_lstm %s: %zu train scenes (%zu agents) / %zu val targets, best epoch %d of "
                "%d, val ADE %.4f m, FDE %.4f m, one-step PPEI1 %.1f %%, teacher-forced NLL "
                "%.4f, %.0f s%s",
                o.split.c_str(), train_s.scenes(), train_s.agents(), val_targets, rep.best_epoch,
                rep.epochs_run, v.ade, v.fde, 100 * v.ppei1, v.nll, rep.seconds,
                res.resumed ? " (this run, resumed)" : "");
  rep.summary = buf;
  return rep;
}

}  // namespace covnav::prediction::detail
