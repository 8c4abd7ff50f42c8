#include "covnav/planner/planning_world.h"

#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::planner {

PlanningWorld::PlanningWorld(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                             std::vector<core::Obstacle> obstacles, double field_resolution_m)
    : lo_(lo_m), hi_(hi_m) {
  if (!lo_m.allFinite() || !hi_m.allFinite() || !(hi_m.x() > lo_m.x()) || !(hi_m.y() > lo_m.y())) {
    std::ostringstream os;
    os << "map bounds must be finite with max > min on both axes, got min (" << lo_m.x() << ", "
       << lo_m.y() << ") max (" << hi_m.x() << ", " << hi_m.y() << ")";
    throw Error(os.str());
  }
  const double area = (hi_m - lo_m).prod();
  if (area > 1e6) throw Error("map bounds cover more than 1 km^2; a planning map is smaller");
  world_ = std::make_unique<collision::StaticWorld>(std::move(obstacles));
  const Eigen::Vector2d pad(1.0, 1.0);
  field_ = std::make_unique<collision::DistanceField>(*world_, lo_m - pad, hi_m + pad,
                                                      field_resolution_m);
}

bool PlanningWorld::inBounds(const Eigen::Vector2d& p) const {
  return p.x() >= lo_.x() && p.x() <= hi_.x() && p.y() >= lo_.y() && p.y() <= hi_.y();
}

}  // namespace covnav::planner
