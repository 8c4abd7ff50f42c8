#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "covnav/prediction/social_force.h"

namespace covnav::prediction {

/// The noise of Covariance Forward-Propagation through the SFM.
struct FpNoise {
  /// Standard deviation of every observed position, isotropic and independent (m). It gives the
  /// initial covariance through the velocity estimate (the last displacement).
  double obs_noise_m = 0.05;
  /// Additive process noise Q: white-acceleration power spectral density along and across the
  /// agent's mean heading (m^2/s^3). Both 0 for the paper's plain FP.
  double accel_psd_long = 0.0;
  double accel_psd_lat = 0.0;
  /// Empty when valid, else what is wrong.
  std::string validate() const;
};

/// Mean and marginal position covariance of every agent over the horizon.
struct FpPrediction {
  std::vector<std::vector<Eigen::Vector2d>> mean_m;  ///< [agent][step]
  std::vector<std::vector<Eigen::Matrix2d>> cov_m2;  ///< [agent][step], symmetric PSD
};

/// The most agents of one interaction group that a forward propagation takes.
inline constexpr std::size_t kMaxForwardPropagationAgents = 500;

/// Covariance Forward-Propagation (the paper's "SFM + FP" baseline): the joint state x of all N
/// agents (position and velocity each, 4N) follows the SFM transition x_{t+1} = T(x_t) of one
/// prediction step, and
///   Sigma_{t+1} = G_t Sigma_t G_t^T + Q_t,  G_t = dT/dx at the mean x_t,
/// with G_t exact (Ceres Jets through every sub-step) and the cross-agent blocks kept: an agent's
/// uncertainty reaches its neighbours through the repulsion. Goals and desired speeds are
/// constants of T. Sigma_0 is block-diagonal: each agent's position and last-displacement
/// velocity from independent observation noise (a standing agent: position only). Q_t per agent
/// is the exact discretisation of white acceleration over dt in the heading frame of its mean
/// velocity at the start of the step (isotropic, the mean of the two PSDs, below the standing
/// speed). Cost per step: G is sparse (an agent's column reaches only the agents within the
/// interaction cutoff), so about N * neighbours Jet force evaluations plus two sparse-dense
/// products of size 4N. Agents that never interact (interactionGroups) are propagated as
/// separate groups, exactly; within a group the dense joint covariance makes memory grow with
/// its size squared and time up to its cube, so a group of more than
/// kMaxForwardPropagationAgents agents is refused with covnav::Error (docs/input_errors.md).
FpPrediction forwardPropagateSocialForce(const SocialForceParams& params, const SfmScene& scene,
                                         const std::vector<SfmObstacle>& obstacles, double dt_s,
                                         int steps, const FpNoise& noise);

namespace detail {

/// The Jacobian G (4N x 4N, agent-major blocks [p_x, p_y, v_x, v_y]) of one SFM step of dt_s at
/// `states`, and `states` advanced by that step. Exposed for the Jacobian test.
Eigen::MatrixXd socialForceStepJacobian(const SocialForceParams& params,
                                        const std::vector<SfmAgent>& agents,
                                        const std::vector<SfmObstacle>& obstacles, double dt_s,
                                        std::vector<SfmState<double>>* states);

/// The agents of `scene` in groups that never come within the SFM pair cutoff of an agent of
/// another group at any sub-step of the mean rollout (chains of neighbours join groups): the
/// step Jacobian has no entry between groups, so each group's joint covariance is propagated
/// alone, exactly. Groups in order of their first agent, agents in scene order. Costs N^2 pair
/// tests per sub-step.
std::vector<std::vector<std::size_t>> interactionGroups(const SocialForceParams& params,
                                                        const SfmScene& scene,
                                                        const std::vector<SfmObstacle>& obstacles,
                                                        double dt_s, int steps);

/// The initial 4x4 state covariance of agent i for an observation noise of 1 m.
Eigen::Matrix4d unitInitialCovariance(const SfmScene& scene, std::size_t i);

/// Sigma_pos is linear in (obs_noise^2, psd_long, psd_lat): the three position parts for unit
/// values, [agent][step], with the mean. The FP noise fit uses them.
struct FpBasis {
  std::vector<std::vector<Eigen::Vector2d>> mean_m;
  std::vector<std::vector<Eigen::Matrix2d>> obs, q_long, q_lat;
};
FpBasis forwardPropagationBasis(const SocialForceParams& params, const SfmScene& scene,
                                const std::vector<SfmObstacle>& obstacles, double dt_s, int steps);

}  // namespace detail

}  // namespace covnav::prediction
