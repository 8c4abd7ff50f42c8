#include "covnav/prediction/goal_predictor.h"

#include "covnav/core/error.h"
#include "covnav/prediction/predictor_registry.h"
#include "networks/networks.h"

namespace covnav::prediction {

std::vector<std::vector<Eigen::Vector2d>> GoalPredictor::predictGoalsMany(
    const std::vector<Observation>& scenes) const {
  std::vector<std::vector<Eigen::Vector2d>> out;
  out.reserve(scenes.size());
  for (const Observation& scene : scenes) out.push_back(predictGoals(scene));
  return out;
}

std::vector<Eigen::Vector2d> ConstantVelocityGoal::predictGoals(
    const Observation& observation) const {
  std::vector<Eigen::Vector2d> goals;
  goals.reserve(observation.agents.size());
  const double t_goal = observation.t0_s + observation.horizon_steps * observation.dt_s;
  for (const auto& a : observation.agents) {
    const std::size_t n = a.size();
    if (n < 2) {
      goals.push_back(a.p_world.back());
      continue;
    }
    const Eigen::Vector2d v = (a.p_world[n - 1] - a.p_world[n - 2]) / (a.t_s[n - 1] - a.t_s[n - 2]);
    goals.push_back(a.p_world[n - 1] + v * (t_goal - a.t_s[n - 1]));
  }
  return goals;
}

std::unique_ptr<GoalPredictor> createGoalPredictor(const std::string& kind,
                                                   const PredictorConfig& config) {
  if (kind == "cv") return std::make_unique<ConstantVelocityGoal>();
  if (kind == "transformer") {
    return detail::loadTransformerGoal(detail::goalModelPath(config.models_dir, config.model_set),
                                       config.model_set, detail::networkBackendFor(config.options));
  }
  throw Error("unknown goal predictor kind '" + kind + "' (known: cv, transformer)");
}

std::vector<Eigen::Vector2d> trueEndpointGoals(const Observation& observation,
                                               const std::vector<core::AgentTrack>& future) {
  if (future.size() != observation.agents.size()) {
    throw Error("social force: the future holds " + std::to_string(future.size()) + " tracks for " +
                std::to_string(observation.agents.size()) + " agents");
  }
  std::vector<Eigen::Vector2d> goals = ConstantVelocityGoal().predictGoals(observation);
  const double t_goal = observation.t0_s + observation.horizon_steps * observation.dt_s;
  const double tol = 1e-6 * observation.dt_s;
  for (std::size_t i = 0; i < future.size(); ++i) {
    const auto& f = future[i];
    if (!f.empty() && std::abs(f.t_s.back() - t_goal) <= tol) goals[i] = f.p_world.back();
  }
  return goals;
}

}  // namespace covnav::prediction
