#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "covnav/collision/distance_field.h"
#include "covnav/collision/static_world.h"
#include "covnav/core/obstacles.h"

namespace covnav::planner {

/// The static part of a planning problem, built once and shared by every plan: the map bounds,
/// the FCL world of static obstacles (collision checks) and its distance field (the refinement's
/// clearance cost). Immutable, thread-safe. Metres, world frame.
class PlanningWorld final {
 public:
  /// Throws covnav::Error for an empty or inverted box or an invalid obstacle. The distance
  /// field covers the bounds plus 1 m at `field_resolution_m`.
  PlanningWorld(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                std::vector<core::Obstacle> obstacles, double field_resolution_m = 0.1);

  const Eigen::Vector2d& lo() const { return lo_; }
  const Eigen::Vector2d& hi() const { return hi_; }
  const collision::StaticWorld& world() const { return *world_; }
  const collision::DistanceField& field() const { return *field_; }
  /// Whether p lies inside the map bounds (closed box).
  bool inBounds(const Eigen::Vector2d& p_world) const;

 private:
  Eigen::Vector2d lo_, hi_;
  std::unique_ptr<collision::StaticWorld> world_;
  std::unique_ptr<collision::DistanceField> field_;
};

}  // namespace covnav::planner
