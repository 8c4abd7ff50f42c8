#include "covnav/planner/appearance_map.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::planner {

AppearanceMap::AppearanceMap(const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                             double cell_m)
    : lo_(lo_m), cell_m_(cell_m) {
  if (!lo_m.allFinite() || !hi_m.allFinite() || !(hi_m.x() > lo_m.x()) || !(hi_m.y() > lo_m.y()))
    throw Error("appearance map: the bounds must be a finite, non-empty box");
  if (!(cell_m > 0.0 && cell_m <= 10.0))
    throw Error("appearance map: the cell size must be in (0, 10] m");
  nx_ = std::max(1, static_cast<int>(std::ceil((hi_m.x() - lo_m.x()) / cell_m)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi_m.y() - lo_m.y()) / cell_m)));
  if (static_cast<double>(nx_) * ny_ > 4e6)
    throw Error("appearance map: more than 4e6 cells (a larger cell size is needed)");
  counts_.assign(static_cast<std::size_t>(nx_) * ny_, 0.0);
}

void AppearanceMap::add(const std::vector<Eigen::Vector2d>& points_m) {
  if (nx_ == 0 || points_m.empty()) return;
  for (const auto& p : points_m) {
    if (!p.allFinite()) continue;
    const int i = static_cast<int>(std::floor((p.x() - lo_.x()) / cell_m_));
    const int j = static_cast<int>(std::floor((p.y() - lo_.y()) / cell_m_));
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
    counts_[static_cast<std::size_t>(j) * nx_ + i] += 1.0;
    ++count_;
  }
  // The summed-area table, rebuilt once per call.
  table_.assign(static_cast<std::size_t>(nx_ + 1) * (ny_ + 1), 0.0);
  for (int j = 0; j < ny_; ++j) {
    double row = 0.0;
    for (int i = 0; i < nx_; ++i) {
      row += counts_[static_cast<std::size_t>(j) * nx_ + i];
      table_[static_cast<std::size_t>(j + 1) * (nx_ + 1) + i + 1] =
          table_[static_cast<std::size_t>(j) * (nx_ + 1) + i + 1] + row;
    }
  }
}

void AppearanceMap::setWatchedSpan(double seconds) {
  span_s_ = std::isfinite(seconds) ? std::max(0.0, seconds) : 0.0;
}

double AppearanceMap::rate(const Eigen::Vector2d& p_m, double radius_m) const {
  if (empty() || !p_m.allFinite() || !(radius_m > 0.0)) return 0.0;
  // Cells whose centres lie within the square [p - r, p + r]: i0 .. i1 - 1.
  auto first = [&](double x, double lo, int n) {
    return std::clamp(static_cast<int>(std::ceil((x - lo) / cell_m_ - 0.5)), 0, n);
  };
  auto past = [&](double x, double lo, int n) {
    return std::clamp(static_cast<int>(std::floor((x - lo) / cell_m_ - 0.5)) + 1, 0, n);
  };
  const int i0 = first(p_m.x() - radius_m, lo_.x(), nx_),
            i1 = past(p_m.x() + radius_m, lo_.x(), nx_);
  const int j0 = first(p_m.y() - radius_m, lo_.y(), ny_),
            j1 = past(p_m.y() + radius_m, lo_.y(), ny_);
  if (i1 <= i0 || j1 <= j0) return 0.0;
  auto at = [&](int i, int j) { return table_[static_cast<std::size_t>(j) * (nx_ + 1) + i]; };
  const double in_square = at(i1, j1) - at(i0, j1) - at(i1, j0) + at(i0, j0);
  return 0.25 * M_PI * in_square / span_s_;
}

std::string AppearanceOptions::validate() const {
  std::ostringstream os;
  if (!(weight_s >= 0.0) || !std::isfinite(weight_s))
    os << "appearance weight must be finite and >= 0, got " << weight_s;
  else if (!(pedestrian_speed_mps >= 0.0 && pedestrian_speed_mps <= 10.0))
    os << "appearance pedestrian speed must be in [0, 10] m/s, got " << pedestrian_speed_mps;
  else if (!(reaction_s >= 0.0 && reaction_s <= 10.0))
    os << "appearance reaction time must be in [0, 10] s, got " << reaction_s;
  return os.str();
}

}  // namespace covnav::planner
