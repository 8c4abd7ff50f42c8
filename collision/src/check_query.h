#pragma once

#include <Eigen/Core>

namespace covnav::collision::detail {

/// Throws covnav::Error naming `who` when p_world is not finite or radius_m is negative or not
/// finite.
void checkQuery(const Eigen::Vector2d& p_world, double radius_m, const char* who);

}  // namespace covnav::collision::detail
