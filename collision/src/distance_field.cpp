#include "covnav/collision/distance_field.h"

#include <sstream>

#include "covnav/core/error.h"

namespace covnav::collision {

namespace {
constexpr double kEmptyWorldDistance = 1e6;
}

std::string DistanceFieldOptions::validate() const {
  std::ostringstream os;
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    os << "resolution_m must be finite and > 0, got " << resolution_m;
  } else if (!(margin_m >= 0.0) || !std::isfinite(margin_m)) {
    os << "margin_m must be finite and >= 0, got " << margin_m;
  }
  return os.str();
}

DistanceField::DistanceField(const StaticWorld& world, const Eigen::Vector2d& lo_m,
                             const Eigen::Vector2d& hi_m, double resolution_m)
    : lo_(lo_m), resolution_(resolution_m) {
  if (!(resolution_m > 0.0) || !std::isfinite(resolution_m)) {
    std::ostringstream os;
    os << "DistanceField: resolution must be finite and > 0 m, got " << resolution_m;
    throw Error(os.str());
  }
  if (!lo_m.allFinite() || !hi_m.allFinite() || !(hi_m.x() > lo_m.x()) || !(hi_m.y() > lo_m.y())) {
    throw Error("DistanceField: the box must be finite with hi > lo on both axes");
  }
  const Eigen::Vector2d extent = (hi_m - lo_m) / resolution_m;
  if (extent.x() * extent.y() > 1e8) {
    throw Error("DistanceField: more than 1e8 grid nodes; use a coarser resolution");
  }
  cols_ = static_cast<int>(std::ceil(extent.x() - 1e-9)) + 1;
  rows_ = static_cast<int>(std::ceil(extent.y() - 1e-9)) + 1;
  data_.resize(static_cast<std::size_t>(cols_) * rows_);
  for (int j = 0; j < rows_; ++j) {
    for (int i = 0; i < cols_; ++i) {
      const Eigen::Vector2d p = lo_ + resolution_ * Eigen::Vector2d(i, j);
      data_[static_cast<std::size_t>(j) * cols_ + i] =
          std::min(world.signedDistance(p), kEmptyWorldDistance);
    }
  }
}

DistanceField DistanceField::fromWorld(const StaticWorld& world,
                                       const DistanceFieldOptions& options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw Error("DistanceField: " + problem);
  Eigen::Vector2d lo(-0.5, -0.5), hi(0.5, 0.5);
  if (world.bounds(&lo, &hi)) {
    lo -= Eigen::Vector2d::Constant(options.margin_m);
    hi += Eigen::Vector2d::Constant(options.margin_m);
  }
  return DistanceField(world, lo, hi, options.resolution_m);
}

double DistanceField::value(const Eigen::Vector2d& p_world, Eigen::Vector2d* gradient) const {
  int i, j;
  double tx, ty;
  locate(p_world.x(), lo_.x(), cols_ - 1, &i, &tx);
  locate(p_world.y(), lo_.y(), rows_ - 1, &j, &ty);
  double wx[4], wy[4];
  weights(tx, wx);
  weights(ty, wy);
  // Derivatives of the Catmull-Rom weights with respect to t.
  auto dweights = [](double t, double d[4]) {
    const double t2 = t * t;
    d[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
    d[1] = 0.5 * (9.0 * t2 - 10.0 * t);
    d[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
    d[3] = 0.5 * (3.0 * t2 - 2.0 * t);
  };
  double dx[4], dy[4];
  dweights(tx, dx);
  dweights(ty, dy);
  // Outside the grid the clamped coordinate does not move with p.
  const double u = (p_world.x() - lo_.x()) / resolution_, v = (p_world.y() - lo_.y()) / resolution_;
  const bool x_in = u > 0.0 && u<cols_ - 1, y_in = v> 0.0 && v < rows_ - 1;
  double f = 0.0, fx = 0.0, fy = 0.0;
  for (int b = 0; b < 4; ++b) {
    double row = 0.0, row_dx = 0.0;
    for (int a = 0; a < 4; ++a) {
      const double n = clampedNode(i - 1 + a, j - 1 + b);
      row += wx[a] * n;
      row_dx += dx[a] * n;
    }
    f += wy[b] * row;
    fx += wy[b] * row_dx;
    fy += dy[b] * row;
  }
  if (gradient) {
    *gradient = Eigen::Vector2d(x_in ? fx / resolution_ : 0.0, y_in ? fy / resolution_ : 0.0);
  }
  return f;
}

}  // namespace covnav::collision
