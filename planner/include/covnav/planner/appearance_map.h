#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace covnav::planner {

/// Where pedestrians have appeared: the first positions of the tracks a robot saw begin (people
/// stepping out of a door, entering the camera's view, leaving a group), counted on a grid over
/// the time the robot has watched the place. Nothing predicts a person not yet seen; a robot can
/// still expect people where people appeared before, and keep its speed there to what it could
/// stop from (docs/planner.md, "People who appear").
///
/// rate(p, r) is the mean number of appearances per second within distance r of p: the grid's
/// counts summed over the cells whose centres lie in the square of half-width r about p (a
/// summed-area table: constant time per query), scaled by pi / 4 (the disc's share of the
/// square) and divided by the watched span. Points outside the bounds are not counted.
/// add() rebuilds the table once per call; const queries only read it (thread-safe while nothing
/// is added).
class AppearanceMap final {
 public:
  AppearanceMap() = default;
  /// A grid over [lo, hi] with square cells of cell_m. Throws covnav::Error for an empty box or
  /// a cell size outside (0, 10] m.
  AppearanceMap(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m, double cell_m = 0.5);

  /// Appearances at these points (world frame); non-finite points and points outside the
  /// bounds are not counted.
  void add(const std::vector<Eigen::Vector2d>& points_m);
  /// The time over which the appearances were collected, seconds (> 0 for any rate).
  void setWatchedSpan(double seconds);
  double watchedSpan() const { return span_s_; }
  std::size_t appearances() const { return count_; }
  bool empty() const { return count_ == 0 || !(span_s_ > 0.0); }

  /// Appearances per second within radius_m of p (0 when empty()).
  double rate(const Eigen::Vector2d& p_m, double radius_m) const;

 private:
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();
  double cell_m_ = 0.5;
  int nx_ = 0, ny_ = 0;
  std::vector<double> counts_;  // nx * ny, row-major in y
  std::vector<double> table_;   // (nx + 1) * (ny + 1) summed-area table of counts_
  std::size_t count_ = 0;
  double span_s_ = 0.0;
};

/// How the planner weighs the chance of meeting someone it cannot see yet (PlannerOptions).
struct AppearanceOptions {
  /// Seconds of cost per expected appearance within reach along the plan; 0 (default) ignores
  /// the map. The reach of a robot at speed v: R + v_ped t_react + v^2 / (2 a_max), the contact
  /// distance plus what a walker who appears covers before the robot reacts plus the robot's
  /// braking distance (at 1.2 m/s 1.84 m, standing 1.12 m: where the pedestrians the closed loop
  /// met too late appeared, 0.3 to 1.8 m from the robot).
  double weight_s = 0.0;
  double pedestrian_speed_mps = 1.3;  ///< v_ped: a walker's usual speed
  double reaction_s = 0.4;            ///< t_react: one replanning period
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

}  // namespace covnav::planner
