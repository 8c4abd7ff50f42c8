#include "covnav/scenarios/closed_loop/loop_predictors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "covnav/core/error.h"
#include "covnav/core/number_text.h"
#include "covnav/navigation/closest_approach.h"
#include "covnav/prediction/predictor_registry.h"

namespace covnav::scenarios {

using navigation::positionAt;

FuturePredictor::FuturePredictor(double sigma_m) : sigma_m_(sigma_m) {
  if (!(sigma_m > 0.0 && sigma_m <= 1.0))
    throw Error("oracle predictor: sigma must be in (0, 1] m");
}

std::vector<core::PredictedTrajectory> FuturePredictor::predictWithFuture(
    const prediction::Observation& obs, const std::vector<core::AgentTrack>& future) const {
  obs.validate();
  if (future.size() != obs.agents.size())
    throw Error("oracle predictor: " + std::to_string(future.size()) + " future tracks for " +
                std::to_string(obs.agents.size()) + " agents");
  const Eigen::Matrix2d cov = sigma_m_ * sigma_m_ * Eigen::Matrix2d::Identity();
  std::vector<core::PredictedTrajectory> out;
  out.reserve(obs.agents.size());
  for (std::size_t i = 0; i < obs.agents.size(); ++i) {
    // The whole known track: the observed samples, then the future ones.
    std::vector<double> t = obs.agents[i].t_s;
    std::vector<Eigen::Vector2d> p = obs.agents[i].p_world;
    for (std::size_t j = 0; j < future[i].size(); ++j) {
      if (future[i].t_s[j] <= t.back() + 1e-9) continue;
      t.push_back(future[i].t_s[j]);
      p.push_back(future[i].p_world[j]);
    }
    Eigen::Vector2d v_end = Eigen::Vector2d::Zero();
    if (t.size() >= 2) v_end = (p.back() - p[p.size() - 2]) / (t.back() - t[t.size() - 2]);
    core::PredictedTrajectory pr;
    pr.agent_id = obs.agents[i].id;
    pr.t0_s = obs.t0_s;
    pr.dt_s = obs.dt_s;
    for (int k = 0; k < obs.horizon_steps; ++k) {
      const double tk = pr.timeOf(static_cast<std::size_t>(k));
      const Eigen::Vector2d mean = tk <= t.back()
                                       ? positionAt(t, p, tk)
                                       : Eigen::Vector2d(p.back() + (tk - t.back()) * v_end);
      pr.steps.emplace_back(core::Gaussian2(mean, cov));
    }
    out.push_back(std::move(pr));
  }
  return out;
}

TrueMeanPredictor::TrueMeanPredictor(std::unique_ptr<prediction::Predictor> base,
                                     double spread_scale)
    : base_(std::move(base)), spread_scale_(spread_scale) {
  if (base_ == nullptr) throw Error("truemean predictor: no base predictor");
  if (!(spread_scale > 0.0 && spread_scale <= kMaxSpreadScale))
    throw Error("truemean predictor: the spread scale must be in (0, " +
                core::formatBound(kMaxSpreadScale) + "]");
}

std::string TrueMeanPredictor::name() const {
  if (spread_scale_ == 1.0) return kTrueMeanPrefix + base_->name();
  std::ostringstream os;
  os << "truemean" << spread_scale_ << "_" << base_->name();
  return os.str();
}

std::vector<core::PredictedTrajectory> TrueMeanPredictor::predictWithFuture(
    const prediction::Observation& obs, const std::vector<core::AgentTrack>& future) const {
  std::vector<core::PredictedTrajectory> out = base_->predict(obs);
  const std::vector<core::PredictedTrajectory> truth = truth_.predictWithFuture(obs, future);
  if (out.size() != truth.size())
    throw Error("truemean predictor: the base predicted " + std::to_string(out.size()) +
                " agents of " + std::to_string(truth.size()));
  for (std::size_t i = 0; i < out.size(); ++i) {
    auto& steps = out[i].steps;
    for (std::size_t k = 0; k < steps.size() && k < truth[i].steps.size(); ++k) {
      const Eigen::Vector2d shift = truth[i].steps[k].mean() - steps[k].mean();
      std::vector<core::GaussianMixture2::Component> moved;
      moved.reserve(steps[k].size());
      const double s2 = spread_scale_ * spread_scale_;
      for (const auto& c : steps[k].components())
        moved.push_back(
            {c.weight, core::Gaussian2(c.gaussian.mean() + shift, s2 * c.gaussian.cov())});
      steps[k] = core::GaussianMixture2(std::move(moved));
    }
  }
  return out;
}

SharpPredictor::SharpPredictor(std::unique_ptr<prediction::Predictor> base, double sigma_m)
    : base_(std::move(base)), sigma_m_(sigma_m) {
  if (base_ == nullptr) throw Error("sharp predictor: no base predictor");
  if (!(sigma_m > 0.0 && sigma_m <= 1.0)) throw Error("sharp predictor: sigma must be in (0, 1] m");
}

std::vector<core::PredictedTrajectory> SharpPredictor::predict(
    const prediction::Observation& obs) const {
  std::vector<core::PredictedTrajectory> out = base_->predict(obs);
  const Eigen::Matrix2d cov = sigma_m_ * sigma_m_ * Eigen::Matrix2d::Identity();
  for (auto& p : out)
    for (auto& step : p.steps) step = core::GaussianMixture2(core::Gaussian2(step.mean(), cov));
  return out;
}

std::vector<std::string> loopPredictorNames() {
  std::vector<std::string> names = prediction::PredictorRegistry::instance().names();
  for (const char* extra : {FuturePredictor::kName, kNoPredictorName})
    if (std::find(names.begin(), names.end(), extra) == names.end()) names.push_back(extra);
  return names;
}

namespace {

/// loopPredictorNames() as "a, b, c".
std::string knownLoopPredictors() {
  std::string known;
  for (const auto& n : loopPredictorNames()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

/// A diagnostic transform's name taken apart: `truemean_<base>`, `truemean<S>_<base>` (the
/// spread scaled by S) or `sharp_<base>`; an empty base when the name is none of them, and a
/// problem when it is one but cannot be built (a bad S, an unknown or oracle base).
struct TransformName {
  bool truemean = false;
  double spread_scale = 1.0;
  std::string base;
  std::string problem;
};

/// The name's parts, its base not checked.
TransformName parseTransformName(const std::string& name) {
  TransformName t;
  const std::string sharp = kSharpPrefix;
  if (name.size() > sharp.size() && name.compare(0, sharp.size(), sharp) == 0) {
    t.base = name.substr(sharp.size());
    return t;
  }
  const std::string truemean = kTrueMeanPrefix;  // "truemean_"
  const std::string stem = truemean.substr(0, truemean.size() - 1);
  if (name.compare(0, stem.size(), stem) != 0) return t;
  const std::size_t cut = name.find('_', stem.size());
  if (cut == std::string::npos || cut + 1 >= name.size()) return t;
  t.truemean = true;
  t.base = name.substr(cut + 1);
  if (cut > stem.size()) {
    double scale = 0.0;
    if (!core::parseFiniteNumber(name.substr(stem.size(), cut - stem.size()), &scale).empty() ||
        !(scale > 0.0 && scale <= kMaxSpreadScale))
      t.problem = "'" + name.substr(0, 60) + "': the spread scale S of truemean<S>_<base> must be" +
                  " a number in (0, " + core::formatBound(kMaxSpreadScale) + "]";
    t.spread_scale = scale;
  }
  return t;
}

/// parseTransformName, with the base checked: registered, and no oracle.
TransformName checkedTransformName(const std::string& name) {
  TransformName t = parseTransformName(name);
  if (t.base.empty() || !t.problem.empty()) return t;
  auto& registry = prediction::PredictorRegistry::instance();
  if (!registry.contains(t.base))
    t.problem = "unknown base predictor '" + t.base.substr(0, 40) + "' in '" + name.substr(0, 60) +
                "' (known: " + knownLoopPredictors() + ")";
  else if (registry.entry(t.base).oracle)
    t.problem = "'" + name.substr(0, 60) + "': the base must not see the future";
  return t;
}

/// Whether `name` is a `truemean[S]_<base>` transform.
bool isTrueMean(const std::string& name) {
  const TransformName t = parseTransformName(name);
  return t.truemean && t.problem.empty();
}

}  // namespace

std::string loopPredictorsProblem(const std::vector<std::string>& names) {
  const auto known = loopPredictorNames();
  for (const auto& p : names) {
    if (std::find(known.begin(), known.end(), p) != known.end()) continue;
    if (const TransformName t = checkedTransformName(p); !t.base.empty()) {
      if (!t.problem.empty()) return t.problem;
      continue;
    }
    return "unknown predictor '" + p.substr(0, 40) + "' (known: " + knownLoopPredictors() + ")";
  }
  return "";
}

std::unique_ptr<prediction::Predictor> makeLoopPredictor(
    const std::string& name, const std::string& models_dir, const std::string& model_set,
    const prediction::PredictorOptions& options) {
  if (name == kNoPredictorName) return nullptr;
  auto& registry = prediction::PredictorRegistry::instance();
  if (const TransformName t = checkedTransformName(name);
      !t.base.empty() && !registry.contains(name)) {
    if (!t.problem.empty()) throw Error(t.problem);
    auto inner = prediction::makePredictor(t.base, models_dir, model_set, options);
    if (dynamic_cast<const prediction::OnlinePredictor*>(inner.get()) != nullptr)
      throw Error("'" + name.substr(0, 60) +
                  "': the base must not learn online (the transform would hide its reveals)");
    if (t.truemean) return std::make_unique<TrueMeanPredictor>(std::move(inner), t.spread_scale);
    return std::make_unique<SharpPredictor>(std::move(inner));
  }
  if (name == FuturePredictor::kName && !registry.contains(name))
    return std::make_unique<FuturePredictor>();
  if (!registry.contains(name))
    throw Error("unknown predictor '" + name.substr(0, 40) +
                "' (known here: " + knownLoopPredictors() + ")");
  return prediction::makePredictor(name, models_dir, model_set, options);
}

bool readsTheReplayedFuture(const std::string& name) {
  return name == FuturePredictor::kName || isTrueMean(name);
}

bool isOracleLoopPredictor(const std::string& name) {
  if (readsTheReplayedFuture(name)) return true;
  auto& registry = prediction::PredictorRegistry::instance();
  return registry.contains(name) && registry.entry(name).oracle;
}

}  // namespace covnav::scenarios
