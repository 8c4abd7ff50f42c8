#pragma once

#include <memory>
#include <string>
#include <vector>

#include "covnav/core/obstacles.h"
#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/kinematic_predictor.h"
#include "covnav/prediction/predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/social_force.h"
#include "covnav/prediction/social_force_model.h"

namespace covnav::prediction {

/// Which covariance an SFM predictor puts around its mean.
enum class SfmCovariance {
  kGrowth,               ///< Kalman-style growth (SocialForceModel::growth, fitted on the mean)
  kForwardPropagation,   ///< the paper's FP: Sigma_{t+1} = G Sigma_t G^T from observation noise
  kForwardPropagationQ,  ///< FP plus the process noise Q fitted by maximum likelihood
};

namespace detail {
/// What both SFM predictors share: the fitted model, the covariance kind, the prepared
/// obstacles and, for kGrowth, the kinematic predictor that gives the growth covariance.
class SfmCore final {
 public:
  SfmCore(SocialForceModel model, SfmCovariance covariance,
          const std::vector<core::Obstacle>& obstacles);
  std::vector<core::PredictedTrajectory> predict(const Observation& observation,
                                                 const std::vector<Eigen::Vector2d>& goals) const;
  const SocialForceModel& model() const { return model_; }

 private:
  SocialForceModel model_;
  SfmCovariance covariance_;
  std::vector<SfmObstacle> obstacles_;
  std::unique_ptr<KinematicPredictor> growth_;
};
}  // namespace detail

/// The Social Force Model (Helbing & Molnar 1995) rolled out jointly for every observed agent
/// toward the goals of a GoalPredictor: the mean of the paper's hybrid predictor (Postnikov et
/// al., CovarianceNet), with a Gaussian per step from the chosen covariance. Immutable after
/// construction; predict() is thread-safe when the goal predictor's is.
class SocialForcePredictor final : public Predictor {
 public:
  /// Throws covnav::Error on a null goal predictor, an invalid model or invalid obstacles.
  SocialForcePredictor(std::string name, SocialForceModel model, SfmCovariance covariance,
                       std::unique_ptr<GoalPredictor> goals,
                       const std::vector<core::Obstacle>& obstacles = {});
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predict(const Observation& observation) const override;
  /// The goals of all scenes in one predictGoalsMany() call, then the SFM scene by scene.
  std::vector<std::vector<core::PredictedTrajectory>> predictMany(
      const std::vector<Observation>& scenes) const override;
  /// "goal": the goal predictor alone; "sfm": the Social Force Model toward the goals given
  /// (computed in prepare).
  std::vector<PredictorStage> stages() const override;
  const SocialForceModel& model() const { return core_.model(); }

 private:
  std::string name_;
  /// core_.predict() after checking one goal per agent.
  std::vector<core::PredictedTrajectory> predictToward(
      const Observation& observation, const std::vector<Eigen::Vector2d>& goals) const;

  std::unique_ptr<GoalPredictor> goals_;
  detail::SfmCore core_;
};

/// The same toward each agent's true position at the horizon (trueEndpointGoals; agents
/// without a full future walk toward their constant-velocity goal): an oracle, the paper's
/// starred row.
class SocialForceOracle final : public OraclePredictor {
 public:
  SocialForceOracle(std::string name, SocialForceModel model, SfmCovariance covariance,
                    const std::vector<core::Obstacle>& obstacles = {});
  std::string name() const override { return name_; }
  std::vector<core::PredictedTrajectory> predictWithFuture(
      const Observation& observation, const std::vector<core::AgentTrack>& future) const override;
  const SocialForceModel& model() const { return core_.model(); }

 private:
  std::string name_;
  detail::SfmCore core_;
};

/// Creates an SFM predictor for a registry entry from
/// <config.models_dir>/sfm_<goals>_<config.model_set>.json: goals "gt" gives a SocialForceOracle,
/// any other kind a SocialForcePredictor toward createGoalPredictor(goals, config). Throws
/// covnav::Error naming the file when it is missing or invalid.
std::unique_ptr<Predictor> makeSocialForcePredictor(const std::string& name,
                                                    const std::string& goals,
                                                    SfmCovariance covariance,
                                                    const PredictorConfig& config);

}  // namespace covnav::prediction
