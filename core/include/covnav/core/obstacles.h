#pragma once

#include <Eigen/Core>
#include <string>
#include <variant>
#include <vector>

namespace covnav::core {

/// Static obstacles of a 2-D world, metres in the world frame. Shared by the scenarios, the
/// Social Force Model (repulsion) and the collision module (FCL world).

/// A disc.
struct CircleObstacle {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  double radius_m = 0.5;
};

/// A rectangle: centre, half extents along its own axes, rotation yaw_rad about z.
struct BoxObstacle {
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_extents_m = Eigen::Vector2d(0.5, 0.5);
  double yaw_rad = 0.0;
};

/// A simple polygon, vertices in order (either orientation). May be non-convex; the collision
/// module decomposes it into convex parts.
struct PolygonObstacle {
  std::vector<Eigen::Vector2d> vertices_m;
};

/// A wall: a segment with a thickness (0 = infinitely thin line).
struct SegmentObstacle {
  Eigen::Vector2d a_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d b_m = Eigen::Vector2d(1.0, 0.0);
  double thickness_m = 0.0;
};

using Obstacle = std::variant<CircleObstacle, BoxObstacle, PolygonObstacle, SegmentObstacle>;

/// Returns an empty string when the obstacle is well formed (finite numbers, positive sizes,
/// a polygon of at least 3 distinct vertices without self-intersection, a segment of non-zero
/// length), else what is wrong.
std::string validateObstacle(const Obstacle& obstacle);

/// The polygon's vertices as a closed outline for any obstacle (circles approximated by a
/// circumscribed regular `circle_segments`-gon, so the outline contains the disc).
std::vector<Eigen::Vector2d> obstacleOutline(const Obstacle& obstacle, int circle_segments = 16);

/// Whether p lies inside the closed outline (even-odd rule; either orientation).
bool insideOutline(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& p_world);

/// Closest point on the obstacle's boundary-or-interior to p, and the signed distance from p to
/// the obstacle (negative inside). Exact for every type (circles exactly, not via the outline).
struct ClosestPoint {
  Eigen::Vector2d point_m;
  double signed_distance_m;
};
ClosestPoint closestPoint(const Obstacle& obstacle, const Eigen::Vector2d& p_world);

}  // namespace covnav::core
