#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "covnav/core/gaussian_mixture.h"
#include "covnav/core/predicted_trajectory.h"
#include "covnav/planner/risk_model.h"

namespace covnav::planner {

/// Configuration of CrowdRisk. Metres, seconds.
struct CrowdRiskOptions {
  /// validate()'s bounds: a pedestrian disc of at most 2 m, at most 10 m/s (a cyclist is 5).
  static constexpr double kMaxPedestrianRadiusM = 2.0;
  static constexpr double kMaxPedestrianSpeedMps = 10.0;
  /// The model (RiskModel, made by the registry: makeRiskModel). parseModel() sets it.
  RiskModelKind kind = RiskModelKind::kChance;
  /// kRegistered only: the spec of a registered model that has no field here ("NAME:PARAMS").
  std::string model_spec;
  double margin_m = 0.3;  ///< kMargin only: clearance added around each predicted mean
  /// kSet only: the miscoverage alpha of each agent's set per grid instant, in (0, 1).
  double set_alpha = 0.0111;
  double robot_radius_m = 0.3;       ///< the robot disc
  double pedestrian_radius_m = 0.3;  ///< the pedestrian disc: R = robot + pedestrian radius
  /// The fastest a pedestrian is assumed to move, used to cover collisions between two checked
  /// instants (see intervalRisk). A faster agent (a cyclist at 5 m/s) breaks the continuous-time
  /// guarantee: raise it for such scenes.
  double max_pedestrian_speed_mps = 2.0;
  /// Below this the cheap half-plane upper bound is used as the answer instead of the exact
  /// integral: still an upper bound, so the total stays sound.
  double screen_probability = 1e-7;
  /// How one agent's risk adds up over time (kChance only; see CrowdRisk).
  TemporalModel temporal = TemporalModel::kAny;
  /// Parses "any" or "shared-draw" into temporal; throws covnav::Error.
  void parseTemporal(const std::string& spec);
  /// "any" or "shared-draw".
  std::string temporalName() const;
  /// Parses a spec of the risk-model registry (knownRiskModels()): "chance", "margin:M" (M in
  /// metres) or "set:A" (A the miscoverage per agent and grid instant, in (0, 1)) into kind,
  /// margin_m and set_alpha ("set:A" also sets temporal to kAny, the only combination over time it
  /// has), or another registered model's spec into kind = kRegistered and model_spec; throws
  /// covnav::Error.
  void parseModel(const std::string& spec);
  /// The model's spec: "chance", "margin:M", "set:A" or a registered model's (RiskModel::name()).
  std::string modelName() const;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The planner's defaults (PlannerOptions::risk): CrowdRiskOptions with the shared-draw chain
/// over time (TemporalModel::kSharedDraw, docs/planner.md). CrowdRiskOptions{} itself keeps kAny,
/// the bound that holds for any temporal correlation.
CrowdRiskOptions plannerRiskDefaults();

/// The planner's view of every predicted pedestrian: the risk a robot disc runs over a time
/// interval, an upper bound in continuous time. CrowdRisk holds the predictions; the risk model
/// options name (RiskModel, planner/src/risk_models/) does the model-specific math, asked once
/// per query. What follows describes the chance models; margin and set are in RiskModelKind.
///
/// Between two checked instants t1 < t2 a collision at some t in [t1, t2] means
/// |r(t) - x(t)| <= R for robot r and pedestrian x. With tm the midpoint, |r(t) - r(tm)| <=
/// robot_travel_m (the robot's largest distance from its midpoint position over the interval,
/// computed by the caller) and |x(t) - x(tm)| <= v_ped_max (t2 - t1) / 2, so the event implies
/// |r(tm) - x(tm)| <= R + robot_travel_m + v_ped_max (t2 - t1) / 2: the probability of that
/// inflated disc at tm bounds the interval's collision probability (for pedestrians no faster
/// than max_pedestrian_speed_mps). Agents are combined by Boole's bound (sum, clamped to 1); a
/// mixture's disc probability is the weighted sum of its components'.
///
/// Over time, one agent's interval events A_1, A_2, ... are combined in one of two ways
/// (CrowdRiskOptions::temporal):
/// - TemporalModel::kAny (CrowdRiskOptions' default; the planner's is kSharedDraw): the inflated
///   discs above and Boole over intervals, P(A_1) + P(A_2) + ...: sound whatever the joint law
///   of the agent's positions over time (for pedestrians no faster than
///   max_pedestrian_speed_mps), and loose by about the number of intervals the robot spends near
///   the agent: the marginals alone allow nothing better.
/// - TemporalModel::kSharedDraw (6x tighter, 4x slower; docs/planner.md): under the shared-draw
///   model, x(t) = mu(t) + L(t) e with L(t) the Cholesky factor of Sigma(t) and one standard normal
///   e per agent for the whole horizon (a walker who keeps a wrong speed or heading), the model of
///   scenarios::sampleCrowd(kShared). The interval event is then a capsule, exact up to small
///   slacks: with q(t) = r(t) - mu(t) the robot relative to the agent's mean, a collision in [t1,
///   t2] puts x(tm) within R + h + kappa (max |q| + R + h) / (1 - kappa) of the segment mu(tm) +
///   [q(t1), q(t2)], where h is the robot's slack from its even-speed chord plus the kink of the
///   mean at a grid time inside the interval and kappa = max ||(L(t) - L(tm)) L(tm)^-1|| over the
///   ends (the relative change of the covariance factor). No pedestrian speed bound is needed: the
///   mean motion is known. The union over intervals uses the chain bound P(A_1 or ... or A_n) <=
///   P(A_1) + sum_k P(A_k and not A_k-1), true for any law, with its terms computed under the model
///   by collision::sharedDrawDiscDifference (quadrature, its error estimate included). Mixtures:
///   each component is followed through time by its index (weights per step); when the component
///   count changes the term is P(A_k). The model holds for errors that persist over the horizon;
///   errors that decorrelate quickly make it optimistic, which the risk-bound benchmark measures
///   against independent steps and the closed loop measures on real crowds.
///
/// Predictions may start before the query time (an older prediction: times are absolute). The
/// usable window is [max t0, min last step time] over agents (horizonEnd()); queries outside it
/// are clamped to it. Immutable after construction: thread-safe.
class CrowdRisk final {
 public:
  /// Throws covnav::Error for invalid options, an agent with no step or a non-positive dt.
  CrowdRisk(const std::vector<core::PredictedTrajectory>& predictions,
            const CrowdRiskOptions& options);

  /// Upper bound on P(any collision in [t1_s, t2_s]) for a robot whose position at the interval's
  /// midpoint is p_mid and which stays within robot_travel_m of it during the interval: the
  /// TemporalModel::kAny interval bound, whatever options().temporal says.
  double intervalRisk(double t1_s, double t2_s, const Eigen::Vector2d& p_mid,
                      double robot_travel_m) const;
  /// What the interval adds to the bound on the union over the plan so far, the interval after
  /// `previous` (an invalid event for the first): under TemporalModel::kAny the bound above at
  /// (p_mid, travel), under kSharedDraw the chain term. Writes this interval's event to *event
  /// when not null (it may alias previous).
  double intervalRisk(const RobotInterval& interval, const RiskEvent& previous,
                      RiskEvent* event) const;
  /// RiskModelKind::kSet: the bound alpha x (agents) x (grid instants nearest some time in
  /// [t1_s, t2_s]) on the probability that some agent leaves its set at an instant the intervals
  /// inside [t1_s, t2_s] were checked at; a plan whose intervals all avoid the sets collides in
  /// that span with at most this probability (if the sets are calibrated). 0 for other models.
  double setBound(double t1_s, double t2_s) const;
  /// The disc probability (Boole over agents) at one instant, radius R: no interval inflation.
  /// With the exact method this is a lower bound on the collision probability over any interval
  /// containing t (the per-instant "estimate" of the closed loop).
  double instantRisk(double t_s, const Eigen::Vector2d& p_world) const;
  /// The predicted distribution of agent i at time t (clamped to its window), the same
  /// interpolation as collision::interpolatePrediction.
  core::GaussianMixture2 distributionAt(std::size_t agent, double t_s) const;
  /// The mean of agent i's predicted distribution at time t (distributionAt's mean, without
  /// building the mixture).
  Eigen::Vector2d meanAt(std::size_t agent, double t_s) const;
  /// Number of agents.
  std::size_t size() const { return crowd_.agents.size(); }
  /// Agent id of agent i.
  int agentId(std::size_t i) const { return crowd_.agents[i].id; }
  /// The last time every agent's prediction covers (+infinity without agents).
  double horizonEnd() const { return horizon_end_s_; }
  /// The first time every agent's prediction covers (-infinity without agents).
  double horizonStart() const { return horizon_start_s_; }
  const CrowdRiskOptions& options() const { return options_; }
  /// The model options() name, which answers every query above but the predictions' own.
  const RiskModel& model() const { return *model_; }

 private:
  CrowdRiskOptions options_;
  CrowdPredictions crowd_;                  // the agents' predictions and this instance's id
  std::unique_ptr<const RiskModel> model_;  // options_' model: the model-specific math
  double horizon_start_s_, horizon_end_s_;
};

}  // namespace covnav::planner
