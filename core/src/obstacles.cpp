#include "covnav/core/obstacles.h"

#include "covnav/core/overloaded.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace covnav::core {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool segmentsIntersect(const Eigen::Vector2d& p1, const Eigen::Vector2d& p2,
                       const Eigen::Vector2d& q1, const Eigen::Vector2d& q2) {
  const double d1 = cross(q2 - q1, p1 - q1), d2 = cross(q2 - q1, p2 - q1);
  const double d3 = cross(p2 - p1, q1 - p1), d4 = cross(p2 - p1, q2 - p1);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

Eigen::Vector2d closestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

ClosestPoint closestToOutline(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_pt = v.front();
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    const Eigen::Vector2d c = closestOnSegment(v[j], v[i], p);
    const double d = (c - p).norm();
    if (d < best) best = d, best_pt = c;
  }
  const bool inside = insideOutline(v, p);
  return {inside ? p : best_pt, inside ? -best : best};
}

std::vector<Eigen::Vector2d> boxCorners(const BoxObstacle& b) {
  const Eigen::Vector2d ux(std::cos(b.yaw_rad), std::sin(b.yaw_rad)), uy(-ux.y(), ux.x());
  const double hx = b.half_extents_m.x(), hy = b.half_extents_m.y();
  return {b.center_m + hx * ux + hy * uy, b.center_m - hx * ux + hy * uy,
          b.center_m - hx * ux - hy * uy, b.center_m + hx * ux - hy * uy};
}

}  // namespace

bool insideOutline(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if (((v[i].y() > p.y()) != (v[j].y() > p.y())) &&
        (p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())) {
      inside = !inside;
    }
  }
  return inside;
}

std::string validateObstacle(const Obstacle& obstacle) {
  return std::visit(
      Overloaded{[](const CircleObstacle& c) -> std::string {
                   if (!c.center_m.allFinite()) return "circle centre is not finite";
                   if (!(c.radius_m > 0.0) || !std::isfinite(c.radius_m)) {
                     return "circle radius must be > 0, got " + std::to_string(c.radius_m);
                   }
                   return {};
                 },
                 [](const BoxObstacle& b) -> std::string {
                   if (!b.center_m.allFinite() || !std::isfinite(b.yaw_rad))
                     return "box pose not finite";
                   if (!(b.half_extents_m.x() > 0.0) || !(b.half_extents_m.y() > 0.0) ||
                       !b.half_extents_m.allFinite()) {
                     return "box half extents must be > 0";
                   }
                   return {};
                 },
                 [](const PolygonObstacle& p) -> std::string {
                   const auto& v = p.vertices_m;
                   if (v.size() < 3)
                     return "polygon needs at least 3 vertices, got " + std::to_string(v.size());
                   for (const auto& x : v) {
                     if (!x.allFinite()) return "polygon vertex is not finite";
                   }
                   const std::size_t n = v.size();
                   for (std::size_t i = 0; i < n; ++i) {
                     for (std::size_t k = i + 1; k < n; ++k) {
                       if (k == i + 1 || (i == 0 && k == n - 1)) continue;  // adjacent edges
                       if (segmentsIntersect(v[i], v[(i + 1) % n], v[k], v[(k + 1) % n])) {
                         return "polygon edges " + std::to_string(i) + " and " + std::to_string(k) +
                                " cross (self-intersecting outline)";
                       }
                     }
                   }
                   double area2 = 0.0;
                   for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
                     area2 += cross(v[j], v[i]);
                   }
                   if (std::abs(area2) < 1e-12) return "polygon has zero area";
                   return {};
                 },
                 [](const SegmentObstacle& s) -> std::string {
                   if (!s.a_m.allFinite() || !s.b_m.allFinite()) return "segment end is not finite";
                   if ((s.b_m - s.a_m).norm() < 1e-9) return "segment has zero length";
                   if (!(s.thickness_m >= 0.0) || !std::isfinite(s.thickness_m)) {
                     return "segment thickness must be >= 0";
                   }
                   return {};
                 }},
      obstacle);
}

std::vector<Eigen::Vector2d> obstacleOutline(const Obstacle& obstacle, int circle_segments) {
  return std::visit(
      Overloaded{[&](const CircleObstacle& c) {
                   std::vector<Eigen::Vector2d> v;
                   const int n = std::max(circle_segments, 3);
                   const double r = c.radius_m / std::cos(M_PI / n);  // circumscribed
                   for (int i = 0; i < n; ++i) {
                     const double a = 2 * M_PI * i / n;
                     v.push_back(c.center_m + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
                   }
                   return v;
                 },
                 [](const BoxObstacle& b) { return boxCorners(b); },
                 [](const PolygonObstacle& p) { return p.vertices_m; },
                 [](const SegmentObstacle& s) {
                   const Eigen::Vector2d d = (s.b_m - s.a_m).normalized();
                   const Eigen::Vector2d n(-d.y(), d.x());
                   const double h = 0.5 * std::max(s.thickness_m, 1e-3);
                   return std::vector<Eigen::Vector2d>{s.a_m + h * n, s.b_m + h * n, s.b_m - h * n,
                                                       s.a_m - h * n};
                 }},
      obstacle);
}

ClosestPoint closestPoint(const Obstacle& obstacle, const Eigen::Vector2d& p) {
  return std::visit(
      Overloaded{
          [&](const CircleObstacle& c) {
            const Eigen::Vector2d d = p - c.center_m;
            const double r = d.norm();
            const Eigen::Vector2d u = r > 0 ? Eigen::Vector2d(d / r) : Eigen::Vector2d(1, 0);
            const double sd = r - c.radius_m;
            return ClosestPoint{sd < 0 ? p : Eigen::Vector2d(c.center_m + c.radius_m * u), sd};
          },
          [&](const BoxObstacle& b) { return closestToOutline(boxCorners(b), p); },
          [&](const PolygonObstacle& poly) { return closestToOutline(poly.vertices_m, p); },
          [&](const SegmentObstacle& s) {
            const Eigen::Vector2d c = closestOnSegment(s.a_m, s.b_m, p);
            const double d = (p - c).norm() - 0.5 * s.thickness_m;
            return ClosestPoint{
                d < 0 ? p : Eigen::Vector2d(c + (p - c).normalized() * 0.5 * s.thickness_m), d};
          }},
      obstacle);
}

}  // namespace covnav::core
