#pragma once
// The planner's cost-to-go around the static map (a navigation function); the controllers of
// covnav::navigation steer by it too.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "covnav/planner/planning_world.h"

namespace covnav::planner {

/// The length of the shortest path to the goal that keeps the robot's disc clear of the static
/// obstacles and inside the map: Dijkstra from the goal over a grid of `cell_m` cells whose
/// centres are clear by `clearance_m` (the distance field of the PlanningWorld), with the 16
/// moves of a knight's and a king's neighbourhood (at most 2.7 % longer than the straight line in
/// open space). Between cell centres the value is the least of (centre's value + the distance
/// to that centre) over the 2 x 2 centres around the point (over the cells within 0.5 m when
/// none of those reaches the goal: a point nearer a wall than the cells' clearance), and never
/// below the straight-line distance; where no such cell reaches the goal (an enclosed pocket, or
/// the goal itself enclosed) it is the straight-line distance, as without a map. Immutable after
/// construction: shared by every plan to the same goal in the same world.
class GoalDistance final {
 public:
  GoalDistance(const PlanningWorld& world, const Eigen::Vector2d& goal_m, double clearance_m,
               double cell_m = 0.1);

  /// The cost-to-go distance of p, metres.
  double metres(const Eigen::Vector2d& p_m) const;
  /// A point on the shortest path from p towards the goal, about ahead_m along it (the goal
  /// itself when closer), chosen as the farthest such point in straight, clear sight of p; the
  /// goal when p is in no reachable cell.
  Eigen::Vector2d lookahead(const Eigen::Vector2d& p_m, double ahead_m) const;
  /// Whether this field was built for (world, goal, clearance).
  bool builtFor(const PlanningWorld& world, const Eigen::Vector2d& goal_m,
                double clearance_m) const;
  /// Whether p's surrounding cells reach the goal at all.
  bool reachable(const Eigen::Vector2d& p_m) const;

 private:
  std::int64_t cellIndex(int i, int j) const { return static_cast<std::int64_t>(j) * nx_ + i; }
  Eigen::Vector2d centre(int i, int j) const;
  /// The reachable cell around p with the least (value + distance), -1 when none.
  std::int64_t bestCell(const Eigen::Vector2d& p_m, double* value) const;
  bool clearSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  const PlanningWorld* world_;
  Eigen::Vector2d goal_;
  double clearance_m_, cell_m_;
  Eigen::Vector2d lo_;
  int nx_ = 0, ny_ = 0;
  std::vector<float> value_;          ///< metres to the goal; +inf where unreachable
  std::vector<std::int32_t> parent_;  ///< the next cell towards the goal; -1 at a seed
};

}  // namespace covnav::planner
