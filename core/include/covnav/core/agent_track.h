#pragma once

#include <Eigen/Core>
#include <vector>

namespace covnav::core {

/// The observed positions of one agent: timestamps in seconds (strictly increasing) and world
/// positions in metres. Partial histories (an agent that appears late) are simply shorter; the
/// timestamps say where the gaps are.
struct AgentTrack {
  int id = -1;
  std::vector<double> t_s;
  std::vector<Eigen::Vector2d> p_world;

  std::size_t size() const { return t_s.size(); }
  bool empty() const { return t_s.empty(); }
  /// Appends a sample; throws covnav::Error when t is not after the last timestamp or p is not
  /// finite.
  void append(double t, const Eigen::Vector2d& p);
  /// The samples with t <= t_max (inclusive, with a 1e-9 s tolerance).
  AgentTrack until(double t_max_s) const;
  /// The samples with t > t_min (exclusive, with a 1e-9 s tolerance).
  AgentTrack after(double t_min_s) const;
};

}  // namespace covnav::core
