#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "covnav/core/agent_track.h"
#include "covnav/core/obstacles.h"
#include "covnav/prediction/observation.h"

namespace covnav::prediction {

/// Parameters of the Social Force Model (Helbing & Molnar 1995, "Social force model for
/// pedestrian dynamics", Phys. Rev. E 51; exponential circular repulsion with the field-of-view
/// anisotropy as in Helbing, Farkas & Vicsek 2000). SI units. Four coefficients are fitted on data
/// (fitSocialForce in social_force_fit.h): relaxation_time_s, repulsion_mps2, repulsion_range_m
/// and anisotropy; the others are fixed design choices (docs/social_force.md).
struct SocialForceParams {
  double relaxation_time_s = 0.5;  ///< tau: time to relax to the desired velocity (s)
  double repulsion_mps2 = 2.1;     ///< A: pedestrian repulsion at contact distance (m/s^2)
  double repulsion_range_m = 0.3;  ///< B: decay length of the pedestrian repulsion (m)
  /// lambda in [0, 1]: weight of a neighbour straight behind (1 = isotropic, 0 = blind behind).
  double anisotropy = 0.35;
  double agent_radius_m = 0.3;            ///< r_i; two agents touch at r_ij = 2 * agent_radius_m
  double obstacle_repulsion_mps2 = 10.0;  ///< A_o: obstacle repulsion at contact (m/s^2)
  double obstacle_range_m = 0.2;          ///< B_o: decay length of the obstacle repulsion (m)
  double max_speed_factor = 1.3;          ///< speed cap: factor * the agent's desired speed
  int substeps = 4;                       ///< semi-implicit Euler sub-steps per prediction step
  /// An agent whose observed net speed (first to last observed position) is at most this stands:
  /// desired speed 0, it stays where it was last seen (m/s). 0.05 m/s like the kinematic
  /// predictors' threshold (docs/social_force.md compares 0.05, 0.1 and 0.2 on val).
  double standing_speed_mps = 0.05;
  /// Softening of the unit vector to the goal, (g - p) / sqrt(|g - p|^2 + s^2): an agent slows
  /// down smoothly on its goal instead of oscillating around it (m).
  double goal_softening_m = 0.2;
  /// A pair (or agent and obstacle) interacts only while (d - r) / B <= cutoff_ranges, i.e. while
  /// the repulsion exceeds exp(-cutoff_ranges) of its contact value.
  double cutoff_ranges = 8.0;

  /// Empty when valid, else what is wrong.
  std::string validate() const;
};

/// Fixed 2-vector of any scalar (double or a Ceres Jet).
template <typename T>
using Vec2 = Eigen::Matrix<T, 2, 1>;

/// The state of one agent: position (m) and velocity (m/s), world frame.
template <typename T>
struct SfmState {
  Vec2<T> p_m = Vec2<T>::Zero();
  Vec2<T> v_mps = Vec2<T>::Zero();
};

/// What the model knows about one agent besides its state; constant over a rollout.
struct SfmAgent {
  int id = -1;
  Eigen::Vector2d goal_m = Eigen::Vector2d::Zero();
  double desired_speed_mps = 0.0;  ///< 0 for a standing agent
  /// A standing agent keeps its position with zero velocity and still repels the others.
  bool standing = false;
  /// The ids of the agents that start within detail::kStiffDirectionM of this one (two tracks
  /// of one person, or bodies that overlap at t0: makeSfmScene fills it). Forward propagation
  /// caps the stiffness of the direction between such a pair (detail::pairDirection); no pair of
  /// the ETH/UCY recordings is that close in any frame.
  std::vector<int> overlapping_ids;
};

/// The fitted coefficients in the rollout's scalar type, so that a fit differentiates through
/// them (T = ceres::Jet) while a prediction uses plain doubles.
template <typename T>
struct SfmCoefficients {
  T relaxation_time_s, repulsion_mps2, repulsion_range_m, anisotropy;
  static SfmCoefficients from(const SocialForceParams& p) {
    return {T(p.relaxation_time_s), T(p.repulsion_mps2), T(p.repulsion_range_m), T(p.anisotropy)};
  }
};

/// A static obstacle prepared for the force computation: a disc, a closed outline (box or
/// polygon, from core::obstacleOutline) or a segment with a half thickness.
struct SfmObstacle {
  enum class Kind { kDisc, kOutline, kSegment };
  Kind kind = Kind::kDisc;
  Eigen::Vector2d center_m = Eigen::Vector2d::Zero();  ///< disc
  double radius_m = 0.0;                               ///< disc
  std::vector<Eigen::Vector2d> outline_m;              ///< outline, in order
  Eigen::Vector2d a_m = Eigen::Vector2d::Zero(), b_m = Eigen::Vector2d::Zero();  ///< segment
  double half_thickness_m = 0.0;                                                 ///< segment
};

/// Validates and prepares obstacles; throws covnav::Error naming the obstacle's index and what
/// is wrong with it.
std::vector<SfmObstacle> prepareObstacles(const std::vector<core::Obstacle>& obstacles);

/// The SFM's view of one observation at t0: per-agent constants and initial states.
struct SfmScene {
  std::vector<SfmAgent> agents;
  std::vector<SfmState<double>> initial;  ///< at t0
  /// For the covariance of the initial state: spacing of the two samples the velocity comes
  /// from (s, 0 when seen once) and the time from the last sample to t0 (s).
  std::vector<double> velocity_spacing_s, extrapolation_s;
};

/// Builds the scene of an observation toward the given goals (one per agent, same order).
/// Per agent, from its observed samples only:
///  - standing when seen once or when its net speed |p_last - p_first| / (t_last - t_first) is
///    at most params.standing_speed_mps: desired speed 0, zero velocity, position p_last;
///  - otherwise the desired speed is the mean speed over the observed steps (path length /
///    elapsed time), the velocity the last displacement / its duration, and the position at t0
///    the last sample extrapolated with that velocity when the agent was last seen before t0.
/// Throws covnav::Error when the goals do not match the agents or are not finite.
SfmScene makeSfmScene(const SocialForceParams& params, const Observation& observation,
                      const std::vector<Eigen::Vector2d>& goals);

/// Rolls every agent forward `steps` steps of dt_s (doubles): positions [agent][step], step k at
/// t0 + (k + 1) * dt_s.
std::vector<std::vector<Eigen::Vector2d>> rolloutSocialForce(
    const SocialForceParams& params, const SfmScene& scene,
    const std::vector<SfmObstacle>& obstacles, double dt_s, int steps);

namespace detail {

/// The value of a scalar: itself for arithmetic types, the scalar part `a` of a Ceres Jet.
template <typename T>
double value(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return x.a;
  }
}

/// Added under square roots of distances so that coincident points have finite derivatives (m^2).
constexpr double kDistanceEpsSq = 1e-12;

/// Two agents closer than this (m) are one person annotated twice (a duplicated track), not two
/// people who repel: the direction between them is undefined and its derivative, about 1 / d,
/// made forward propagation's Jacobian products overflow. They exert no force on each other.
constexpr double kSamePersonM = 1e-3;

/// Two agents that start closer than this (m) are an overlapping pair (SfmAgent::overlapping_ids):
/// forward propagation linearises the direction of their repulsion as if they were at least this
/// far apart. The derivative of the unit vector n = diff / d is (I - n n^T) / d: for two tracks a
/// few millimetres apart (one person seen twice, or two bodies that overlap, since agents are
/// 0.6 m across) it is tens to hundreds of times stiffer than for any pair the recordings hold
/// (none within 5 cm in any frame), and 48 sub-step Jacobian products turned it into covariances
/// of 100 m^2, though the direction is not known better than the observation noise (5 cm). The
/// force itself (the means) is unchanged; only that pair's tangential Jacobian is capped, at
/// 1 / kStiffDirectionM. Pairs that only come close during the rollout keep the exact Jacobian.
constexpr double kStiffDirectionM = 0.05;

/// The unit vector diff / d of a pair (d the softened norm of diff). On doubles exactly that; on
/// Ceres Jets (forward propagation) the same value, with the tangential derivative evaluated at
/// max(d, kStiffDirectionM) (bit-identical to diff / d at and beyond that distance).
template <typename T>
Vec2<T> pairDirection(const Vec2<T>& diff, const T& d) {
  if constexpr (std::is_arithmetic_v<T>) {
    return diff / d;
  } else {
    if (!(d.a < kStiffDirectionM)) return diff / d;
    const double n0x = diff.x().a / d.a, n0y = diff.y().a / d.a;
    const T along = T(n0x) * diff.x() + T(n0y) * diff.y();
    Vec2<T> n((diff.x() - T(n0x) * along) / T(kStiffDirectionM),
              (diff.y() - T(n0y) * along) / T(kStiffDirectionM));
    n.x().a = n0x;
    n.y().a = n0y;
    return n;
  }
}

/// The softened distance between two positions, computed on values (the interaction test).
inline double distanceValue(double dx, double dy) {
  return std::sqrt(dx * dx + dy * dy + kDistanceEpsSq);
}

/// Whether two agents at these positions interact (pair cutoff), on values.
inline bool agentsInteract(const SocialForceParams& params, double range_m,
                           const Eigen::Vector2d& p_i, const Eigen::Vector2d& p_j) {
  const double d = distanceValue(p_i.x() - p_j.x(), p_i.y() - p_j.y());
  return (d - 2.0 * params.agent_radius_m) / range_m <= params.cutoff_ranges;
}

/// The crowd size from which a sub-step looks up pair candidates in a grid (PairCandidates)
/// instead of testing every pair; below it the grid costs more than it saves.
constexpr std::size_t kGridFromAgents = 32;

/// For every agent, the agents in its own and the 8 surrounding cells of a uniform grid whose
/// cells are as wide as the interaction reach (2 agent radii + cutoff_ranges ranges), in
/// increasing index order: a superset of the agents it interacts with (agentsInteract), since a
/// pair within the reach shares a cell or lies in neighbouring ones. Stored compactly (offsets
/// into one index array) and reused between calls.
class PairCandidates {
 public:
  template <typename T>
  void build(const SocialForceParams& params, double range_m, const std::vector<SfmState<T>>& s) {
    const std::size_t n = s.size();
    const double reach = 2.0 * params.agent_radius_m + params.cutoff_ranges * range_m;
    // 1 mm of margin over the reach: the interaction test uses a softened distance, so no pair
    // it accepts is farther apart than the reach.
    const double cell = std::max(reach, 0.0) + 1e-3;
    cx_.resize(n);
    cy_.resize(n);
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = value(s[i].p_m.x()), y = value(s[i].p_m.y());
      if (i == 0 || x < x0) x0 = x;
      if (i == 0 || y < y0) y0 = y;
      if (i == 0 || x > x1) x1 = x;
      if (i == 0 || y > y1) y1 = y;
    }
    // Agents far apart (a sparse crowd over a large area) would make the cell table huge, and a
    // non-finite position has no cell: then every agent is every agent's candidate (the plain
    // pair loop, same result).
    const double cols = (x1 - x0) / cell + 1.0, rows = (y1 - y0) / cell + 1.0;
    if (!(cell > 0.0) || !std::isfinite(cols) || !std::isfinite(rows) ||
        cols * rows > 16.0 * static_cast<double>(n) + 1024.0) {
      all_ = true;
      all_index_.resize(n);
      for (std::size_t i = 0; i < n; ++i) all_index_[i] = static_cast<std::uint32_t>(i);
      return;
    }
    long w = 1, h = 1;
    for (std::size_t i = 0; i < n; ++i) {
      cx_[i] = static_cast<long>(std::floor((value(s[i].p_m.x()) - x0) / cell));
      cy_[i] = static_cast<long>(std::floor((value(s[i].p_m.y()) - y0) / cell));
      w = std::max(w, cx_[i] + 1);
      h = std::max(h, cy_[i] + 1);
    }
    all_ = false;
    // Counting sort of the agents by cell (increasing index within a cell).
    const std::size_t cells = static_cast<std::size_t>(w * h);
    start_.assign(cells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++start_[static_cast<std::size_t>(cy_[i] * w + cx_[i]) + 1];
    for (std::size_t k = 0; k < cells; ++k) start_[k + 1] += start_[k];
    by_cell_.resize(n);
    fill_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      by_cell_[fill_[static_cast<std::size_t>(cy_[i] * w + cx_[i])]++] =
          static_cast<std::uint32_t>(i);
    }
    offsets_.assign(n + 1, 0);
    index_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t first = index_.size();
      for (long gy = std::max(0L, cy_[i] - 1); gy <= std::min(h - 1, cy_[i] + 1); ++gy) {
        for (long gx = std::max(0L, cx_[i] - 1); gx <= std::min(w - 1, cx_[i] + 1); ++gx) {
          const std::size_t k = static_cast<std::size_t>(gy * w + gx);
          index_.insert(index_.end(), by_cell_.begin() + start_[k],
                        by_cell_.begin() + start_[k + 1]);
        }
      }
      std::sort(index_.begin() + first, index_.end());
      offsets_[i + 1] = index_.size();
    }
  }
  const std::uint32_t* of(std::size_t i) const {
    return all_ ? all_index_.data() : index_.data() + offsets_[i];
  }
  std::size_t count(std::size_t i) const {
    return all_ ? all_index_.size() : offsets_[i + 1] - offsets_[i];
  }

 private:
  bool all_ = false;
  std::vector<long> cx_, cy_;
  std::vector<std::size_t> start_, fill_, offsets_;
  std::vector<std::uint32_t> by_cell_, index_, all_index_;
};

/// Point-in-polygon test (even-odd rule) on values.
bool insideOutline(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& p);

/// Signed distance from p to an obstacle (negative inside) and the unit normal pointing from the
/// obstacle to p; differentiable in p (exact for every kind, like core::closestPoint).
template <typename T>
void obstacleDistance(const SfmObstacle& o, const Vec2<T>& p, T* distance_m, Vec2<T>* normal) {
  using std::sqrt;
  auto on_segment = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) -> Vec2<T> {
    const Eigen::Vector2d ab = b - a;
    const double l2 = ab.squaredNorm();
    if (!(l2 > 0.0)) return a.cast<T>();
    T t = ((p - a.cast<T>()).dot(ab.cast<T>())) / T(l2);
    if (value(t) < 0.0) t = T(0.0);
    if (value(t) > 1.0) t = T(1.0);
    return a.cast<T>() + t * ab.cast<T>();
  };
  switch (o.kind) {
    case SfmObstacle::Kind::kDisc: {
      const Vec2<T> d = p - o.center_m.cast<T>();
      const T r = sqrt(d.squaredNorm() + T(kDistanceEpsSq));
      *distance_m = r - T(o.radius_m);
      *normal = d / r;
      return;
    }
    case SfmObstacle::Kind::kSegment: {
      const Vec2<T> c = on_segment(o.a_m, o.b_m);
      const Vec2<T> d = p - c;
      const T r = sqrt(d.squaredNorm() + T(kDistanceEpsSq));
      *distance_m = r - T(o.half_thickness_m);
      *normal = d / r;
      return;
    }
    case SfmObstacle::Kind::kOutline: {
      const Eigen::Vector2d pv(value(p.x()), value(p.y()));
      const auto& v = o.outline_m;
      std::size_t best = 0;
      double best_d2 = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
        const Eigen::Vector2d ab = v[i] - v[j];
        const double l2 = ab.squaredNorm();
        double t = l2 > 0 ? (pv - v[j]).dot(ab) / l2 : 0.0;
        t = t < 0 ? 0 : (t > 1 ? 1 : t);
        const double d2 = (v[j] + t * ab - pv).squaredNorm();
        if (d2 < best_d2) best_d2 = d2, best = i;
      }
      const std::size_t prev = best == 0 ? v.size() - 1 : best - 1;
      const Vec2<T> c = on_segment(v[prev], v[best]);
      const Vec2<T> d = p - c;
      const T r = sqrt(d.squaredNorm() + T(kDistanceEpsSq));
      if (insideOutline(v, pv)) {
        *distance_m = -r;
        *normal = -d / r;
      } else {
        *distance_m = r;
        *normal = d / r;
      }
      return;
    }
  }
}

}  // namespace detail

/// The acceleration of agent i (m/s^2) in the configuration `states` (one per agent):
///   a_i = (v0_i e_i - v_i) / tau
///       + sum_j A exp((r_ij - d_ij) / B) w_ij n_ij,  w_ij = lambda + (1 - lambda)(1 + cos
///       phi_ij)/2
///       + sum_o A_o exp((r_i - d_io) / B_o) n_io,
/// with e_i the softened unit vector to the goal, n_ij the unit vector from j to i, cos phi_ij =
/// -e_i . n_ij (1 for a neighbour straight ahead), d_io the signed distance to the obstacle and
/// n_io its outward normal. Pairs beyond the cutoff, or closer than kSamePersonM (one person
/// annotated twice), do not interact. A standing agent's
/// acceleration is zero (it does not move).
///
/// `candidates`, when given, lists in increasing order the agents j that may interact with i
/// (a superset of those within the cutoff, e.g. from detail::PairCandidates); the others are
/// skipped untested. The sum runs over the same j in the same order either way, so the result
/// is bit-identical.
template <typename T>
Vec2<T> socialForceAcceleration(const SocialForceParams& params, const SfmCoefficients<T>& c,
                                const std::vector<SfmAgent>& agents,
                                const std::vector<SfmObstacle>& obstacles,
                                const std::vector<SfmState<T>>& states, std::size_t i,
                                const std::uint32_t* candidates = nullptr,
                                std::size_t n_candidates = 0) {
  using std::exp;
  using std::sqrt;
  const SfmAgent& agent = agents[i];
  if (agent.standing) return Vec2<T>::Zero();
  const SfmState<T>& s = states[i];
  const Vec2<T> to_goal = agent.goal_m.cast<T>() - s.p_m;
  const T soft = T(params.goal_softening_m * params.goal_softening_m);
  const Vec2<T> e = to_goal / sqrt(to_goal.squaredNorm() + soft);
  Vec2<T> acc = (T(agent.desired_speed_mps) * e - s.v_mps) / c.relaxation_time_s;
  const double r_ij = 2.0 * params.agent_radius_m;
  const double range = detail::value(c.repulsion_range_m);
  const Eigen::Vector2d p_i(detail::value(s.p_m.x()), detail::value(s.p_m.y()));
  const std::size_t n_pairs = candidates ? n_candidates : states.size();
  for (std::size_t q = 0; q < n_pairs; ++q) {
    const std::size_t j = candidates ? candidates[q] : q;
    if (j == i) continue;
    const Eigen::Vector2d p_j(detail::value(states[j].p_m.x()), detail::value(states[j].p_m.y()));
    if (!detail::agentsInteract(params, range, p_i, p_j)) continue;
    if ((p_i - p_j).squaredNorm() < detail::kSamePersonM * detail::kSamePersonM) continue;
    const Vec2<T> diff = s.p_m - states[j].p_m;
    const T d = sqrt(diff.squaredNorm() + T(detail::kDistanceEpsSq));
    const bool overlapping = !agent.overlapping_ids.empty() &&
                             std::find(agent.overlapping_ids.begin(), agent.overlapping_ids.end(),
                                       agents[j].id) != agent.overlapping_ids.end();
    const Vec2<T> n = overlapping ? detail::pairDirection(diff, d) : Vec2<T>(diff / d);
    const T cos_phi = -e.dot(n);
    const T w = c.anisotropy + (T(1.0) - c.anisotropy) * (T(1.0) + cos_phi) * T(0.5);
    acc += c.repulsion_mps2 * exp((T(r_ij) - d) / c.repulsion_range_m) * w * n;
  }
  for (const auto& o : obstacles) {
    T d;
    Vec2<T> n;
    detail::obstacleDistance(o, s.p_m, &d, &n);
    if ((detail::value(d) - params.agent_radius_m) / params.obstacle_range_m >
        params.cutoff_ranges) {
      continue;
    }
    acc += T(params.obstacle_repulsion_mps2) *
           exp((T(params.agent_radius_m) - d) / T(params.obstacle_range_m)) * n;
  }
  return acc;
}

/// Semi-implicit Euler over h_s for one agent: v += h a, speed capped at max_speed_factor times
/// the desired speed, then p += h v. A standing agent keeps its position and zero velocity.
template <typename T>
void integrateSocialForce(const SocialForceParams& params, const SfmAgent& agent,
                          const Vec2<T>& acc, double h_s, SfmState<T>* s) {
  using std::sqrt;
  if (agent.standing) {
    s->v_mps.setZero();
    return;
  }
  Vec2<T> v = s->v_mps + T(h_s) * acc;
  const double v_max = params.max_speed_factor * agent.desired_speed_mps;
  const T speed2 = v.squaredNorm();
  if (detail::value(speed2) > v_max * v_max) v *= T(v_max) / sqrt(speed2);
  s->v_mps = v;
  s->p_m += T(h_s) * v;
}

/// One sub-step of h_s for every agent: all accelerations from the configuration at the start of
/// the sub-step, then every agent integrated.
///
/// From detail::kGridFromAgents agents on, each agent's possible partners come from a uniform
/// grid of cells as wide as the interaction reach (detail::PairCandidates): the pair tests then
/// grow with the agents times their neighbours instead of the square of the crowd, with
/// bit-identical results.
template <typename T>
void socialForceSubstep(const SocialForceParams& params, const SfmCoefficients<T>& c,
                        const std::vector<SfmAgent>& agents,
                        const std::vector<SfmObstacle>& obstacles, double h_s,
                        std::vector<SfmState<T>>* states) {
  std::vector<Vec2<T>> acc(states->size());
  if (states->size() >= detail::kGridFromAgents) {
    thread_local detail::PairCandidates grid;
    grid.build(params, detail::value(c.repulsion_range_m), *states);
    for (std::size_t i = 0; i < states->size(); ++i) {
      acc[i] = socialForceAcceleration(params, c, agents, obstacles, *states, i, grid.of(i),
                                       grid.count(i));
    }
  } else {
    for (std::size_t i = 0; i < states->size(); ++i) {
      acc[i] = socialForceAcceleration(params, c, agents, obstacles, *states, i);
    }
  }
  for (std::size_t i = 0; i < states->size(); ++i) {
    integrateSocialForce(params, agents[i], acc[i], h_s, &(*states)[i]);
  }
}

/// The SFM transition x_{t+1} = T(x_t) over one prediction step of dt_s: params.substeps
/// sub-steps of dt_s / substeps. States are updated in place, one per agent.
template <typename T>
void socialForceStep(const SocialForceParams& params, const SfmCoefficients<T>& c,
                     const std::vector<SfmAgent>& agents, const std::vector<SfmObstacle>& obstacles,
                     double dt_s, std::vector<SfmState<T>>* states) {
  const double h = dt_s / params.substeps;
  for (int k = 0; k < params.substeps; ++k) {
    socialForceSubstep(params, c, agents, obstacles, h, states);
  }
}

}  // namespace covnav::prediction
