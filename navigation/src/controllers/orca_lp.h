#pragma once
// Private: ORCA's half-planes and linear programs (docs/controllers.md).
//
// Optimal Reciprocal Collision Avoidance for discs after van den Berg, Guy, Lin and Manocha,
// "Reciprocal n-body collision avoidance" (ISRR 2011): each neighbour contributes one half-plane
// of permitted velocities, and a small linear program picks the new velocity among them.

#include <Eigen/Core>
#include <vector>

namespace covnav::navigation::detail {

/// A half-plane of permitted velocities: the points v with det(direction, v - point) >= 0 (to the
/// left of the directed line through point along the unit vector direction).
struct OrcaLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

/// Another disc the agent avoids: its position, velocity and radius (m, m/s), and the share of
/// the avoidance the agent takes (0.5: reciprocal, both avoid; 1: the other does not react, e.g.
/// a static obstacle point or a pedestrian assumed not to react).
struct OrcaNeighbour {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  double radius_m = 0.3;
  double responsibility = 0.5;
};

/// The ORCA half-plane of the agent (position p, current velocity v, radius r) against each
/// neighbour, for time horizon tau_s: the velocity obstacle truncated at tau, u the smallest
/// change of the relative velocity that leaves it, the half-plane through
/// v + responsibility * u with normal u/|u| (the obstacle's outward normal there). When the
/// discs already overlap, the agent resolves it within one time step dt_s (the cutoff is the
/// disc scaled by 1/dt). No exceptions: assumes finite input, tau_s > 0 and dt_s > 0. One line
/// per neighbour, in the neighbours' order.
std::vector<OrcaLine> orcaLines(const Eigen::Vector2d& p, const Eigen::Vector2d& v, double radius_m,
                                const std::vector<OrcaNeighbour>& neighbours, double tau_s,
                                double dt_s);

/// The velocity closest to v_pref within the disc |v| <= max_speed that lies in every
/// half-plane (the paper's 2-D linear program, incremental: each new line that the current
/// optimum violates is solved as a 1-D program along that line). When no such velocity exists,
/// the 3-D program of the paper: the velocity in the disc that minimises the largest distance by
/// which it violates a half-plane (solved incrementally from the line where the 2-D program
/// failed, projecting onto the earlier lines). `*feasible` (may be null) says whether the 2-D
/// program succeeded. No lines: v_pref clipped to the disc.
Eigen::Vector2d solveOrca(const std::vector<OrcaLine>& lines, double max_speed_mps,
                          const Eigen::Vector2d& v_pref, bool* feasible = nullptr);

}  // namespace covnav::navigation::detail
