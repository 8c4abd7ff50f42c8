#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "covnav/collision/static_world.h"

namespace covnav::collision {

namespace detail {
/// The value part of a scalar: itself for double, `.a` for a Ceres Jet (any type with a member
/// `a`), recursively, so the field can pick its grid cell from a Jet without depending on Ceres.
inline double scalarPart(double x) { return x; }
template <typename J>
double scalarPart(const J& jet) {
  return scalarPart(jet.a);
}
}  // namespace detail

/// Configuration of DistanceField::fromWorld().
struct DistanceFieldOptions {
  double resolution_m = 0.05;  ///< grid spacing
  double margin_m = 2.0;       ///< added around the world's obstacles on every side
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// The signed distance of a StaticWorld sampled on a regular grid and interpolated with bicubic
/// Catmull-Rom splines (cubic convolution, Keys, "Cubic convolution interpolation for digital
/// image processing", IEEE TASSP 1981): continuous with a continuous gradient, so an optimizer can
/// use it where FCL distances are not differentiable. value() is templated: with Ceres Jets it
/// returns exact derivatives of the interpolant. Points outside the grid are clamped onto its
/// border (value and gradient of the border point, gradient component across the border zero).
/// Immutable after construction, thread-safe. Metres, world frame.
class DistanceField final {
 public:
  /// Samples `world` on the grid from lo_m to hi_m (inclusive, at least 2x2 nodes). Throws
  /// covnav::Error for a non-positive resolution or an empty or inverted box.
  DistanceField(const StaticWorld& world, const Eigen::Vector2d& lo_m, const Eigen::Vector2d& hi_m,
                double resolution_m);
  /// Covers the world's bounding box plus options.margin_m (a 1 m box around the origin for an
  /// empty world, whose distance is +infinity everywhere and clamped to 1e6 m here).
  static DistanceField fromWorld(const StaticWorld& world,
                                 const DistanceFieldOptions& options = {});

  /// Interpolated signed distance at (x, y); T is double or a Ceres Jet.
  template <typename T>
  T value(const T& x, const T& y) const;
  /// The same with the analytic gradient (may be null).
  double value(const Eigen::Vector2d& p_world, Eigen::Vector2d* gradient = nullptr) const;

  /// World position of grid node (0, 0), metres.
  const Eigen::Vector2d& lo() const { return lo_; }
  /// Grid spacing, metres.
  double resolution() const { return resolution_; }
  /// Number of grid nodes along x.
  int cols() const { return cols_; }
  /// Number of grid nodes along y.
  int rows() const { return rows_; }
  /// The sampled value at grid node (i, j), x = lo.x + i * resolution.
  double node(int i, int j) const { return data_[static_cast<std::size_t>(j) * cols_ + i]; }

 private:
  template <typename T>
  static void weights(const T& t, T w[4]);
  double clampedNode(int i, int j) const {
    return node(std::clamp(i, 0, cols_ - 1), std::clamp(j, 0, rows_ - 1));
  }
  /// The cell index and the local coordinate's origin for one axis.
  template <typename T>
  void locate(const T& v, double lo, int cells, int* index, T* t) const;

  Eigen::Vector2d lo_;
  double resolution_;
  int cols_, rows_;
  std::vector<double> data_;
};

// ---- template implementation ---------------------------------------------------------------

template <typename T>
void DistanceField::weights(const T& t, T w[4]) {
  // Catmull-Rom (Keys a = -1/2) weights of the nodes at -1, 0, 1, 2.
  const T t2 = t * t, t3 = t2 * t;
  w[0] = T(0.5) * (-t3 + T(2.0) * t2 - t);
  w[1] = T(0.5) * (T(3.0) * t3 - T(5.0) * t2 + T(2.0));
  w[2] = T(0.5) * (T(-3.0) * t3 + T(4.0) * t2 + t);
  w[3] = T(0.5) * (t3 - t2);
}

template <typename T>
void DistanceField::locate(const T& v, double lo, int cells, int* index, T* t) const {
  const double u = (detail::scalarPart(v) - lo) / resolution_;
  if (!(u > 0.0)) {  // below the grid (or NaN): clamp, no derivative across the border
    *index = 0;
    *t = T(0.0);
  } else if (u >= cells) {
    *index = cells - 1;
    *t = T(1.0);
  } else {
    *index = std::min(static_cast<int>(u), cells - 1);
    *t = (v - T(lo + *index * resolution_)) / T(resolution_);
  }
}

template <typename T>
T DistanceField::value(const T& x, const T& y) const {
  int i, j;
  T tx, ty;
  locate(x, lo_.x(), cols_ - 1, &i, &tx);
  locate(y, lo_.y(), rows_ - 1, &j, &ty);
  T wx[4], wy[4];
  weights(tx, wx);
  weights(ty, wy);
  T out = T(0.0);
  for (int b = 0; b < 4; ++b) {
    T row = T(0.0);
    for (int a = 0; a < 4; ++a) row += wx[a] * clampedNode(i - 1 + a, j - 1 + b);
    out += wy[b] * row;
  }
  return out;
}

}  // namespace covnav::collision
