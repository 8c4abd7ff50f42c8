// CovarianceNet (Postnikov, Gamayunov, Ferrer 2021): a conditional VAE that predicts the
// covariance of every future step around the means of another predictor (the SFM with learned
// goals in the paper). Architecture, loss and every hyper-parameter: docs/covariance_net.md.
#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <utility>
#include <vector>

#include "covnav/core/error.h"
#include "covnav/core/progress.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/metrics.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"
#include "networks/covariance_net_model.h"
#include "networks/eigen_nn.h"
#include "networks/networks.h"
#include "networks/nn_torch.h"

namespace covnav::prediction::detail {

namespace {

/// An agent seen only once has no velocity. The network, trained on full 3.2 s histories,
/// predicts such a walker standing with a standing walker's spread: its truth lay within 3
/// sigma at steps 1-3 in about 10 % of the cases on the ETH/UCY test scenes (docs/calibration.md,
/// "Tracks that just began"). Its prediction gets the variance of an unknown velocity instead,
/// as the kinematic predictors give it: (s h)^2 per axis at h seconds after its sample, s =
/// KinematicOptions::unknown_speed_std_mps (1 m/s).
void widenUnknownVelocity(const Observation& obs, std::vector<core::PredictedTrajectory>& preds) {
  const double s = KinematicOptions{}.unknown_speed_std_mps;
  // The tracks of one sample (few: those that began this frame), with their sample's time.
  std::vector<std::pair<int, double>> once;
  for (const core::AgentTrack& a : obs.agents)
    if (a.size() == 1) once.emplace_back(a.id, a.t_s.back());
  if (once.empty()) return;
  for (auto& traj : preds) {
    const auto it = std::find_if(once.begin(), once.end(),
                                 [&](const auto& o) { return o.first == traj.agent_id; });
    if (it == once.end()) continue;
    for (std::size_t k = 0; k < traj.steps.size(); ++k) {
      const double h = traj.t0_s + static_cast<double>(k + 1) * traj.dt_s - it->second;
      const core::Gaussian2& g = traj.steps[k].top();
      traj.steps[k] = core::GaussianMixture2(
          core::Gaussian2(g.mean(), g.cov() + s * s * h * h * Eigen::Matrix2d::Identity()));
    }
  }
}

/// The predictor: base means from another registered predictor, covariances from the network.
/// The network runs on the Eigen path (eigen_nn.h; the default) or on libtorch (the reference).
/// kSampled on the Eigen path draws its K codes from its own seeded std::mt19937, so they are
/// other draws of the same prior than libtorch's (results agree in distribution, not bit for bit).
class CovNetPredictor final : public Predictor {
 public:
  using Mode = CovNetMode;

  CovNetPredictor(std::string name, const std::string& path, const PredictorConfig& config,
                  Mode mode, int samples, NetworkBackend backend)
      : name_(std::move(name)), mode_(mode), samples_(samples), backend_(backend) {
    if (mode_ == Mode::kSampled && samples_ < 1) throw Error(name_ + ": needs at least one sample");
    LoadedCovNet m = loadCovNetModel(path, kCovNetModelName, config, backend);
    cfg_ = m.cfg;
    net_ = m.net;
    eigen_ = std::move(m.eigen);
    base_ = std::move(m.base);
    if (mode_ == Mode::kCalibrated) {
      try {
        calibration_ = m.meta.at("calibration").get<std::vector<double>>();
        if (static_cast<int>(calibration_.size()) != cfg_.pred_len) throw Error("length");
      } catch (const std::exception& e) {
        throw Error(path + ": bad covnet calibration metadata: " + e.what());
      }
    }
  }

  std::string name() const override { return name_; }

  /// The base predictor's stages, then "covnet": the network, timed as the rest of predict().
  std::vector<PredictorStage> stages() const override {
    auto out = base_->stages();
    if (!out.empty()) out.push_back({"covnet", "the CovarianceNet", {}, {}});
    return out;
  }

  std::vector<core::PredictedTrajectory> predict(const Observation& obs) const override {
    auto preds = base_->predict(obs);
    if (obs.agents.empty()) return preds;
    auto samples = samplesFromObservation(obs, sampleOptions(obs));
    setBaseMeans(samples, preds);
    setCovariances(moments(samples), 0, preds);
    widenUnknownVelocity(obs, preds);
    return preds;
  }

  /// The base predictor's predictMany(), then the network once over the agents of all scenes
  /// (every agent's output depends only on its own sample: the same bits as scene by scene). The
  /// sampled mode draws its codes per call, so it goes scene by scene.
  std::vector<std::vector<core::PredictedTrajectory>> predictMany(
      const std::vector<Observation>& scenes) const override {
    if (backend_ != NetworkBackend::kEigen || mode_ == Mode::kSampled) {
      return Predictor::predictMany(scenes);
    }
    auto preds = base_->predictMany(scenes);
    SampleSet all;
    std::vector<Eigen::Index> first;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      first.push_back(static_cast<Eigen::Index>(all.size));
      if (scenes[s].agents.empty()) continue;
      auto one = samplesFromObservation(scenes[s], sampleOptions(scenes[s]));
      setBaseMeans(one, preds[s]);
      if (all.size == 0) {
        all = std::move(one);
      } else {
        all.append(one);
      }
    }
    if (all.size == 0) return preds;
    const Moments m = moments(all);
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      setCovariances(m, first[s], preds[s]);
      widenUnknownVelocity(scenes[s], preds[s]);
    }
    return preds;
  }

 private:
  SampleOptions sampleOptions(const Observation& obs) const {
    if (std::abs(obs.dt_s - cfg_.dt_s) > 1e-9 || obs.horizon_steps != cfg_.pred_len) {
      throw Error(name_ + ": trained for dt " + std::to_string(cfg_.dt_s) + " s and " +
                  std::to_string(cfg_.pred_len) + " steps");
    }
    SampleOptions so;
    so.obs_len = cfg_.obs_len;
    so.pred_len = cfg_.pred_len;
    return so;
  }

  /// Covariance entries [P, n] (column i = agent i), m^2, before calibration.
  struct Moments {
    Eigen::ArrayXXd xx, xy, yy;
  };

  Moments moments(const SampleSet& samples) const {
    return backend_ == NetworkBackend::kEigen ? momentsEigen(samples) : momentsLibtorch(samples);
  }

  /// Trajectory i of `preds` keeps its means and gets the covariances of moment column first + i
  /// (times the calibration factors in the calibrated mode).
  void setCovariances(const Moments& m, Eigen::Index first,
                      std::vector<core::PredictedTrajectory>& preds) const {
    for (std::size_t i = 0; i < preds.size(); ++i) {
      auto& traj = preds[i];
      const Eigen::Index col = first + static_cast<Eigen::Index>(i);
      for (int k = 0; k < cfg_.pred_len; ++k) {
        const double c = mode_ == Mode::kCalibrated ? calibration_[k] : 1.0;
        Eigen::Matrix2d cov;
        cov << c * m.xx(k, col), c * m.xy(k, col), c * m.xy(k, col), c * m.yy(k, col);
        traj.steps[k] = core::GaussianMixture2(core::Gaussian2(traj.steps[k].top().mean(), cov));
      }
    }
  }

  Moments momentsEigen(const SampleSet& samples) const {
    const int P = cfg_.pred_len;
    const Eigen::Index n = static_cast<Eigen::Index>(samples.size);
    Moments m;
    if (mode_ != Mode::kSampled) {
      const auto o = eigen_.inferPriorMean(samples);
      const Eigen::ArrayXXd sx = o.sx.cast<double>(), sy = o.sy.cast<double>();
      m.xx = sx.square();
      m.yy = sy.square();
      m.xy = o.rho.cast<double>() * sx * sy;
      return m;
    }
    // All K codes in one decoder pass: column k * n + i is sample k of agent i.
    const int K = samples_;
    const NnMatrix e = eigen_.encode(samples);
    const auto [mu, logvar] = eigen_.prior(e);
    std::mt19937 rng(12345);
    std::normal_distribution<float> normal;
    NnMatrix z(mu.rows(), K * n);
    for (int k = 0; k < K; ++k) {
      for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index r = 0; r < mu.rows(); ++r) {
          z(r, k * n + i) = mu(r, i) + std::exp(0.5f * logvar(r, i)) * normal(rng);
        }
      }
    }
    std::vector<float> base;
    base.reserve(samples.base.size() * K);
    for (int k = 0; k < K; ++k) base.insert(base.end(), samples.base.begin(), samples.base.end());
    const auto o = eigen_.decode(e.replicate(1, K), z, base.data(), P);
    m.xx = m.xy = m.yy = Eigen::ArrayXXd::Zero(P, n);
    for (int k = 0; k < K; ++k) {
      const Eigen::ArrayXXd sx = o.sx.middleCols(k * n, n).cast<double>(),
                            sy = o.sy.middleCols(k * n, n).cast<double>();
      m.xx += sx.square() / K;
      m.yy += sy.square() / K;
      m.xy += o.rho.middleCols(k * n, n).cast<double>() * sx * sy / K;
    }
    return m;
  }

  Moments momentsLibtorch(const SampleSet& samples) const {
    torch::NoGradGuard ng;
    const Batch b = toBatch(samples);
    const int64_t n = b.size(), P = cfg_.pred_len;
    torch::Tensor cxx, cxy, cyy;
    if (mode_ == Mode::kSampled) {
      auto gen = at::make_generator<at::CPUGeneratorImpl>(12345);
      cxx = torch::zeros({n, P});
      cxy = torch::zeros({n, P});
      cyy = torch::zeros({n, P});
      for (int k = 0; k < samples_; ++k) {
        const auto c = net_->infer(b, true, &gen);
        cxx += c.sx * c.sx / samples_;
        cyy += c.sy * c.sy / samples_;
        cxy += c.rho * c.sx * c.sy / samples_;
      }
    } else {
      const auto c = net_->infer(b, false);
      cxx = c.sx * c.sx;
      cyy = c.sy * c.sy;
      cxy = c.rho * c.sx * c.sy;
    }
    // [n, P] row-major tensors are [P, n] column-major arrays.
    auto toArray = [&](const torch::Tensor& t) {
      const auto d = t.to(torch::kFloat64).contiguous();
      return Eigen::ArrayXXd(Eigen::Map<const Eigen::ArrayXXd>(d.data_ptr<double>(), P, n));
    };
    return {toArray(cxx), toArray(cxy), toArray(cyy)};
  }

  std::string name_;
  Mode mode_;
  int samples_;
  NetworkBackend backend_;
  CovNetConfig cfg_;
  std::vector<double> calibration_;
  mutable CovNet net_{nullptr};
  EigenCovNet eigen_;
  std::unique_ptr<Predictor> base_;
};

}  // namespace

std::string covnetVariantBase(const std::string& variant) {
  return variant == "covnet_cv" ? "cv" : "sfm_goal";
}

namespace {

/// Every metadata field that changes what the file means, against what its name and covnav's
/// protocol say: the variant (covnet vs covnet_cv: a file copied under another variant's name),
/// the base predictor, the sigma floor and the position scale (dt and lengths: readModelMeta).
void checkCovNetMeta(const std::string& path, const std::string& model_name,
                     const std::string& model_set, const nlohmann::json& meta,
                     const CovNetConfig& cfg) {
  auto bad = [&](const std::string& field, const std::string& what) {
    throw Error(path + ": metadata field '" + field + "' " + what +
                " (the file was renamed or trained differently; retrain with covnav train)");
  };
  // The variant the file name says: <variant>_<set>.pt.
  std::string named = std::filesystem::path(path).stem().string();
  const std::string suffix = "_" + model_set;
  const bool has_suffix = named.size() > suffix.size() &&
                          named.compare(named.size() - suffix.size(), suffix.size(), suffix) == 0;
  named = has_suffix ? named.substr(0, named.size() - suffix.size()) : std::string();
  std::string variant = model_name;
  if (meta.contains("variant")) {
    if (!meta["variant"].is_string()) bad("variant", "is not a string");
    variant = meta["variant"].get<std::string>();
  }
  if (!named.empty() && variant != named)
    bad("variant", "is '" + variant + "' but the file name says '" + named + "'");
  if (cfg.base != covnetVariantBase(variant))
    bad("config.base", "is '" + cfg.base + "', but " + variant + " is trained around '" +
                           covnetVariantBase(variant) + "'");
  // dt and the lengths: readModelMeta.
  if (!(cfg.sigma_floor_m > 0.0 && cfg.sigma_floor_m < 10.0))
    bad("config.sigma_floor_m", "is " + std::to_string(cfg.sigma_floor_m) + ", not in (0, 10) m");
  if (!(cfg.pos_scale_m > 0.0 && std::isfinite(cfg.pos_scale_m)))
    bad("config.pos_scale_m", "is not a positive number");
}

}  // namespace

LoadedCovNet loadCovNetModel(const std::string& path, const std::string& model_name,
                             const PredictorConfig& config, NetworkBackend backend) {
  LoadedCovNet m;
  m.meta = readModelMeta(path, model_name, config.model_set);
  // The sigma floor always comes from the file, never from a default.
  m.cfg = modelConfig<CovNetConfig>(m.meta, path, model_name, {"sigma_floor_m"});
  checkCovNetMeta(path, model_name, config.model_set, m.meta, m.cfg);
  m.net = loadNetwork<CovNet>(path, m.cfg);
  if (backend == NetworkBackend::kEigen) {
    EigenCovNet::Options eo;
    eo.dt_s = m.cfg.dt_s;
    eo.pos_scale_m = m.cfg.pos_scale_m;
    eo.sigma_floor_m = m.cfg.sigma_floor_m;
    eo.head_outputs = m.cfg.head_outputs;
    m.eigen = eigenTwin<EigenCovNet>(path, *m.net, eo);
  }
  m.base = PredictorRegistry::instance().create(m.cfg.base, config);
  if (isOracle(*m.base)) throw Error(path + ": base predictor '" + m.cfg.base + "' is an oracle");
  return m;
}

std::unique_ptr<Predictor> makeCovNetPredictor(const std::string& name, const std::string& path,
                                               const PredictorConfig& config, CovNetMode mode,
                                               int samples, NetworkBackend backend) {
  try {
    return std::make_unique<CovNetPredictor>(name, path, config, mode, samples, backend);
  } catch (const c10::Error& e) {
    throw Error(name + ": libtorch failed: " + e.what_without_backtrace());
  }
}

std::string covnetModelPath(const std::string& models_dir, const std::string& variant,
                            const std::string& split) {
  return (std::filesystem::path(models_dir) / (variant + "_" + split + ".pt")).string();
}

void registerCovarianceNetPredictors(PredictorRegistry& registry) {
  using Mode = CovNetPredictor::Mode;
  auto add = [&](const std::string& name, const std::string& file, Mode mode, int k,
                 const std::string& what) {
    registry.add({name,
                  what,
                  false,
                  [=](const PredictorConfig& config) -> std::unique_ptr<Predictor> {
                    const int samples = mode == Mode::kSampled && config.options.samples > 0
                                            ? config.options.samples
                                            : k;
                    return makeCovNetPredictor(
                        name, covnetModelPath(config.models_dir, file, config.model_set), config,
                        mode, samples, networkBackendFor(config.options));
                  },
                  {file + "_<set>.pt"},
                  covnetVariantBase(file)});
  };
  add("covnet", "covnet", Mode::kPriorMean, 1,
      "CovarianceNet around sfm_goal, z at the prior mean (the paper's method)");
  add("covnet_k", "covnet", Mode::kSampled, 20,
      "CovarianceNet around sfm_goal, covariances averaged over 20 prior samples of z");
  add("covnet_cal", "covnet", Mode::kCalibrated, 1,
      "covnet with per-horizon temperature scaling fitted on val (beyond the paper)");
  add("covnet_cv", "covnet_cv", Mode::kPriorMean, 1,
      "CovarianceNet around constant velocity, z at the prior mean");
}

CovNetSamples covnetTrainingSamples(const TrainOptions& o, const std::string& base_name,
                                    const std::vector<Window>& train_w,
                                    const std::vector<Window>& val_w, const std::string& what) {
  SampleOptions so;
  CovNetSamples s{samplesFromWindows(train_w, so), samplesFromWindows(val_w, so)};
  if (s.train.size == 0 || s.val.size == 0) throw Error(what + " training: no samples");
  PredictorConfig base_config;
  base_config.models_dir = o.models_dir;
  base_config.model_set = o.split;
  const auto base = PredictorRegistry::instance().create(base_name, base_config);
  s.train.base =
      baseMeansForWindows(*base, train_w, s.train, o.progress, "base " + base_name + " train");
  s.val.base = baseMeansForWindows(*base, val_w, s.val, o.progress, "base " + base_name + " val");
  return s;
}

namespace {

/// The validation metric: NLL per step with z at the prior mean. Logged beside it (round
/// `round` of run `label`): the NLL with z from the posterior (the gap between the two is what
/// the prior has not learnt), PPEI_1/3 and the worst per-step NLL (overconfidence shows there
/// first).
double covnetValidation(CovNet& net, const Batch& val, const torch::Tensor& val_err, unsigned seed,
                        const std::string& label, int round) {
  const auto c = net->infer(val, false);
  const auto nll = gaussianNll(c, val_err);
  const double val_nll = nll.mean().item<double>();
  auto gen = at::make_generator<at::CPUGeneratorImpl>(seed);
  const auto post = net->trainForward(val, gen);
  const auto d2 = mahalanobisSq(c, val_err);
  std::fprintf(
      stderr,
      "%s validation %d: NLL prior-mean %.4f posterior %.4f, KL %.3f, PPEI1 %.1f %%, "
      "PPEI3 %.1f %%, max step NLL %.1f\n",
      label.c_str(), round, val_nll, gaussianNll(post.posterior, val_err).mean().item<double>(),
      post.kl.mean().item<double>(), 100 * (d2 < 1.0).to(torch::kFloat64).mean().item<double>(),
      100 * (d2 < 9.0).to(torch::kFloat64).mean().item<double>(), nll.max().item<double>());
  return val_nll;
}

/// The trained network on val: per-horizon temperatures and the PPEI_1/3 fractions (0..1).
struct ValCalibration {
  std::vector<double> temperatures;
  double ppei1 = 0.0, ppei3 = 0.0;
};

/// Per-horizon temperature scaling on val (Guo et al. 2017): the NLL-optimal factor c_k of
/// Sigma' = c_k Sigma is mean(d_k^2) / 2.
ValCalibration calibrateOnVal(CovNet& net, const Batch& val, const torch::Tensor& val_err,
                              int pred_len) {
  ValCalibration cal;
  torch::NoGradGuard ng;
  const auto c = net->infer(val, false);
  const auto d2 = mahalanobisSq(c, val_err);  // [N,P]
  const auto t = (d2.mean(0) / 2.0).to(torch::kFloat64).contiguous();
  for (int k = 0; k < pred_len; ++k) cal.temperatures.push_back(t[k].item<double>());
  cal.ppei1 = (d2 < 1.0).to(torch::kFloat64).mean().item<double>();
  cal.ppei3 = (d2 < 9.0).to(torch::kFloat64).mean().item<double>();
  return cal;
}

/// The model file's metadata: the shared fields, the variant, the loss, the calibration and
/// the validation figures.
nlohmann::json covnetMetadata(const TrainOptions& o, const std::string& variant,
                              const CovNetConfig& cfg, const CovNetSamples& s,
                              const TrainLoopResult& res, const ValCalibration& cal) {
  nlohmann::json meta =
      trainedModelMetadata(kCovNetModelName, o, cfg.dt_s, cfg.obs_len, cfg.pred_len,
                           cfg.pos_scale_m, nlohmann::json(cfg), s.train.size, s.val.size, res);
  meta["variant"] = variant;
  meta["loss"] = {{"alpha", kCovNetAlpha}, {"kl_warmup_epochs", kCovNetKlWarmupEpochs}};
  meta["calibration"] = cal.temperatures;
  meta["val_nll"] = res.best_val;
  meta["val_ppei1"] = 100 * cal.ppei1;
  meta["val_ppei3"] = 100 * cal.ppei3;
  return meta;
}

}  // namespace

TrainReport trainCovarianceNet(const TrainOptions& o, const std::string& variant,
                               const std::string& base_name) {
  torch::set_num_threads(o.threads);
  torch::manual_seed(o.seed);
  CovNetConfig cfg;
  cfg.base = base_name;
  if (o.sigma_floor_m > 0.0) cfg.sigma_floor_m = o.sigma_floor_m;
  const auto train_w = trainingWindows(o.data_root, o.split, "train");
  const auto val_w = trainingWindows(o.data_root, o.split, "val");
  const CovNetSamples s = covnetTrainingSamples(o, base_name, train_w, val_w, "covnet");
  cfg.pos_scale_m = rmsObservedPosition(s.train);
  CovNet net(cfg);
  const Batch train = toBatch(s.train), val = toBatch(s.val);
  const auto val_err = val.fut - val.base;
  TrainLoopConfig lc = trainLoopConfigFor(o, variant);
  lc.epochs = o.epochs > 0 ? o.epochs : 16;
  lc.batch_size = 256;
  lc.lr = 1e-3;
  lc.weight_decay = 1e-5;
  lc.patience = 4;
  lc.lr_patience = 2;
  auto batch_loss = [&](const Batch& b, torch::Generator& gen, int epoch) {
    return covnetLoss(net, b, gen, epoch, /*augment=*/true);
  };
  int val_round = 0;
  auto validate = [&]() {
    return covnetValidation(net, val, val_err, o.seed, variant + " " + o.split, ++val_round);
  };
  const auto res = runTrainLoop(*net, train, batch_loss, validate, lc);
  const ValCalibration cal = calibrateOnVal(net, val, val_err, cfg.pred_len);
  const std::string path = covnetModelPath(o.models_dir, variant, o.split);
  saveModelFile(path, covnetMetadata(o, variant, cfg, s, res, cal), *net);
  TrainReport rep = trainReportFor(path, res, "val NLL per step (nats)");
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "%s %s (base %s): %zu train / %zu val samples, best epoch %d of %d, val NLL "
                "%.4f, val PPEI1 %.1f %%, PPEI3 %.1f %%, %.0f s%s",
                variant.c_str(), o.split.c_str(), base_name.c_str(), s.train.size, s.val.size,
                rep.best_epoch, rep.epochs_run, rep.best_val, 100 * cal.ppei1, 100 * cal.ppei3,
                rep.seconds, res.resumed ? " (this run, resumed)" : "");
  rep.summary = buf;
  return rep;
}

}  // namespace covnav::prediction::detail
