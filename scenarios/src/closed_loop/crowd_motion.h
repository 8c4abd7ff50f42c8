#pragma once
// How the pedestrians of a closed-loop episode move (private to covnav::scenarios).

#include <Eigen/Core>
#include <memory>
#include <random>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/core/obstacles.h"
#include "covnav/core/predicted_trajectory.h"
#include "covnav/core/scene.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/scenarios/closed_loop/runner.h"

namespace covnav::scenarios::detail {

/// One pedestrian's motion over a control step: linear between the knots.
struct PedestrianPath {
  int id = -1;
  std::vector<double> t_s;
  std::vector<Eigen::Vector2d> p_m;
};

/// The robot's motion over a control step, for pedestrians that react to it.
struct RobotMotion {
  std::vector<double> t_s;
  std::vector<Eigen::Vector2d> p_m;
  Eigen::Vector2d v_start_mps = Eigen::Vector2d::Zero();
};

/// The crowd of one episode. advance() is called for consecutive control steps from the
/// episode's start time on.
class CrowdMotion {
 public:
  CrowdMotion() = default;
  virtual ~CrowdMotion() = default;
  CrowdMotion(const CrowdMotion&) = delete;
  CrowdMotion& operator=(const CrowdMotion&) = delete;

  /// Each agent's samples at or before t, from t - keep_s on (what a tracker holds), for the
  /// agents with a sample in [t - keep_s, t].
  virtual std::vector<core::AgentTrack> tracks(double t_s, double keep_s) const = 0;
  /// A cycle starts at t with these predictions (sampled motion draws from them).
  virtual void beginCycle(double /*t_s*/, const std::vector<core::PredictedTrajectory>& /*p*/,
                          const planner::CrowdRiskOptions& /*risk*/, std::mt19937_64& /*rng*/) {}
  /// Moves the crowd over [t0, t1] and returns every present pedestrian's path over it.
  virtual std::vector<PedestrianPath> advance(double t0_s, double t1_s,
                                              const RobotMotion& robot) = 0;
  /// The recorded samples of agent `id` after t (only replayed crowds know their future).
  virtual core::AgentTrack futureOf(int id, double t_s) const;
};

/// The crowd for a motion model, starting at start_time_s. `crowd` must outlive the result.
std::unique_ptr<CrowdMotion> makeCrowdMotion(PedestrianMotion motion, const core::Scene& crowd,
                                             double start_time_s,
                                             const std::vector<core::Obstacle>& obstacles);

}  // namespace covnav::scenarios::detail
