#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "covnav/collision/collision_risk.h"
#include "covnav/core/gaussian_mixture.h"
#include "covnav/core/predicted_trajectory.h"

namespace covnav::collision {

/// The predicted distribution of an agent at any time of its prediction, seconds:
/// - between two grid steps k and k+1 (every 0.4 s): linear interpolation with a = (t - t_k) / dt
///   of the weights, means and covariances of corresponding components (component i with
///   component i; a convex combination of SPD matrices is SPD). When the two steps have different
///   component counts, the nearer step is used.
/// - between t0 and the first step: the first step's components with their means extrapolated
///   back along the line through steps 0 and 1 (the covariance of step 0, an overestimate of the
///   uncertainty before it, is kept).
/// Throws covnav::Error when t is outside [t0, t_last] (1e-9 s tolerance) or the prediction has no
/// step. Documented in docs/collision.md ("Time interpolation").
core::GaussianMixture2 interpolatePrediction(const core::PredictedTrajectory& prediction,
                                             double t_s);

/// A robot position at a time; a plan is piecewise linear between its samples.
struct TimedPosition {
  double t_s = 0.0;                                   ///< time, seconds
  Eigen::Vector2d p_world = Eigen::Vector2d::Zero();  ///< robot disc centre, metres
};

/// Configuration of evaluatePlanRisk().
struct PlanRiskOptions {
  double robot_radius_m = 0.3;       ///< robot disc radius
  double pedestrian_radius_m = 0.3;  ///< added to the robot radius: R of the disc probability
  /// The plan is checked at t_start, t_start + time_resolution_s, ..., and t_end.
  double time_resolution_s = 0.1;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// Risk of a plan against predicted agents.
struct PlanRisk {
  std::vector<double> t_s;            ///< the checked instants
  std::vector<double> risk_per_step;  ///< Boole bound over agents at each instant, <= 1
  /// Boole bound over the checked instants (sum of risk_per_step, clamped to 1): an upper bound
  /// on the probability of a collision at any checked instant when `risk` is exact or a bound.
  double risk_joint = 0.0;
  std::size_t worst_step = 0;  ///< index of the largest risk_per_step
};

/// Evaluates a plan (at least one sample, strictly increasing times, inside every agent's
/// prediction window) against the predicted agents with the given risk model. Throws
/// covnav::Error for invalid options or plans.
PlanRisk evaluatePlanRisk(const CollisionRisk& risk, const std::vector<TimedPosition>& plan,
                          const std::vector<core::PredictedTrajectory>& agents,
                          const PlanRiskOptions& options = {});

}  // namespace covnav::collision
