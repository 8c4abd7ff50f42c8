#include "covnav/planner/planning_world.h"

#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::planner {

double PlanningWorld::fieldNodes(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                                 double field_resolution_m) {
  const Eigen::Vector2d padded = (hi_m - lo_m + Eigen::Vector2d(2.0, 2.0)) / field_resolution_m;
  return (padded.x() + 1.0) * (padded.y() + 1.0);
}

std::string PlanningWorld::boundsProblem(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                                         double field_resolution_m) {
  std::ostringstream os;
  if (!lo_m.allFinite() || !hi_m.allFinite() || !(hi_m.x() > lo_m.x()) || !(hi_m.y() > lo_m.y())) {
    os << "map bounds must be finite with max > min on both axes, got min (" << lo_m.x() << ", "
       << lo_m.y() << ") max (" << hi_m.x() << ", " << hi_m.y() << ")";
    return os.str();
  }
  if (!(field_resolution_m > 0.0) || !std::isfinite(field_resolution_m))
    return "the distance field's resolution must be finite and > 0 m";
  if ((hi_m - lo_m).prod() > 1e6)
    return "map bounds cover more than 1 km^2; a planning map is smaller";
  const Eigen::Vector2d padded = (hi_m - lo_m + Eigen::Vector2d(2.0, 2.0)) / field_resolution_m;
  const double nodes = fieldNodes(lo_m, hi_m, field_resolution_m);
  if (padded.x() * padded.y() > kMaxFieldNodes) {
    os.precision(5);
    os << "the map's distance field (the bounds plus 1 m, every " << field_resolution_m
       << " m) would have " << nodes << " grid nodes, more than " << kMaxFieldNodes
       << "; make the map smaller (a square of at most "
       << static_cast<long>(std::sqrt(kMaxFieldNodes) * field_resolution_m - 2.0) << " m)";
    return os.str();
  }
  return {};
}

PlanningWorld::PlanningWorld(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                             std::vector<core::Obstacle> obstacles, double field_resolution_m)
    : lo_(lo_m), hi_(hi_m) {
  const std::string problem = boundsProblem(lo_m, hi_m, field_resolution_m);
  if (!problem.empty()) throw Error(problem);
  world_ = std::make_unique<collision::StaticWorld>(std::move(obstacles));
  const Eigen::Vector2d pad(1.0, 1.0);
  field_ = std::make_unique<collision::DistanceField>(*world_, lo_m - pad, hi_m + pad,
                                                      field_resolution_m);
}

bool PlanningWorld::inBounds(const Eigen::Vector2d& p) const {
  return p.x() >= lo_.x() && p.x() <= hi_.x() && p.y() >= lo_.y() && p.y() <= hi_.y();
}

}  // namespace covnav::planner
