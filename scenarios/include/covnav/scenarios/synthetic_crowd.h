#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "covnav/core/obstacles.h"
#include "covnav/core/predicted_trajectory.h"
#include "covnav/core/scene.h"

namespace covnav::scenarios {

/// A seeded synthetic planning problem with predicted pedestrians (no predictor involved): the
/// scene of the planner's tests and `covnav bench planner`. The robot goes from (0, 0) to
/// (length, 0) in a map [-2, length + 2] x [-half_width, half_width]; every pedestrian walks at
/// constant velocity across the straight line to the goal (|v| uniform in [0.8, 1.4] m/s, heading
/// within 30 degrees of +-y), crossing it at an x uniform in [1.5, length - 1.5] m at a time
/// uniform in [0, 4] s after t0, so every pedestrian is in the robot's way. Density: pedestrians /
/// ((length - 3) * 2 * half_width) per square metre (0.1 m^-2 at 30 pedestrians with the
/// defaults). The predictions are constant velocity from t0 with a covariance that grows with
/// the look-ahead tau: sigma_along = s0 + g_along tau, sigma_across = s0 + g_across tau.
struct SyntheticCrowdOptions {
  int pedestrians = 10;
  std::uint64_t seed = 1;
  double length_m = 10.0;
  double half_width_m = 5.0;
  double t0_s = 0.0;
  double dt_s = 0.4;
  int horizon_steps = 12;
  double sigma0_m = 0.1;
  double sigma_growth_along_mps = 0.25;
  double sigma_growth_across_mps = 0.1;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// A pedestrian of the synthetic scene: its true constant-velocity motion.
struct SyntheticWalker {
  int id = -1;
  Eigen::Vector2d p0_m;   ///< position at t0
  Eigen::Vector2d v_mps;  ///< constant velocity
};

struct SyntheticCrowd {
  Eigen::Vector2d lo_m, hi_m;  ///< map bounds
  std::vector<core::Obstacle> obstacles;
  Eigen::Vector2d start_m, goal_m;
  std::vector<SyntheticWalker> walkers;
  std::vector<core::PredictedTrajectory> predictions;
};

/// Builds the scene; throws covnav::Error for invalid options.
SyntheticCrowd makeSyntheticCrowd(const SyntheticCrowdOptions& options);

/// How sampled pedestrian trajectories are correlated over time (for Monte Carlo checks of the
/// planner's risk).
enum class TemporalCorrelation {
  kIndependent,  ///< a fresh draw from each step's distribution, linear between steps
  kShared,       ///< one standard-normal draw per agent, x_k = mu_k + L_k z at every step
};

/// Draws one trajectory per agent from the predictions: positions at t0 (the first step's
/// mean extrapolated back, as the planner does) and at every step; mixtures pick one component
/// per agent by weight (the component of the first step, index-matched later).
std::vector<std::vector<Eigen::Vector2d>> sampleCrowd(
    const std::vector<core::PredictedTrajectory>& predictions, TemporalCorrelation correlation,
    std::mt19937_64& rng);

/// Whether a robot moving linearly between (t_robot[i], p_robot[i]) comes within radius_m of a
/// sampled pedestrian moving linearly between its grid points (t0 + k dt): the exact closest
/// approach of each pair of linear segments.
bool sampledCollision(const std::vector<double>& t_robot,
                      const std::vector<Eigen::Vector2d>& p_robot,
                      const core::PredictedTrajectory& grid,
                      const std::vector<Eigen::Vector2d>& sample, double radius_m);

}  // namespace covnav::scenarios

namespace covnav::scenarios {

/// With entry "outside": how far beyond the map edge a walker starts and ends, m.
inline constexpr double kOutsideEntryM = 3.0;

/// Configuration of simulateCrowd().
struct CrowdSimulationOptions {
  std::string pattern = "crossing";  ///< crossing | plaza
  int pedestrians = 20;              ///< pedestrians present at any time
  std::uint64_t seed = 1;
  double duration_s = 60.0;
  double dt_s = 0.4;  ///< sampling step of the tracks
  /// Where walkers come from and go to: "edge" (the sets made before session 18) they appear
  /// and vanish 0.6 m inside the map edge; "outside" they start kOutsideEntryM beyond the edge
  /// and walk in, and walk out as far before they are replaced, so a robot sees them coming as
  /// people come into a hall (an entry whose way into the map crosses an obstacle is drawn
  /// again: a wall along an edge needs a gap).
  std::string entry = "edge";
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// Simulates a synthetic crowd with the Social Force Model (prediction::rolloutSocialForce, its
/// default parameters) inside the map [lo, hi] with its obstacles, and returns the tracks sampled
/// every dt_s from t = 0. Always `pedestrians` walkers are present: one that reaches its goal is
/// replaced by a new one at an entry point.
/// - crossing: two perpendicular streams through the middle of the map, one along x (entering at
///   the left or right edge, |y - centre| < 20 % of the height), one along y (bottom or top edge,
///   |x - centre| < 20 % of the width);
/// - plaza: from a random point on the map's edge to a random point on another edge.
/// Entries and goals lie 0.6 m inside the edge, or kOutsideEntryM beyond it (entry "outside").
/// Desired speeds are uniform in [0.9, 1.5] m/s. Pedestrians react to each other and to the
/// static obstacles, not to a robot.
core::Scene simulateCrowd(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                          const std::vector<core::Obstacle>& obstacles,
                          const CrowdSimulationOptions& options);

}  // namespace covnav::scenarios
