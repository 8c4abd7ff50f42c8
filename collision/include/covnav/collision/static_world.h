#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "covnav/core/obstacles.h"

namespace covnav::collision {

/// Configuration of a StaticWorld.
struct StaticWorldOptions {
  /// Height of the extruded prisms (the 2-D world is an FCL world of vertical prisms at z = 0;
  /// any positive height gives the same 2-D answers).
  double height_m = 1.0;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The static obstacles of a 2-D world as FCL 0.7 objects in a dynamic AABB-tree broad phase
/// (fcl::DynamicAABBTreeCollisionManager), so worlds of hundreds of obstacles stay fast. Circles
/// are cylinders, boxes are boxes, walls are horizontal capsules (a wall of thickness t is the set
/// of points within t/2 of its segment, as in core::closestPoint), polygons are convex prisms;
/// non-convex polygons are split into convex parts (decomposeConvex), because FCL 0.7 gives no
/// penetration depth for non-convex meshes. The robot is a disc (a vertical cylinder).
///
/// Queries are const and thread-safe (each builds its own query object). Metres, world frame.
class StaticWorld final {
 public:
  /// Throws covnav::Error naming the first invalid obstacle (core::validateObstacle) or option.
  explicit StaticWorld(std::vector<core::Obstacle> obstacles,
                       const StaticWorldOptions& options = {});
  ~StaticWorld();
  StaticWorld(StaticWorld&&) noexcept;
  StaticWorld& operator=(StaticWorld&&) noexcept;
  StaticWorld(const StaticWorld&) = delete;
  StaticWorld& operator=(const StaticWorld&) = delete;

  /// The obstacles as given, in order (indices used by Nearest::obstacle).
  const std::vector<core::Obstacle>& obstacles() const;
  /// Number of FCL objects (convex parts) in the broad phase.
  std::size_t partCount() const;

  /// Whether a robot disc of radius_m (> 0) centred at p overlaps an obstacle (touching counts).
  bool inCollision(const Eigen::Vector2d& p_world, double radius_m) const;

  /// The nearest obstacle to a point: its index in obstacles(), the signed distance (negative
  /// inside; the most negative over the obstacles containing p) and the closest point on it.
  struct Nearest {
    std::size_t obstacle = static_cast<std::size_t>(-1);  ///< npos for an empty world
    double signed_distance_m = 0.0;                       ///< +infinity for an empty world
    Eigen::Vector2d point_m = Eigen::Vector2d::Zero();
  };
  /// The FCL broad phase (AABB tree distance traversal) prunes the obstacles; the visited ones are
  /// measured exactly with core::closestPoint (libccd's GJK distances are only approximate).
  Nearest nearest(const Eigen::Vector2d& p_world) const;
  /// nearest(p).signed_distance_m.
  double signedDistance(const Eigen::Vector2d& p_world) const;
  /// Signed clearance of a robot disc: signedDistance(p) - radius_m (negative: overlap).
  double clearance(const Eigen::Vector2d& p_world, double radius_m) const;

  /// Bounding box of all obstacles; false for an empty world.
  bool bounds(Eigen::Vector2d* lo_m, Eigen::Vector2d* hi_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace covnav::collision
