#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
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
                std::vector<core::Obstacle> obstacles,
                double field_resolution_m = kFieldResolutionM);

  /// The distance field's default resolution.
  static constexpr double kFieldResolutionM = 0.1;
  /// The most grid nodes the distance field may have (the constructor's limit).
  static constexpr double kMaxFieldNodes = 1e8;
  /// The distance field's grid nodes over these bounds plus 1 m at the resolution.
  static double fieldNodes(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                           double field_resolution_m = kFieldResolutionM);
  /// Empty when a world with these bounds can be built, else why not (the constructor's checks
  /// of the box, read before any work): finite with max > min on both axes, at most 1 km^2, and
  /// at most kMaxFieldNodes distance-field nodes over the bounds plus 1 m at the resolution.
  static std::string boundsProblem(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                                   double field_resolution_m = kFieldResolutionM);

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
