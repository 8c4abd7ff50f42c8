// The Trajectron++-style CVAE (Salzmann et al. 2020): history and neighbour encoders, a discrete
// latent of 25 categories, a GRU decoder of velocity Gaussians integrated to positions (single
// integrator). Architecture, settings and what differs from the original: docs/trajectron.md.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "covnav/core/error.h"
#include "covnav/prediction/splits.h"
#include "networks/eigen_trajectron.h"
#include "networks/learned_baselines.h"
#include "networks/trajectron_model.h"

namespace covnav::prediction::detail {

namespace {

/// Mixture components below this weight are dropped and the rest renormalized (their share of
/// any probability is below it).
constexpr double kMinComponentWeight = 1e-9;

class TrajectronPredictor final : public Predictor {
 public:
  TrajectronPredictor(std::string name, const std::string& path, const std::string& model_set,
                      bool top, NetworkBackend backend)
      : name_(std::move(name)), top_(top), backend_(backend) {
    const auto meta = readModelMeta(path, kTrajectronModelName, model_set);
    cfg_ =
        modelConfig<TrajectronConfig>(meta, path, "trajectron", {"sigma_floor_mps", "pos_scale_m"});
    net_ = loadNetwork<Trajectron>(path, cfg_);
    if (backend_ == NetworkBackend::kEigen) {
      EigenTrajectron::Options eo;
      eo.dt_s = cfg_.dt_s;
      eo.pos_scale_m = cfg_.pos_scale_m;
      eo.neighbour_radius_m = cfg_.neighbour_radius_m;
      eo.sigma_floor_mps = cfg_.sigma_floor_mps;
      eigen_ = eigenTwin<EigenTrajectron>(path, *net_, eo);
    }
  }

  std::string name() const override { return name_; }

  std::vector<core::PredictedTrajectory> predict(const Observation& obs) const override {
    std::vector<core::PredictedTrajectory> out;
    if (obs.agents.empty()) return out;
    if (std::abs(obs.dt_s - cfg_.dt_s) > 1e-9) {
      throw Error(name_ + ": trained for dt " + std::to_string(cfg_.dt_s) + " s");
    }
    SampleOptions so;
    so.obs_len = cfg_.obs_len;
    so.pred_len = obs.horizon_steps;
    const SampleSet s = samplesFromObservation(obs, so);
    // An agent last seen `shift` slots before t0 is decoded from its last observation, and its
    // steps shift .. shift + horizon - 1 are the predictions at t0 + dt, ..., t0 + horizon dt.
    int max_shift = 0;
    for (float h : s.horizon_shift) max_shift = std::max(max_shift, static_cast<int>(h));
    const int steps = obs.horizon_steps + max_shift;
    const EigenTrajectron::Output r =
        backend_ == NetworkBackend::kEigen ? eigen_.infer(s, steps) : inferLibtorch(s, steps);
    const Eigen::Index n = static_cast<Eigen::Index>(s.size), Z = r.weights.rows();
    for (Eigen::Index i = 0; i < n; ++i) {
      core::PredictedTrajectory traj;
      traj.agent_id = obs.agents[i].id;
      traj.t0_s = obs.t0_s;
      traj.dt_s = obs.dt_s;
      Eigen::Index best = 0;
      r.weights.col(i).maxCoeff(&best);  // the first of equal weights
      double kept = 0.0;
      for (Eigen::Index z = 0; z < Z; ++z) {
        if (r.weights(z, i) >= kMinComponentWeight) kept += r.weights(z, i);
      }
      const int shift = static_cast<int>(s.horizon_shift[i]);
      for (int k = 0; k < obs.horizon_steps; ++k) {
        const int row = k + shift;
        auto gaussian = [&](Eigen::Index z) {
          const Eigen::Index c = z * n + i;
          Eigen::Matrix2d cov;
          cov << r.xx(row, c), r.xy(row, c), r.xy(row, c), r.yy(row, c);
          return core::Gaussian2(
              s.origin_world[i] + Eigen::Vector2d(r.mean_x(row, c), r.mean_y(row, c)), cov);
        };
        if (top_) {
          traj.steps.emplace_back(gaussian(best));
          continue;
        }
        std::vector<core::GaussianMixture2::Component> comps;
        for (Eigen::Index z = 0; z < Z; ++z) {
          if (r.weights(z, i) < kMinComponentWeight) continue;
          comps.push_back({r.weights(z, i) / kept, gaussian(z)});
        }
        traj.steps.emplace_back(std::move(comps));
      }
      out.push_back(std::move(traj));
    }
    return out;
  }

 private:
  EigenTrajectron::Output inferLibtorch(const SampleSet& s, int steps) const {
    torch::NoGradGuard ng;
    const auto [w, o] = net_->infer(toBatch(s), steps);
    const int64_t n = w.size(0), Z = w.size(1);
    // [n, Z, P] row-major -> [P, Z * n] column-major with column z * n + i.
    auto arr = [&](const torch::Tensor& t) {
      const auto c = t.permute({1, 0, 2}).contiguous();
      return Eigen::ArrayXXf(Eigen::Map<const Eigen::ArrayXXf>(c.data_ptr<float>(), steps, Z * n));
    };
    EigenTrajectron::Output r;
    const auto wd = w.to(torch::kFloat64).t().contiguous();  // [Z, n]
    r.weights = Eigen::Map<const Eigen::ArrayXXd>(wd.data_ptr<double>(), n, Z).transpose();
    r.mean_x = arr(o.mean.select(-1, 0));
    r.mean_y = arr(o.mean.select(-1, 1));
    r.xx = arr(o.xx);
    r.xy = arr(o.xy);
    r.yy = arr(o.yy);
    return r;
  }

  std::string name_;
  bool top_;
  NetworkBackend backend_;
  TrajectronConfig cfg_;
  mutable Trajectron net_{nullptr};
  EigenTrajectron eigen_;
};

}  // namespace

std::unique_ptr<Predictor> makeTrajectronPredictor(const std::string& name, const std::string& path,
                                                   const std::string& model_set, bool top,
                                                   NetworkBackend backend) {
  try {
    return std::make_unique<TrajectronPredictor>(name, path, model_set, top, backend);
  } catch (const c10::Error& e) {
    throw Error(name + ": libtorch failed: " + e.what_without_backtrace());
  }
}

namespace {

/// The validation figures of a Trajectron on val: the mixture NLL per step (the metric), the
/// ADE / FDE (m) and PPEI_1 (0..1) of the top component, the best-of-latent ADE (m).
struct TrajectronVal {
  double nll, ade_top, fde_top, ppei1_top, best_of_z_ade;
};

TrajectronVal trajectronFigures(Trajectron& net, const Batch& val, const TrajectronConfig& cfg) {
  const auto [w, out] = net->infer(val);
  const double nll = mixtureNll(w, out, val.fut).mean().item<double>();
  const auto top = w.argmax(1);  // [B]
  const auto idx = top.view({-1, 1, 1, 1}).expand({val.size(), 1, cfg.pred_len, 2});
  const auto mean_top = out.mean.gather(1, idx).squeeze(1);  // [B,P,2]
  const auto d = (mean_top - val.fut).norm(2, -1);
  const auto pick = [&](const torch::Tensor& t) {
    return t.gather(1, top.view({-1, 1, 1}).expand({val.size(), 1, cfg.pred_len})).squeeze(1);
  };
  const auto e = val.fut - mean_top;
  const auto xx = pick(out.xx), xy = pick(out.xy), yy = pick(out.yy);
  const auto ex = e.select(-1, 0), ey = e.select(-1, 1);
  const auto d2 = (yy * ex * ex - 2 * xy * ex * ey + xx * ey * ey) / (xx * yy - xy * xy);
  const auto ade_z = (out.mean - val.fut.unsqueeze(1)).norm(2, -1).mean(-1);  // [B,Z]
  return TrajectronVal{nll, d.mean().item<double>(),
                       d.select(1, cfg.pred_len - 1).mean().item<double>(),
                       (d2 < 1.0).to(torch::kFloat64).mean().item<double>(),
                       std::get<0>(ade_z.min(1)).mean().item<double>()};
}

/// The model file's metadata: the shared fields, the loss and the final validation figures.
nlohmann::json trajectronMetadata(const TrainOptions& o, const TrajectronConfig& cfg,
                                  std::size_t train_samples, std::size_t val_samples,
                                  const TrainLoopResult& res, const TrajectronVal& v) {
  nlohmann::json meta =
      trainedModelMetadata(kTrajectronModelName, o, cfg.dt_s, cfg.obs_len, cfg.pred_len,
                           cfg.pos_scale_m, nlohmann::json(cfg), train_samples, val_samples, res);
  meta["loss"] = {{"kl_warmup_epochs", kTrajectronKlWarmupEpochs},
                  {"log_likelihood_cap", kTrajectronLogLikelihoodCap}};
  meta["val_mixture_nll"] = v.nll;
  meta["val_top_ade_m"] = v.ade_top;
  meta["val_top_fde_m"] = v.fde_top;
  meta["val_top_ppei1"] = 100 * v.ppei1_top;
  meta["val_best_of_latent_ade_m"] = v.best_of_z_ade;
  return meta;
}

}  // namespace

TrainReport trainTrajectron(const TrainOptions& o) {
  torch::set_num_threads(o.threads);
  torch::manual_seed(o.seed);
  TrajectronConfig cfg;
  SampleOptions so;
  so.obs_len = cfg.obs_len;
  so.pred_len = cfg.pred_len;
  const auto train_s = samplesFromWindows(trainingWindows(o.data_root, o.split, "train"), so);
  const auto val_s = samplesFromWindows(trainingWindows(o.data_root, o.split, "val"), so);
  if (train_s.size == 0 || val_s.size == 0) throw Error("trajectron training: no samples");
  cfg.pos_scale_m = rmsObservedPosition(train_s);
  Trajectron net(cfg);
  const Batch train = toBatch(train_s), val = toBatch(val_s);
  TrainLoopConfig lc = trainLoopConfigFor(o, kTrajectronModelName);
  lc.epochs = o.epochs > 0 ? o.epochs : kTrajectronDefaultEpochs;
  lc.batch_size = 256;
  lc.lr = 1e-3;
  lc.patience = 3;
  lc.lr_patience = 2;
  auto batch_loss = [&](const Batch& b, torch::Generator& gen, int epoch) {
    return trajectronLoss(net, b, gen, epoch, /*augment=*/true);
  };
  int round = 0;
  auto validate = [&]() {
    const TrajectronVal v = trajectronFigures(net, val, cfg);
    std::fprintf(stderr,
                 "trajectron %s validation %d: mixture NLL %.4f, top ADE %.4f m, FDE %.4f m, top "
                 "PPEI1 %.1f %%, best-of-%d ADE %.4f m\n",
                 o.split.c_str(), ++round, v.nll, v.ade_top, v.fde_top, 100 * v.ppei1_top,
                 cfg.latent, v.best_of_z_ade);
    return v.nll;
  };
  const auto res = runTrainLoop(*net, train, batch_loss, validate, lc);
  TrajectronVal v;
  {
    torch::NoGradGuard ng;
    v = trajectronFigures(net, val, cfg);
  }
  const std::string path = baselineModelPath(o.models_dir, kTrajectronModelName, o.split);
  saveModelFile(path, trajectronMetadata(o, cfg, train_s.size, val_s.size, res, v), *net);
  TrainReport rep = trainReportFor(path, res, "val mixture NLL per step (nats)");
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "trajectron %s: %zu train / %zu val samples, best epoch %d of %d, val mixture NLL "
                "%.4f, top ADE %.4f m, FDE %.4f m, top PPEI1 %.1f %%, best-of-%d ADE %.4f m, %.0f "
                "s%s",
                o.split.c_str(), train_s.size, val_s.size, rep.best_epoch, rep.epochs_run, v.nll,
                v.ade_top, v.fde_top, 100 * v.ppei1_top, cfg.latent, v.best_of_z_ade, rep.seconds,
                res.resumed ? " (this run, resumed)" : "");
  rep.summary = buf;
  return rep;
}

}  // namespace covnav::prediction::detail
