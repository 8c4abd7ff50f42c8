// The post-hoc calibrated predictors (docs/calibration.md): Gaussian scale mixtures, split
// conformal sets and adaptive conformal inference around a base predictor.
#include "calibration/calibrated_predictors.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "covnav/core/error.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/hdr.h"
#include "covnav/prediction/predictor_registry.h"

namespace covnav::prediction::detail {

namespace {

const core::Gaussian2& singleGaussian(const core::GaussianMixture2& m, const std::string& who) {
  if (m.size() != 1) {
    throw Error(who + ": the base predictor must give one Gaussian per step, got " +
                std::to_string(m.size()) + " components");
  }
  return m.top();
}

void checkHorizon(const Observation& obs, const CalibrationModel& m, const std::string& who) {
  if (obs.agents.empty()) return;
  if (std::abs(obs.dt_s - m.dt_s) > 1e-9 || obs.horizon_steps != m.horizon_steps) {
    throw Error(who + ": calibrated for dt " + std::to_string(m.dt_s) + " s and " +
                std::to_string(m.horizon_steps) + " steps, asked for dt " +
                std::to_string(obs.dt_s) + " s and " + std::to_string(obs.horizon_steps));
  }
}

}  // namespace

int motionClassOf(const core::AgentTrack& track, double standing_speed_mps) {
  return track.size() >= 2 && observedNetSpeed(track) < standing_speed_mps ? 1 : 0;
}

// ---- gsm --------------------------------------------------------------------------------

GsmPredictor::GsmPredictor(std::string name, std::unique_ptr<Predictor> base,
                           CalibrationModel model)
    : name_(std::move(name)), base_(std::move(base)), model_(std::move(model)) {
  if (auto p = model_.validate(); !p.empty()) throw Error(name_ + ": " + p);
  laws_.resize(kMotionClasses);
  for (int c = 0; c < kMotionClasses; ++c) {
    for (int k = 0; k < model_.horizon_steps; ++k) {
      laws_[c].push_back({model_.scales, model_.weights[c][k]});
    }
  }
}

const ScaleMixtureLaw& GsmPredictor::law(int motion_class, int step) const {
  return laws_.at(motion_class).at(step);
}

std::vector<core::PredictedTrajectory> GsmPredictor::predict(const Observation& obs) const {
  return assemble(obs, laws_, {}, nullptr);
}

std::vector<core::PredictedTrajectory> GsmPredictor::predictScaled(
    const Observation& obs, const std::vector<std::vector<double>>& extra) const {
  return assemble(obs, laws_, extra, nullptr);
}

std::vector<core::PredictedTrajectory> GsmPredictor::predictWithLaws(
    const Observation& obs, const ClassStepLaws& laws, std::vector<BaseRecord>* record) const {
  return assemble(obs, laws, {}, record);
}

std::vector<core::PredictedTrajectory> GsmPredictor::assemble(
    const Observation& obs, const ClassStepLaws& laws,
    const std::vector<std::vector<double>>& extra, std::vector<BaseRecord>* record) const {
  checkHorizon(obs, model_, name_);
  auto preds = base_->predict(obs);
  if (record) record->assign(preds.size(), {});
  for (std::size_t i = 0; i < preds.size(); ++i) {
    const int c = motionClassOf(obs.agents[i], model_.standing_speed_mps);
    if (record) (*record)[i].motion_class = c;
    for (int k = 0; k < static_cast<int>(preds[i].steps.size()); ++k) {
      const auto& g = singleGaussian(preds[i].steps[k], name_);
      if (record) (*record)[i].steps.push_back(g);
      const double s = extra.empty() ? 1.0 : extra[c][k];
      preds[i].steps[k] = scaleMixtureOf(g, laws.at(c).at(k), model_.sigma_floor_m, s);
    }
  }
  return preds;
}

// ---- conf -------------------------------------------------------------------------------

ConformalPredictor::ConformalPredictor(std::string name, std::unique_ptr<Predictor> base,
                                       CalibrationModel model, double alpha)
    : name_(std::move(name)),
      base_(std::move(base)),
      model_(std::move(model)),
      alpha_(alpha > 0.0 ? alpha : model_.alpha) {
  if (auto p = model_.validate(); !p.empty()) throw Error(name_ + ": " + p);
  if (!(alpha_ > 0.0 && alpha_ < 1.0)) throw Error(name_ + ": alpha must lie in (0, 1)");
  for (int k = 0; k < model_.horizon_steps; ++k) {
    const auto& sc = model_.scores[k];
    const double q = conformalQuantile(sc, alpha_);
    if (!std::isfinite(q)) {
      throw Error(
          name_ + ": alpha " + std::to_string(alpha_) + " is below the smallest the " +
          std::to_string(sc.size()) + " calibration scores of step " + std::to_string(k + 1) +
          " support (1 / (n + 1) = " + std::to_string(smallestConformalAlpha(sc.size())) + ")");
    }
    radius_.push_back(q);
    scale_.push_back(q * q / (-2.0 * std::log(alpha_)));
  }
}

std::vector<core::PredictedTrajectory> ConformalPredictor::predict(const Observation& obs) const {
  checkHorizon(obs, model_, name_);
  auto preds = base_->predict(obs);
  for (auto& p : preds) {
    for (std::size_t k = 0; k < p.steps.size(); ++k) {
      const auto& g = singleGaussian(p.steps[k], name_);
      p.steps[k] = core::GaussianMixture2(
          core::Gaussian2(g.mean(), floorCovariance(scale_[k] * g.cov(), model_.sigma_floor_m)));
    }
  }
  return preds;
}

// ---- aci --------------------------------------------------------------------------------

namespace {
AciOptions aciOptionsOf(const CalibrationModel& m, double alpha) {
  AciOptions o;
  o.target_miscoverage = alpha;
  o.gamma = m.gamma;
  o.steps = m.horizon_steps;
  return o;
}
}  // namespace

AciPredictor::AciPredictor(std::string name, std::unique_ptr<GsmPredictor> gsm,
                           CalibrationModel model, double alpha)
    : name_(std::move(name)),
      gsm_(std::move(gsm)),
      model_(std::move(model)),
      alpha_(alpha > 0.0 ? alpha : model_.alpha),
      updater_(aciOptionsOf(model_, alpha_)) {
  if (gsm_->model().horizon_steps != model_.horizon_steps ||
      std::abs(gsm_->model().dt_s - model_.dt_s) > 1e-9) {
    throw Error(name_ + ": the gsm and aci files differ in horizon or dt");
  }
  q_target_.assign(kMotionClasses, {});
  for (int c = 0; c < kMotionClasses; ++c) {
    for (int k = 0; k < model_.horizon_steps; ++k) {
      q_target_[c].push_back(gsm_->law(c, k).quantileD2(1.0 - alpha_));
    }
  }
}

std::vector<core::PredictedTrajectory> AciPredictor::predict(const Observation& obs) const {
  std::vector<double> alphas;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int k = 0; k < model_.horizon_steps; ++k) alphas.push_back(updater_.alpha(k));
  }
  std::vector<std::vector<double>> extra(kMotionClasses,
                                         std::vector<double>(model_.horizon_steps, 1.0));
  for (int c = 0; c < kMotionClasses; ++c) {
    for (int k = 0; k < model_.horizon_steps; ++k) {
      const double a = alphas[k];
      double s;
      if (a <= 0.0) {
        s = model_.max_scale;
      } else if (a >= 1.0) {
        s = model_.min_scale;
      } else {
        s = gsm_->law(c, k).quantileD2(1.0 - a) / q_target_[c][k];
      }
      extra[c][k] = std::clamp(s, model_.min_scale, model_.max_scale);
    }
  }
  return gsm_->predictScaled(obs, extra);
}

void AciPredictor::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  updater_.reset();
}

void AciPredictor::reveal(const core::PredictedTrajectory& prediction,
                          const std::vector<Eigen::Vector2d>& truth) {
  const std::size_t n = std::min<std::size_t>(
      {truth.size(), prediction.steps.size(), static_cast<std::size_t>(model_.horizon_steps)});
  std::vector<bool> covered(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (!truth[k].allFinite()) throw Error(name_ + ": revealed a non-finite true position");
    covered[k] = hdrLevel(prediction.steps[k], truth[k]) < 1.0 - alpha_;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t k = 0; k < n; ++k) updater_.update(static_cast<int>(k), covered[k]);
}

double AciPredictor::alphaOf(int step) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return updater_.alpha(step);
}

// ---- ogsm -------------------------------------------------------------------------------

namespace {
OnlineScaleMixtureOptions onlineOptionsOf(const CalibrationModel& m) {
  OnlineScaleMixtureOptions o;
  o.prior_strength = m.prior_strength;
  o.forgetting = m.forgetting;
  o.uniform_share = m.uniform_share;
  o.window = m.window;
  o.em_iterations = m.em_iterations;
  o.floor_m = m.sigma_floor_m;
  return o;
}
long long microseconds(double t_s) { return std::llround(t_s * 1e6); }
}  // namespace

OgsmPredictor::OgsmPredictor(std::string name, std::unique_ptr<GsmPredictor> gsm,
                             CalibrationModel model, bool incremental)
    : name_(std::move(name)),
      gsm_(std::move(gsm)),
      model_(std::move(model)),
      incremental_(incremental) {
  if (auto p = model_.validate(); !p.empty()) throw Error(name_ + ": " + p);
  if (gsm_->model().horizon_steps != model_.horizon_steps ||
      std::abs(gsm_->model().dt_s - model_.dt_s) > 1e-9) {
    throw Error(name_ + ": the gsm and ogsm files differ in horizon or dt");
  }
  const auto o = onlineOptionsOf(model_);
  if (incremental_)
    inc_.assign(kMotionClasses, {});
  else
    mix_.assign(kMotionClasses, {});
  for (int c = 0; c < kMotionClasses; ++c) {
    for (int k = 0; k < model_.horizon_steps; ++k) {
      if (incremental_)
        inc_[c].emplace_back(gsm_->law(c, k), o);
      else
        mix_[c].emplace_back(gsm_->law(c, k), o);
    }
  }
}

std::vector<core::PredictedTrajectory> OgsmPredictor::predict(const Observation& obs) const {
  ClassStepLaws laws(kMotionClasses);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int c = 0; c < kMotionClasses; ++c) {
      if (incremental_) {
        for (const auto& m : inc_[c]) laws[c].push_back(m.law());
      } else {
        for (const auto& m : mix_[c]) laws[c].push_back(m.law());
      }
    }
  }
  std::vector<BaseRecord> record;
  auto preds = gsm_->predictWithLaws(obs, laws, &record);
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < preds.size(); ++i) {
    const Key key{preds[i].agent_id, microseconds(preds[i].t0_s)};
    const std::uint64_t seq = ++seq_;
    held_[key] = Held{seq, std::move(record[i])};
    order_.emplace_back(key, seq);
  }
  // Forget the oldest beyond the bound; drop order entries of predictions already revealed.
  const auto live = [&](const std::pair<Key, std::uint64_t>& e) {
    const auto it = held_.find(e.first);
    return it != held_.end() && it->second.seq == e.second;
  };
  while (!order_.empty() && (held_.size() > kMaxPending || !live(order_.front()))) {
    if (live(order_.front())) held_.erase(order_.front().first);
    order_.pop_front();
  }
  if (order_.size() > 2 * kMaxPending) {
    std::deque<std::pair<Key, std::uint64_t>> kept;
    for (const auto& e : order_) {
      if (live(e)) kept.push_back(e);
    }
    order_.swap(kept);
  }
  return preds;
}

void OgsmPredictor::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& cls : mix_) {
    for (auto& m : cls) m.reset();
  }
  for (auto& cls : inc_) {
    for (auto& m : cls) m.reset();
  }
  held_.clear();
  order_.clear();
  absorbed_ = unmatched_ = 0;
}

void OgsmPredictor::reveal(const core::PredictedTrajectory& prediction,
                           const std::vector<Eigen::Vector2d>& truth) {
  absorb(prediction, truth, true);
}

void OgsmPredictor::revealSoFar(const core::PredictedTrajectory& prediction,
                                const std::vector<Eigen::Vector2d>& truth) {
  absorb(prediction, truth, false);
}

void OgsmPredictor::absorb(const core::PredictedTrajectory& prediction,
                           const std::vector<Eigen::Vector2d>& truth, bool whole) {
  for (const auto& y : truth) {
    if (!y.allFinite()) throw Error(name_ + ": revealed a non-finite true position");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = held_.find({prediction.agent_id, microseconds(prediction.t0_s)});
  // The held prediction must be the revealed one (same mean at the first and last step).
  const auto same = [&](const BaseRecord& b) {
    if (b.steps.size() != prediction.steps.size() || b.steps.empty()) return false;
    for (std::size_t k : {std::size_t{0}, b.steps.size() - 1}) {
      if ((b.steps[k].mean() - prediction.steps[k].top().mean()).norm() > 1e-9) return false;
    }
    return true;
  };
  if (it == held_.end() || !same(it->second.base)) {
    ++unmatched_;
    return;
  }
  const BaseRecord& b = it->second.base;
  const std::size_t last = std::min(b.steps.size(), static_cast<std::size_t>(model_.horizon_steps));
  const std::size_t n = std::min(truth.size(), last);
  for (std::size_t k = it->second.revealed; k < n; ++k) {
    if (incremental_)
      inc_[b.motion_class][k].update(b.steps[k], truth[k]);
    else
      mix_[b.motion_class][k].update(b.steps[k], truth[k]);
    ++absorbed_;
  }
  it->second.revealed = std::max(it->second.revealed, n);
  if (whole) held_.erase(it);
}

std::vector<double> OgsmPredictor::weightsOf(int motion_class, int step) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (incremental_) return inc_.at(motion_class).at(step).weights();
  return mix_.at(motion_class).at(step).weights();
}

std::size_t OgsmPredictor::absorbed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return absorbed_;
}

std::size_t OgsmPredictor::unmatched() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return unmatched_;
}

std::size_t OgsmPredictor::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return held_.size();
}

// ---- factories --------------------------------------------------------------------------

std::unique_ptr<Predictor> makeCalibratedPredictor(const std::string& name,
                                                   std::unique_ptr<Predictor> base,
                                                   const CalibrationModel& model, double alpha) {
  if (model.method == "gsm") return std::make_unique<GsmPredictor>(name, std::move(base), model);
  if (model.method == "conf") {
    return std::make_unique<ConformalPredictor>(name, std::move(base), model, alpha);
  }
  throw Error(name + ": cannot build method '" + model.method + "' from one model");
}

namespace {

/// Another registered predictor under the name `recommended` (an online one stays online).
template <typename Base>
class Renamed final : public Base {
 public:
  Renamed(std::string name, std::unique_ptr<Base> inner)
      : name_(std::move(name)), inner_(std::move(inner)) {}
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predict(const Observation& o) const override {
    return inner_->predict(o);
  }
  void reset() {
    if constexpr (std::is_same_v<Base, OnlinePredictor>) inner_->reset();
  }
  void reveal(const core::PredictedTrajectory& p, const std::vector<Eigen::Vector2d>& truth) {
    if constexpr (std::is_same_v<Base, OnlinePredictor>) inner_->reveal(p, truth);
  }
  void revealSoFar(const core::PredictedTrajectory& p, const std::vector<Eigen::Vector2d>& truth) {
    if constexpr (std::is_same_v<Base, OnlinePredictor>) inner_->revealSoFar(p, truth);
  }

 private:
  std::string name_;
  std::unique_ptr<Base> inner_;
};

std::unique_ptr<Predictor> buildFromFiles(const std::string& name, const std::string& base,
                                          const std::string& method,
                                          const PredictorConfig& config) {
  auto& registry = PredictorRegistry::instance();
  const auto load = [&](const std::string& m) {
    return loadCalibrationModel(calibrationModelPath(config.models_dir, base, m, config.model_set),
                                m, base, config.model_set);
  };
  if (method == "aci" || method == "ogsm" || method == "igsm") {
    auto gsm_model = load("gsm");
    auto gsm = std::make_unique<GsmPredictor>(base + "_gsm", registry.create(base, config),
                                              std::move(gsm_model));
    if (method == "ogsm")
      return std::make_unique<OgsmPredictor>(name, std::move(gsm), load("ogsm"));
    // igsm: ogsm's model file (prior strength, forgetting, window), the incremental updater.
    if (method == "igsm")
      return std::make_unique<OgsmPredictor>(name, std::move(gsm), load("ogsm"), true);
    return std::make_unique<AciPredictor>(name, std::move(gsm), load("aci"), config.options.alpha);
  }
  return makeCalibratedPredictor(name, registry.create(base, config), load(method),
                                 config.options.alpha);
}

}  // namespace

void registerCalibratedPredictors(PredictorRegistry& registry) {
  struct Spec {
    const char* method;
    const char* what;
  };
  const Spec specs[] = {
      {"gsm",
       "Gaussian scale mixture per step and motion class, weights by maximum likelihood on the "
       "val calibration half"},
      {"conf",
       "split-conformal per-step set at level 1 - alpha (default 98.89 %), one window per "
       "pedestrian of the val calibration half"},
      {"aci",
       "adaptive conformal inference (Gibbs & Candes 2021) around <base>_gsm, online: adapts to "
       "revealed outcomes"},
      {"ogsm",
       "online scale mixture: <base>_gsm weights updated by online EM from revealed outcomes, "
       "the offline weights as a Dirichlet prior"},
      {"igsm",
       "incremental online scale mixture: <base>_ogsm's model updated by incremental EM on "
       "running sufficient statistics, O(J) per revealed outcome"},
  };
  registry.add({"recommended",
                std::string("the predictor recommended for the planner: ") + kRecommendedPredictor +
                    " (docs/calibration.md)",
                false,
                [](const PredictorConfig& config) -> std::unique_ptr<Predictor> {
                  auto inner = PredictorRegistry::instance().create(kRecommendedPredictor, config);
                  if (isOnline(*inner)) {
                    return std::make_unique<Renamed<OnlinePredictor>>(
                        "recommended", std::unique_ptr<OnlinePredictor>(
                                           static_cast<OnlinePredictor*>(inner.release())));
                  }
                  return std::make_unique<Renamed<Predictor>>("recommended", std::move(inner));
                },
                {},
                kRecommendedPredictor});
  for (const char* base : {"covnet", "cv"}) {
    for (const auto& s : specs) {
      const std::string name = std::string(base) + "_" + s.method;
      const std::string b = base, m = s.method;
      const std::string file = (m == "igsm" ? b + "_ogsm" : name) + "_<set>.json";
      registry.add({name,
                    std::string(s.what) + " (" + b + " base; models/" + file + ")",
                    false,
                    [name, b, m](const PredictorConfig& config) {
                      return buildFromFiles(name, b, m, config);
                    },
                    {file},
                    m == "aci" || m == "ogsm" || m == "igsm" ? b + "_gsm" : b});
    }
  }
}

}  // namespace covnav::prediction::detail
