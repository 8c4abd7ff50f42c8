#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "covnav/core/gaussian_mixture.h"
#include "covnav/core/predicted_trajectory.h"

namespace covnav::planner {

/// How the planner turns predictions into risk.
enum class RiskModelKind {
  kChance,  ///< probabilistic: the exact Gaussian disc probability (chance constraints)
  kMargin,  ///< deterministic: each predicted mean inflated by a fixed margin, covariance ignored
};

/// Configuration of CrowdRisk. Metres, seconds.
struct CrowdRiskOptions {
  RiskModelKind kind = RiskModelKind::kChance;
  double margin_m = 0.3;             ///< kMargin only: clearance added around each predicted mean
  double robot_radius_m = 0.3;       ///< the robot disc
  double pedestrian_radius_m = 0.3;  ///< the pedestrian disc: R = robot + pedestrian radius
  /// The fastest a pedestrian is assumed to move, used to cover collisions between two checked
  /// instants (see intervalRisk). A faster agent (a cyclist at 5 m/s) breaks the continuous-time
  /// guarantee: raise it for such scenes.
  double max_pedestrian_speed_mps = 2.0;
  /// Below this the cheap half-plane upper bound is used as the answer instead of the exact
  /// integral: still an upper bound, so the total stays sound.
  double screen_probability = 1e-7;
  /// Parses "chance" or "margin:M" (M in metres) into kind and margin_m; throws covnav::Error.
  void parseModel(const std::string& spec);
  /// "chance" or "margin:M".
  std::string modelName() const;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The planner's view of every predicted pedestrian: the risk a robot disc runs over a time
/// interval, an upper bound in continuous time.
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
/// Predictions may start before the query time (an older prediction: times are absolute). The
/// usable window is [max t0, min last step time] over agents (horizonEnd()); queries outside it
/// are clamped to it. Immutable after construction: thread-safe.
class CrowdRisk final {
 public:
  /// Throws covnav::Error for invalid options, an agent with no step or a non-positive dt.
  CrowdRisk(const std::vector<core::PredictedTrajectory>& predictions,
            const CrowdRiskOptions& options);

  /// Upper bound on P(any collision in [t1_s, t2_s]) for a robot whose position at the interval's
  /// midpoint is p_mid and which stays within robot_travel_m of it during the interval.
  double intervalRisk(double t1_s, double t2_s, const Eigen::Vector2d& p_mid,
                      double robot_travel_m) const;
  /// The disc probability (Boole over agents) at one instant, radius R: no interval inflation.
  /// With the exact method this is a lower bound on the collision probability over any interval
  /// containing t (the per-instant "estimate" of the closed loop).
  double instantRisk(double t_s, const Eigen::Vector2d& p_world) const;
  /// The predicted distribution of agent i at time t (clamped to its window), the same
  /// interpolation as collision::interpolatePrediction.
  core::GaussianMixture2 distributionAt(std::size_t agent, double t_s) const;
  /// Number of agents.
  std::size_t size() const { return agents_.size(); }
  /// Agent id of agent i.
  int agentId(std::size_t i) const { return agents_[i].id; }
  /// The last time every agent's prediction covers (+infinity without agents).
  double horizonEnd() const { return horizon_end_s_; }
  /// The first time every agent's prediction covers (-infinity without agents).
  double horizonStart() const { return horizon_start_s_; }
  const CrowdRiskOptions& options() const { return options_; }

 private:
  struct Component {
    double w, mx, my, sxx, sxy, syy;
  };
  struct Agent {
    int id = -1;
    double t0 = 0.0, dt = 0.4;
    std::vector<std::vector<Component>> steps;
  };
  // Interpolated components of agent a at time t into out (cleared).
  void componentsAt(const Agent& a, double t, std::vector<Component>* out) const;
  double discRisk(const std::vector<Component>& comps, const Eigen::Vector2d& p,
                  double radius) const;

  CrowdRiskOptions options_;
  std::vector<Agent> agents_;
  double horizon_start_s_, horizon_end_s_;
};

}  // namespace covnav::planner
