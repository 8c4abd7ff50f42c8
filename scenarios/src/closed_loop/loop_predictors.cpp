#include "covnav/scenarios/closed_loop/loop_predictors.h"

#include <algorithm>
#include <cmath>

#include "covnav/core/error.h"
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

}  // namespace

std::string loopPredictorsProblem(const std::vector<std::string>& names) {
  const auto known = loopPredictorNames();
  for (const auto& p : names)
    if (std::find(known.begin(), known.end(), p) == known.end())
      return "unknown predictor '" + p.substr(0, 40) + "' (known: " + knownLoopPredictors() + ")";
  return "";
}

std::unique_ptr<prediction::Predictor> makeLoopPredictor(
    const std::string& name, const std::string& models_dir, const std::string& model_set,
    const prediction::PredictorOptions& options) {
  if (name == kNoPredictorName) return nullptr;
  auto& registry = prediction::PredictorRegistry::instance();
  if (name == FuturePredictor::kName && !registry.contains(name))
    return std::make_unique<FuturePredictor>();
  if (!registry.contains(name))
    throw Error("unknown predictor '" + name.substr(0, 40) +
                "' (known here: " + knownLoopPredictors() + ")");
  return prediction::makePredictor(name, models_dir, model_set, options);
}

bool isOracleLoopPredictor(const std::string& name) {
  if (name == FuturePredictor::kName) return true;
  auto& registry = prediction::PredictorRegistry::instance();
  return registry.contains(name) && registry.entry(name).oracle;
}

}  // namespace covnav::scenarios
