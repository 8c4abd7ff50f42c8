#include "covnav/collision/static_world.h"

#include "covnav/core/overloaded.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <sstream>
#include <variant>

#include "covnav/collision/convex_decomposition.h"
#include "covnav/core/error.h"

namespace covnav::collision {

namespace {

using Object = fcl::CollisionObjectd;

/// The probe used for point queries: a thin vertical cylinder.
constexpr double kProbeRadius = 1e-4;
/// Walls of zero thickness become capsules of this radius (FCL needs a positive radius).
constexpr double kMinWallRadius = 1e-6;

fcl::Transform3d translation(const Eigen::Vector2d& p) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = Eigen::Vector3d(p.x(), p.y(), 0.0);
  return tf;
}

/// A vertical prism over a convex counter-clockwise polygon.
std::shared_ptr<fcl::Convexd> prism(const Polygon2& poly, double height) {
  const int n = static_cast<int>(poly.size());
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>();
  for (const auto& p : poly) vertices->emplace_back(p.x(), p.y(), -0.5 * height);
  for (const auto& p : poly) vertices->emplace_back(p.x(), p.y(), 0.5 * height);
  auto faces = std::make_shared<std::vector<int>>();
  // Faces are counter-clockwise seen from outside (outward normals).
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(n + i);  // top
  faces->push_back(n);
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);  // bottom
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
}

struct Part {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  fcl::Transform3d pose;
};

std::vector<Part> partsOf(const core::Obstacle& obstacle, double height) {
  return std::visit(
      core::Overloaded{
          [&](const core::CircleObstacle& c) {
            return std::vector<Part>{
                {std::make_shared<fcl::Cylinderd>(c.radius_m, height), translation(c.center_m)}};
          },
          [&](const core::BoxObstacle& b) {
            fcl::Transform3d tf = translation(b.center_m);
            tf.linear() = Eigen::AngleAxisd(b.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            return std::vector<Part>{
                {std::make_shared<fcl::Boxd>(2.0 * b.half_extents_m.x(), 2.0 * b.half_extents_m.y(),
                                             height),
                 tf}};
          },
          [&](const core::SegmentObstacle& s) {
            const Eigen::Vector2d d = s.b_m - s.a_m;
            fcl::Transform3d tf = translation(0.5 * (s.a_m + s.b_m));
            tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(),
                                                             Eigen::Vector3d(d.x(), d.y(), 0.0))
                              .toRotationMatrix();
            const double radius = std::max(0.5 * s.thickness_m, kMinWallRadius);
            return std::vector<Part>{{std::make_shared<fcl::Capsuled>(radius, d.norm()), tf}};
          },
          [&](const core::PolygonObstacle& p) {
            std::vector<Part> parts;
            for (const auto& convex : decomposeConvex(p.vertices_m)) {
              parts.push_back({prism(convex, height), fcl::Transform3d::Identity()});
            }
            return parts;
          }},
      obstacle);
}

/// Exact nearest-obstacle search on top of the broad phase: the AABB tree visits the objects
/// whose boxes are closer than the best distance so far, and each visited object is measured
/// exactly (core::closestPoint of its obstacle; libccd's GJK distances to capsules and cylinders
/// are only approximate), which also tightens the pruning bound.
struct DistanceData {
  const std::vector<core::Obstacle>* obstacles = nullptr;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_obstacle = static_cast<std::size_t>(-1);
  Eigen::Vector2d best_point = Eigen::Vector2d::Zero();
};

bool distanceCallback(Object* o1, Object* o2, void* cdata, double& dist) {
  auto* data = static_cast<DistanceData*>(cdata);
  const Object* obstacle = o1->getUserData() ? o1 : o2;
  const std::size_t i = *static_cast<const std::size_t*>(obstacle->getUserData());
  if (i != data->best_obstacle) {
    const core::ClosestPoint cp = core::closestPoint((*data->obstacles)[i], data->p);
    if (cp.signed_distance_m < data->best) {
      data->best = cp.signed_distance_m;
      data->best_obstacle = i;
      data->best_point = cp.point_m;
    }
  }
  dist = std::max(data->best, 0.0);
  return false;
}

struct ContactData {
  fcl::CollisionRequestd request;
  std::vector<std::size_t> owners;
};

bool contactCallback(Object* o1, Object* o2, void* cdata) {
  auto* data = static_cast<ContactData*>(cdata);
  fcl::CollisionResultd result;
  if (fcl::collide(o1, o2, data->request, result) > 0) {
    const Object* obstacle = o1->getUserData() ? o1 : o2;
    data->owners.push_back(*static_cast<const std::size_t*>(obstacle->getUserData()));
  }
  return false;
}

}  // namespace

std::string StaticWorldOptions::validate() const {
  if (!(height_m > 0.0) || !std::isfinite(height_m)) {
    std::ostringstream os;
    os << "height_m must be finite and > 0, got " << height_m;
    return os.str();
  }
  return {};
}

struct StaticWorld::Impl {
  std::vector<core::Obstacle> obstacles;
  double height = 1.0;
  std::vector<std::size_t> owners;  // owners[k]: obstacle of FCL object k (user data points here)
  std::vector<std::unique_ptr<Object>> objects;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager;
};

StaticWorld::StaticWorld(std::vector<core::Obstacle> obstacles, const StaticWorldOptions& options)
    : impl_(std::make_unique<Impl>()) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw Error("StaticWorld: " + problem);
  impl_->height = options.height_m;
  std::vector<std::vector<Part>> parts;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const std::string bad = core::validateObstacle(obstacles[i]);
    if (!bad.empty()) throw Error("StaticWorld: obstacle " + std::to_string(i) + ": " + bad);
    parts.push_back(partsOf(obstacles[i], options.height_m));
    for (std::size_t k = 0; k < parts.back().size(); ++k) impl_->owners.push_back(i);
  }
  impl_->obstacles = std::move(obstacles);
  std::vector<Object*> raw;
  std::size_t k = 0;
  for (const auto& obstacle_parts : parts) {
    for (const auto& part : obstacle_parts) {
      auto object = std::make_unique<Object>(part.geometry, part.pose);
      object->setUserData(&impl_->owners[k++]);
      raw.push_back(object.get());
      impl_->objects.push_back(std::move(object));
    }
  }
  impl_->manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  impl_->manager->registerObjects(raw);
  impl_->manager->setup();
}

StaticWorld::~StaticWorld() = default;
StaticWorld::StaticWorld(StaticWorld&&) noexcept = default;
StaticWorld& StaticWorld::operator=(StaticWorld&&) noexcept = default;

const std::vector<core::Obstacle>& StaticWorld::obstacles() const { return impl_->obstacles; }

std::size_t StaticWorld::partCount() const { return impl_->objects.size(); }

namespace {

void checkPoint(const Eigen::Vector2d& p, const char* who) {
  if (!p.allFinite()) {
    std::ostringstream os;
    os << "StaticWorld::" << who << ": point is not finite (" << p.x() << ", " << p.y() << ")";
    throw Error(os.str());
  }
}

}  // namespace

bool StaticWorld::inCollision(const Eigen::Vector2d& p_world, double radius_m) const {
  checkPoint(p_world, "inCollision");
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m)) {
    std::ostringstream os;
    os << "StaticWorld::inCollision: radius must be finite and >= 0 m, got " << radius_m;
    throw Error(os.str());
  }
  if (impl_->objects.empty()) return false;
  if (radius_m == 0.0) return nearest(p_world).signed_distance_m <= 0.0;
  Object robot(std::make_shared<fcl::Cylinderd>(radius_m, impl_->height), translation(p_world));
  fcl::DefaultCollisionData<double> data;
  impl_->manager->collide(&robot, &data, fcl::DefaultCollisionFunction<double>);
  return data.result.isCollision();
}

StaticWorld::Nearest StaticWorld::nearest(const Eigen::Vector2d& p_world) const {
  checkPoint(p_world, "nearest");
  Nearest out;
  out.signed_distance_m = std::numeric_limits<double>::infinity();
  out.point_m = p_world;
  if (impl_->objects.empty()) return out;
  Object probe(std::make_shared<fcl::Cylinderd>(kProbeRadius, impl_->height), translation(p_world));
  DistanceData data;
  data.obstacles = &impl_->obstacles;
  data.p = p_world;
  impl_->manager->distance(&probe, &data, distanceCallback);
  if (data.best <= 0.0) {
    // Inside: every obstacle the probe touches may contain p more deeply (overlapping obstacles).
    ContactData contacts;
    impl_->manager->collide(&probe, &contacts, contactCallback);
    for (const std::size_t i : contacts.owners) {
      const core::ClosestPoint cp = core::closestPoint(impl_->obstacles[i], p_world);
      if (cp.signed_distance_m < data.best) {
        data.best = cp.signed_distance_m;
        data.best_obstacle = i;
        data.best_point = cp.point_m;
      }
    }
  }
  out.obstacle = data.best_obstacle;
  out.signed_distance_m = data.best;
  out.point_m = data.best_point;
  return out;
}

double StaticWorld::signedDistance(const Eigen::Vector2d& p_world) const {
  return nearest(p_world).signed_distance_m;
}

double StaticWorld::clearance(const Eigen::Vector2d& p_world, double radius_m) const {
  return signedDistance(p_world) - radius_m;
}

bool StaticWorld::bounds(Eigen::Vector2d* lo_m, Eigen::Vector2d* hi_m) const {
  if (impl_->obstacles.empty()) return false;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const auto& obstacle : impl_->obstacles) {
    for (const auto& v : core::obstacleOutline(obstacle)) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    if (const auto* s = std::get_if<core::SegmentObstacle>(&obstacle)) {
      const double r = 0.5 * s->thickness_m;  // rounded ends reach r beyond the segment
      lo = lo.cwiseMin(s->a_m.cwiseMin(s->b_m) - Eigen::Vector2d::Constant(r));
      hi = hi.cwiseMax(s->a_m.cwiseMax(s->b_m) + Eigen::Vector2d::Constant(r));
    }
  }
  *lo_m = lo;
  *hi_m = hi;
  return true;
}

}  // namespace covnav::collision
