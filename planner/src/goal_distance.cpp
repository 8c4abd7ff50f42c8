#include "covnav/planner/goal_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace covnav::planner {

namespace {

constexpr float kUnreached = std::numeric_limits<float>::infinity();

}  // namespace

GoalDistance::GoalDistance(const PlanningWorld& world, const Eigen::Vector2d& goal_m,
                           double clearance_m, double cell_m)
    : world_(&world), goal_(goal_m), clearance_m_(clearance_m), cell_m_(cell_m), lo_(world.lo()) {
  const Eigen::Vector2d size = world.hi() - world.lo();
  nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_m_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_m_)));
  const std::size_t n = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  std::vector<char> free(n, 0);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const Eigen::Vector2d c = centre(i, j);
      free[cellIndex(i, j)] = world.inBounds(c) && world.field().value(c) > clearance_m_ ? 1 : 0;
    }
  value_.assign(n, kUnreached);
  parent_.assign(n, -1);
  using Entry = std::pair<float, std::int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  // Seeds: the free cells around the goal, at their straight-line distance.
  const int gi = static_cast<int>(std::floor((goal_.x() - lo_.x()) / cell_m_));
  const int gj = static_cast<int>(std::floor((goal_.y() - lo_.y()) / cell_m_));
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int i = gi + di, j = gj + dj;
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_ || !free[cellIndex(i, j)]) continue;
      const auto v = static_cast<float>((centre(i, j) - goal_).norm());
      value_[cellIndex(i, j)] = v;
      open.push({v, cellIndex(i, j)});
    }
  // King and knight moves.
  static const int kMoves[16][2] = {{1, 0},  {-1, 0},  {0, 1},  {0, -1}, {1, 1},  {1, -1},
                                    {-1, 1}, {-1, -1}, {2, 1},  {2, -1}, {-2, 1}, {-2, -1},
                                    {1, 2},  {1, -2},  {-1, 2}, {-1, -2}};
  while (!open.empty()) {
    const auto [v, id] = open.top();
    open.pop();
    if (v > value_[static_cast<std::size_t>(id)]) continue;
    const int ci = static_cast<int>(id % nx_), cj = static_cast<int>(id / nx_);
    for (const auto& m : kMoves) {
      const int ni = ci + m[0], nj = cj + m[1];
      if (ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_) continue;
      const std::int64_t nid = cellIndex(ni, nj);
      if (!free[static_cast<std::size_t>(nid)]) continue;
      // A knight's move crosses the two cells beside its line, a diagonal one the two corner
      // cells: they must be free too (no corner cutting).
      if (std::abs(m[0]) + std::abs(m[1]) == 3) {
        const int sx = m[0] > 0 ? 1 : -1, sy = m[1] > 0 ? 1 : -1;
        const bool long_x = std::abs(m[0]) == 2;
        const int ai = ci + sx * (long_x ? 1 : 0), aj = cj + sy * (long_x ? 0 : 1);
        const int bi = long_x ? ci + sx : ci + m[0], bj = long_x ? cj + m[1] : cj + sy;
        if (!free[static_cast<std::size_t>(cellIndex(ai, aj))] ||
            !free[static_cast<std::size_t>(cellIndex(bi, bj))])
          continue;
      } else if (m[0] != 0 && m[1] != 0) {
        if (!free[static_cast<std::size_t>(cellIndex(ci + m[0], cj))] ||
            !free[static_cast<std::size_t>(cellIndex(ci, cj + m[1]))])
          continue;
      }
      const auto nv = static_cast<float>(v + cell_m_ * std::hypot(m[0], m[1]));
      if (nv < value_[static_cast<std::size_t>(nid)]) {
        value_[static_cast<std::size_t>(nid)] = nv;
        parent_[static_cast<std::size_t>(nid)] = static_cast<std::int32_t>(id);
        open.push({nv, nid});
      }
    }
  }
}

Eigen::Vector2d GoalDistance::centre(int i, int j) const {
  return lo_ + cell_m_ * Eigen::Vector2d(i + 0.5, j + 0.5);
}

std::int64_t GoalDistance::bestCell(const Eigen::Vector2d& p, double* value) const {
  const double fx = (p.x() - lo_.x()) / cell_m_ - 0.5, fy = (p.y() - lo_.y()) / cell_m_ - 0.5;
  const int i0 = static_cast<int>(std::floor(fx)), j0 = static_cast<int>(std::floor(fy));
  std::int64_t best = -1;
  double best_v = std::numeric_limits<double>::infinity();
  // The reachable cell of least (value + distance) among i0 + [lo, hi] x j0 + [lo, hi].
  auto scan = [&](int lo, int hi) {
    for (int j = std::max(0, j0 + lo); j <= std::min(ny_ - 1, j0 + hi); ++j)
      for (int i = std::max(0, i0 + lo); i <= std::min(nx_ - 1, i0 + hi); ++i) {
        const float v = value_[static_cast<std::size_t>(cellIndex(i, j))];
        if (!(v < kUnreached)) continue;
        const double total = v + (p - centre(i, j)).norm();
        if (total < best_v) {
          best_v = total;
          best = cellIndex(i, j);
        }
      }
  };
  // The 2 x 2 centres around p (its cell and the neighbours on p's side of each centre line);
  // nearer a wall than the cells' clearance (the robot may be, down to its radius), the
  // reachable cells within half a metre, so that no hole in the field sits beside a wall.
  scan(0, 1);
  if (best < 0) {
    const int reach = static_cast<int>(std::ceil(0.5 / cell_m_));
    scan(-reach, reach + 1);
  }
  if (value != nullptr) *value = best_v;
  return best;
}

double GoalDistance::metres(const Eigen::Vector2d& p) const {
  const double straight = (p - goal_).norm();
  double v = 0.0;
  if (bestCell(p, &v) < 0) return straight;
  return std::max(straight, v);
}

bool GoalDistance::reachable(const Eigen::Vector2d& p) const { return bestCell(p, nullptr) >= 0; }

bool GoalDistance::clearSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * cell_m_))));
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(k) / n);
    if (!world_->inBounds(q) || world_->field().value(q) <= clearance_m_) return false;
  }
  return true;
}

Eigen::Vector2d GoalDistance::lookahead(const Eigen::Vector2d& p, double ahead_m) const {
  const std::int64_t start = bestCell(p, nullptr);
  if (start < 0) return goal_;
  std::int64_t id = start;
  // The chain of cells towards the goal, up to ahead_m from p.
  std::vector<Eigen::Vector2d> chain;
  while (id >= 0) {
    const Eigen::Vector2d c = centre(static_cast<int>(id % nx_), static_cast<int>(id / nx_));
    if ((c - p).norm() > ahead_m) break;
    chain.push_back(c);
    id = parent_[static_cast<std::size_t>(id)];
  }
  if (id < 0 && (goal_ - p).norm() <= ahead_m) chain.push_back(goal_);
  if (chain.empty()) return centre(static_cast<int>(start % nx_), static_cast<int>(start / nx_));
  // The farthest point of the chain in clear sight of p (the chain is clear, so its first
  // cell nearly always is).
  for (std::size_t k = chain.size(); k-- > 1;)
    if (clearSegment(p, chain[k])) return chain[k];
  return chain.front();
}

bool GoalDistance::builtFor(const PlanningWorld& world, const Eigen::Vector2d& goal_m,
                            double clearance_m) const {
  return &world == world_ && goal_m == goal_ && clearance_m == clearance_m_;
}

}  // namespace covnav::planner
