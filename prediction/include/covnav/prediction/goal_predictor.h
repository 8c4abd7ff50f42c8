#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/prediction/observation.h"

namespace covnav::prediction {

struct PredictorConfig;

/// Predicts each observed agent's goal: its world position at t0 + horizon_steps * dt (4.8 s in
/// the standard protocol). The Social Force Model walks toward it.
class GoalPredictor {
 public:
  GoalPredictor() = default;
  virtual ~GoalPredictor() = default;
  GoalPredictor(const GoalPredictor&) = delete;
  GoalPredictor& operator=(const GoalPredictor&) = delete;

  virtual std::string name() const = 0;
  /// One goal per agent of the observation, same order, world frame (m). Reads nothing after t0.
  virtual std::vector<Eigen::Vector2d> predictGoals(const Observation& observation) const = 0;
  /// predictGoals() of many scenes: result[s] is bit for bit predictGoals(scenes[s]). The default
  /// goes scene by scene; the transformer runs all scenes' agents in one batched pass.
  virtual std::vector<std::vector<Eigen::Vector2d>> predictGoalsMany(
      const std::vector<Observation>& scenes) const;
};

/// The constant-velocity goal: the last observed displacement extrapolated to the horizon (an
/// agent seen once stays where it is).
class ConstantVelocityGoal final : public GoalPredictor {
 public:
  std::string name() const override { return "cv_goal"; }
  std::vector<Eigen::Vector2d> predictGoals(const Observation& observation) const override;
};

/// Creates a goal predictor by kind: "cv" (ConstantVelocityGoal) or "transformer" (the trained
/// goal network of config.model_set, loaded from config.models_dir, which must be resolved).
/// Throws covnav::Error naming the file when a model is missing or invalid.
std::unique_ptr<GoalPredictor> createGoalPredictor(const std::string& kind,
                                                   const PredictorConfig& config);

/// Each agent's true position at the horizon t0 + horizon_steps * dt where its future reaches
/// it, else its constant-velocity goal (ConstantVelocityGoal). Oracle goals: they read the future.
std::vector<Eigen::Vector2d> trueEndpointGoals(const Observation& observation,
                                               const std::vector<core::AgentTrack>& future);

}  // namespace covnav::prediction
