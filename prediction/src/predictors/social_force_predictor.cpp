#include "covnav/prediction/social_force_predictor.h"

#include <Eigen/Eigenvalues>
#include <utility>

#include "covnav/core/error.h"
#include "covnav/prediction/social_force_fp.h"
#include "predictors/sfm_registration.h"

namespace covnav::prediction {

namespace {

/// Smallest eigenvalue kept in an output covariance (m^2): FP can shrink a direction to
/// round-off; such a direction is floored (1 mm standard deviation), never left singular.
constexpr double kMinVarianceM2 = 1e-6;

Eigen::Matrix2d flooredCovariance(const Eigen::Matrix2d& c) {
  const Eigen::Matrix2d sym = 0.5 * (c + c.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(sym);
  Eigen::Vector2d ev = es.eigenvalues();
  if (ev.minCoeff() >= kMinVarianceM2) return sym;
  ev = ev.cwiseMax(kMinVarianceM2);
  return es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

namespace detail {

SfmCore::SfmCore(SocialForceModel model, SfmCovariance covariance,
                 const std::vector<core::Obstacle>& obstacles)
    : model_(std::move(model)), covariance_(covariance), obstacles_(prepareObstacles(obstacles)) {
  if (const std::string p = model_.validate(); !p.empty()) {
    throw Error("social force predictor: invalid model: " + p);
  }
  if (covariance_ == SfmCovariance::kGrowth) {
    KinematicOptions o;
    o.mean = KinematicMean::kConstantVelocity;
    o.growth = model_.growth;
    growth_ = std::make_unique<KinematicPredictor>(o);
  }
}

std::vector<core::PredictedTrajectory> SfmCore::predict(
    const Observation& observation, const std::vector<Eigen::Vector2d>& goals) const {
  observation.validate();
  const SfmScene scene = makeSfmScene(model_.params, observation, goals);
  const int steps = observation.horizon_steps;
  const double dt = observation.dt_s;
  std::vector<std::vector<Eigen::Vector2d>> mean;
  std::vector<std::vector<Eigen::Matrix2d>> cov;
  std::vector<core::PredictedTrajectory> out;
  if (covariance_ == SfmCovariance::kGrowth) {
    // The kinematic predictor's covariance depends only on the observed track: keep it, move
    // the mean onto the SFM's.
    mean = rolloutSocialForce(model_.params, scene, obstacles_, dt, steps);
    out = growth_->predict(observation);
    for (std::size_t i = 0; i < out.size(); ++i) {
      for (int k = 0; k < steps; ++k) {
        const core::Gaussian2& g = out[i].steps[k].top();
        out[i].steps[k] = core::GaussianMixture2(core::Gaussian2(mean[i][k], g.cov()));
      }
    }
    return out;
  }
  const FpNoise& noise =
      covariance_ == SfmCovariance::kForwardPropagation ? model_.fp_noise : model_.fp_q_noise;
  const FpPrediction fp =
      forwardPropagateSocialForce(model_.params, scene, obstacles_, dt, steps, noise);
  out.reserve(observation.agents.size());
  for (std::size_t i = 0; i < observation.agents.size(); ++i) {
    core::PredictedTrajectory traj;
    traj.agent_id = observation.agents[i].id;
    traj.t0_s = observation.t0_s;
    traj.dt_s = dt;
    traj.steps.reserve(steps);
    for (int k = 0; k < steps; ++k) {
      traj.steps.emplace_back(core::Gaussian2(fp.mean_m[i][k], flooredCovariance(fp.cov_m2[i][k])));
    }
    out.push_back(std::move(traj));
  }
  return out;
}

}  // namespace detail

SocialForcePredictor::SocialForcePredictor(std::string name, SocialForceModel model,
                                           SfmCovariance covariance,
                                           std::unique_ptr<GoalPredictor> goals,
                                           const std::vector<core::Obstacle>& obstacles)
    : name_(std::move(name)),
      goals_(std::move(goals)),
      core_(std::move(model), covariance, obstacles) {
  if (!goals_) throw Error("SocialForcePredictor '" + name_ + "': no goal predictor given");
}

std::vector<core::PredictedTrajectory> SocialForcePredictor::predictToward(
    const Observation& observation, const std::vector<Eigen::Vector2d>& goals) const {
  if (goals.size() != observation.agents.size()) {
    throw Error("SocialForcePredictor '" + name_ + "': goal predictor '" + goals_->name() +
                "' returned " + std::to_string(goals.size()) + " goals for " +
                std::to_string(observation.agents.size()) + " agents");
  }
  return core_.predict(observation, goals);
}

std::vector<core::PredictedTrajectory> SocialForcePredictor::predict(
    const Observation& observation) const {
  return predictToward(observation, goals_->predictGoals(observation));
}

std::vector<std::vector<core::PredictedTrajectory>> SocialForcePredictor::predictMany(
    const std::vector<Observation>& scenes) const {
  const auto goals = goals_->predictGoalsMany(scenes);
  if (goals.size() != scenes.size()) {
    throw Error("SocialForcePredictor '" + name_ + "': goal predictor '" + goals_->name() +
                "' returned goals for " + std::to_string(goals.size()) + " of " +
                std::to_string(scenes.size()) + " scenes");
  }
  std::vector<std::vector<core::PredictedTrajectory>> out;
  out.reserve(scenes.size());
  for (std::size_t s = 0; s < scenes.size(); ++s) out.push_back(predictToward(scenes[s], goals[s]));
  return out;
}

std::vector<PredictorStage> SocialForcePredictor::stages() const {
  auto given = std::make_shared<std::vector<Eigen::Vector2d>>();
  PredictorStage goal{"goal",
                      "the " + goals_->name() + " goal predictor alone",
                      [this](const Observation& o) { return goals_->predictGoals(o).size(); },
                      {}};
  PredictorStage sfm{
      "sfm", "the Social Force Model toward the goals given",
      [this, given](const Observation& o) { return core_.predict(o, *given).size(); },
      [this, given](const Observation& o) { *given = goals_->predictGoals(o); }};
  return {std::move(goal), std::move(sfm)};
}

SocialForceOracle::SocialForceOracle(std::string name, SocialForceModel model,
                                     SfmCovariance covariance,
                                     const std::vector<core::Obstacle>& obstacles)
    : name_(std::move(name)), core_(std::move(model), covariance, obstacles) {}

std::vector<core::PredictedTrajectory> SocialForceOracle::predictWithFuture(
    const Observation& observation, const std::vector<core::AgentTrack>& future) const {
  return core_.predict(observation, trueEndpointGoals(observation, future));
}

std::unique_ptr<Predictor> makeSocialForcePredictor(const std::string& name,
                                                    const std::string& goals,
                                                    SfmCovariance covariance,
                                                    const PredictorConfig& config) {
  SocialForceModel model = loadSocialForceModel(
      socialForceModelPath(config.models_dir, goals, config.model_set), config.model_set, goals);
  if (goals == "gt") return std::make_unique<SocialForceOracle>(name, std::move(model), covariance);
  return std::make_unique<SocialForcePredictor>(name, std::move(model), covariance,
                                                createGoalPredictor(goals, config));
}

namespace detail {

void registerSocialForcePredictors(PredictorRegistry& registry) {
  auto add = [&registry](const char* name, const char* goals, SfmCovariance covariance,
                         const char* description) {
    std::vector<std::string> files = {"sfm_" + std::string(goals) + "_<set>.json"};
    if (std::string(goals) == "transformer") files.push_back("goal_<set>.pt");
    registry.add({name, description, std::string(goals) == "gt",
                  [name = std::string(name), goals = std::string(goals),
                   covariance](const PredictorConfig& config) {
                    return makeSocialForcePredictor(name, goals, covariance, config);
                  },
                  files});
  };
  add("sfm_gtgoal", "gt", SfmCovariance::kGrowth,
      "Social Force Model toward the true endpoint (oracle), Kalman-style growth covariance "
      "fitted on the SFM's errors (models/sfm_gt_<split>.json)");
  add("sfm_cvgoal", "cv", SfmCovariance::kGrowth,
      "Social Force Model toward the constant-velocity goal, Kalman-style growth covariance "
      "fitted on the SFM's errors (models/sfm_cv_<split>.json)");
  add("sfm_fp_gtgoal", "gt", SfmCovariance::kForwardPropagation,
      "SFM toward the true endpoint with covariance forward propagation Sigma' = G Sigma G^T "
      "from the observation noise (oracle; the paper's SFM + FP row)");
  add("sfm_fp_cvgoal", "cv", SfmCovariance::kForwardPropagation,
      "SFM toward the constant-velocity goal with covariance forward propagation from the "
      "observation noise");
  add("sfm_fp_q_cvgoal", "cv", SfmCovariance::kForwardPropagationQ,
      "SFM toward the constant-velocity goal with forward propagation plus process noise Q "
      "fitted by maximum likelihood on train");
  add("sfm_goal", "transformer", SfmCovariance::kGrowth,
      "Social Force Model toward the transformer goal predictor's goal, Kalman-style growth "
      "covariance fitted on the SFM's errors (models/sfm_transformer_<split>.json; the paper's "
      "mean)");
  add("sfm_fp", "transformer", SfmCovariance::kForwardPropagation,
      "SFM toward the transformer goal with covariance forward propagation from the observation "
      "noise (the paper's SFM + FP baseline)");
  add("sfm_fp_q", "transformer", SfmCovariance::kForwardPropagationQ,
      "SFM toward the transformer goal with forward propagation plus process noise Q fitted by "
      "maximum likelihood on train");
}

}  // namespace detail

}  // namespace covnav::prediction
