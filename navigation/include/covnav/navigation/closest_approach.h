#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace covnav::navigation {

/// The closest approach of two moving points.
struct ClosestApproach {
  double distance_m = std::numeric_limits<double>::infinity();  ///< infinity: no common time
  double t_s = std::numeric_limits<double>::quiet_NaN();        ///< when it happens (first time)
};

/// The exact closest approach of two points that move linearly between their knots (t_a[i],
/// p_a[i]) and (t_b[j], p_b[j]), over the times both cover: every pair of linear pieces is
/// solved in closed form, so an approach between knots is found (continuous time, not only at
/// frames). Knot times must be non-decreasing; a single knot is a point at one instant. Throws
/// covnav::Error when sizes differ or a list is empty.
ClosestApproach closestApproach(const std::vector<double>& t_a,
                                const std::vector<Eigen::Vector2d>& p_a,
                                const std::vector<double>& t_b,
                                const std::vector<Eigen::Vector2d>& p_b);

/// The position at time t of a point moving linearly between its knots, held at the ends.
Eigen::Vector2d positionAt(const std::vector<double>& t_s, const std::vector<Eigen::Vector2d>& p_m,
                           double t_query_s);

}  // namespace covnav::navigation
