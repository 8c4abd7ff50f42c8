#pragma once

// Ceres cost functors for risk-aware trajectory optimization. Each functor has a templated
// operator() so ceres::AutoDiffCostFunction gives exact Jacobians, and a static Create() that
// returns a new ceres::CostFunction: a documented hand-off, the ceres::Problem that receives it
// takes ownership. The parameter block is the robot position (x, y) in metres, world frame.
// Needs Ceres (target Ceres::ceres, linked publicly by covnav::collision in the build tree).

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <string>

#include "covnav/collision/distance_field.h"
#include "covnav/core/error.h"
#include "covnav/core/gaussian2.h"

namespace covnav::collision {

/// Shape of the smooth hinges below: residual = sqrt(weight) * softplus(sharpness * z) /
/// sharpness, which is ~0 for z << 0 and ~sqrt(weight) z for z >> 0.
struct HingeOptions {
  double weight = 1.0;     ///< w: the residual scales with sqrt(w), the cost with w
  double sharpness = 4.0;  ///< k: width of the smooth corner, 1/k in units of the argument
  /// Empty when usable, else what is wrong.
  std::string validate() const {
    std::ostringstream os;
    if (!(weight > 0.0) || !std::isfinite(weight))
      os << "weight must be > 0, got " << weight;
    else if (!(sharpness > 0.0) || !std::isfinite(sharpness))
      os << "sharpness must be > 0, got " << sharpness;
    return os.str();
  }
};

/// log(1 + exp(z)) without overflow.
template <typename T>
T softplus(const T& z) {
  using std::exp;
  using std::log;
  if (z > T(0.0)) return z + log(T(1.0) + exp(-z));
  return log(T(1.0) + exp(z));
}

/// log Q(z), Q the standard normal upper tail, accurate for any z: log(erfc(z / sqrt 2) / 2)
/// below z = 12 and the asymptotic series of the Mills ratio above (its error is below the first
/// omitted term, 2027025 / z^16 < 2e-11 at z = 12, so the two branches meet within that).
template <typename T>
T logNormalUpperTail(const T& z) {
  using std::erfc;
  using std::log;
  if (z < T(12.0)) return log(T(0.5) * erfc(z * T(0.70710678118654752440)));
  const T r = T(1.0) / (z * z);
  const T s =
      T(1.0) -
      r * (T(1.0) -
           r * (T(3.0) - r * (T(15.0) - r * (T(105.0) - r * (T(945.0) - r * (T(10395.0) -
                                                                             r * T(135135.0)))))));
  return T(-0.5) * z * z - log(z) - T(0.91893853320467274178) + log(s);
}

/// log of the half-plane bound (halfPlaneBound in disc_probability.h) at robot position (px, py):
/// log Q((|c| - R) |c| / sqrt(c' Sigma c)), c = p - mu. |c| is smoothed as sqrt(c.c + 1e-12) so
/// the value stays differentiable at p = mu.
template <typename T>
T logHalfPlaneBound(const T& px, const T& py, const Eigen::Vector2d& mean,
                    const Eigen::Matrix2d& cov, double radius_m) {
  using std::sqrt;
  const T cx = px - T(mean.x()), cy = py - T(mean.y());
  const T c2 = cx * cx + cy * cy + T(1e-12);
  const T c = sqrt(c2);
  const T csc = T(cov(0, 0)) * cx * cx + T(2.0 * cov(0, 1)) * cx * cy + T(cov(1, 1)) * cy * cy +
                T(1e-12 * cov.trace());
  return logNormalUpperTail((c - T(radius_m)) * c / sqrt(csc));
}

/// Smooth barrier on the Mahalanobis distance d from the robot to a pedestrian distribution whose
/// covariance is inflated by the collision radius, Sigma_R = Sigma + R^2 I (so d = 1 is contact
/// for a certain pedestrian): residual = sqrt(w) softplus(k (d_safe - d)) / k. One residual, one
/// parameter block of size 2.
class MahalanobisBarrierCost final {
 public:
  /// safe_distance: the Mahalanobis distance below which the barrier rises (default 3).
  MahalanobisBarrierCost(const core::Gaussian2& pedestrian, double radius_m,
                         double safe_distance = 3.0, const HingeOptions& options = {})
      : mean_(pedestrian.mean()), d_safe_(safe_distance), options_(options) {
    std::string problem = options.validate();
    if (problem.empty() && (!(radius_m >= 0.0) || !std::isfinite(radius_m))) {
      problem = "radius must be finite and >= 0";
    }
    if (problem.empty() && (!(safe_distance > 0.0) || !std::isfinite(safe_distance))) {
      problem = "safe_distance must be finite and > 0";
    }
    if (!problem.empty()) throw Error("MahalanobisBarrierCost: " + problem);
    const Eigen::Matrix2d inflated =
        pedestrian.cov() + radius_m * radius_m * Eigen::Matrix2d::Identity();
    info_ = inflated.inverse();
  }

  template <typename T>
  bool operator()(const T* const p_robot, T* residual) const {
    using std::sqrt;
    const T dx = p_robot[0] - T(mean_.x()), dy = p_robot[1] - T(mean_.y());
    const T q =
        T(info_(0, 0)) * dx * dx + T(2.0 * info_(0, 1)) * dx * dy + T(info_(1, 1)) * dy * dy;
    const T d = sqrt(q + T(1e-12));
    const T k(options_.sharpness);
    residual[0] = T(sqrt(options_.weight)) * softplus(k * (T(d_safe_) - d)) / k;
    return true;
  }

  /// A new autodiff cost function; the ceres::Problem it is added to takes ownership.
  static ceres::CostFunction* Create(const core::Gaussian2& pedestrian, double radius_m,
                                     double safe_distance = 3.0, const HingeOptions& options = {}) {
    return new ceres::AutoDiffCostFunction<MahalanobisBarrierCost, 1, 2>(
        new MahalanobisBarrierCost(pedestrian, radius_m, safe_distance, options));
  }

 private:
  Eigen::Vector2d mean_;
  Eigen::Matrix2d info_;
  double d_safe_;
  HingeOptions options_;
};

/// Smooth hinge on the log of the half-plane collision-probability bound (CC-MPC, Zhu and
/// Alonso-Mora 2019): residual = sqrt(w) softplus(k (log P_bound(p) - log max_probability)) / k,
/// ~0 while the bound is below max_probability. One residual, one parameter block of size 2.
class LogRiskCost final {
 public:
  LogRiskCost(const core::Gaussian2& pedestrian, double radius_m, double max_probability,
              const HingeOptions& options = {})
      : mean_(pedestrian.mean()), cov_(pedestrian.cov()), radius_(radius_m), options_(options) {
    std::string problem = options.validate();
    if (problem.empty() && (!(radius_m >= 0.0) || !std::isfinite(radius_m))) {
      problem = "radius must be finite and >= 0";
    }
    if (problem.empty() && !(max_probability > 0.0 && max_probability < 1.0)) {
      problem = "max_probability must be in (0, 1)";
    }
    if (!problem.empty()) throw Error("LogRiskCost: " + problem);
    log_max_ = std::log(max_probability);
  }

  template <typename T>
  bool operator()(const T* const p_robot, T* residual) const {
    using std::sqrt;
    const T log_p = logHalfPlaneBound(p_robot[0], p_robot[1], mean_, cov_, radius_);
    const T k(options_.sharpness);
    residual[0] = T(sqrt(options_.weight)) * softplus(k * (log_p - T(log_max_))) / k;
    return true;
  }

  /// A new autodiff cost function; the ceres::Problem it is added to takes ownership.
  static ceres::CostFunction* Create(const core::Gaussian2& pedestrian, double radius_m,
                                     double max_probability, const HingeOptions& options = {}) {
    return new ceres::AutoDiffCostFunction<LogRiskCost, 1, 2>(
        new LogRiskCost(pedestrian, radius_m, max_probability, options));
  }

 private:
  Eigen::Vector2d mean_;
  Eigen::Matrix2d cov_;
  double radius_;
  double log_max_ = 0.0;
  HingeOptions options_;
};

/// Smooth hinge on the static clearance from the distance field: residual =
/// sqrt(w) softplus(k (safe_clearance + robot radius - d(p))) / k. The field must outlive the
/// cost function. One residual, one parameter block of size 2.
class StaticClearanceCost final {
 public:
  StaticClearanceCost(const DistanceField* field, double robot_radius_m, double safe_clearance_m,
                      const HingeOptions& options = {})
      : field_(field), threshold_(robot_radius_m + safe_clearance_m), options_(options) {
    std::string problem = options.validate();
    if (problem.empty() && field == nullptr) problem = "field is null";
    if (problem.empty() && !std::isfinite(threshold_))
      problem = "radius and clearance must be finite";
    if (!problem.empty()) throw Error("StaticClearanceCost: " + problem);
  }

  template <typename T>
  bool operator()(const T* const p_robot, T* residual) const {
    using std::sqrt;
    const T d = field_->value(p_robot[0], p_robot[1]);
    const T k(options_.sharpness);
    residual[0] = T(sqrt(options_.weight)) * softplus(k * (T(threshold_) - d)) / k;
    return true;
  }

  /// A new autodiff cost function; the ceres::Problem it is added to takes ownership.
  static ceres::CostFunction* Create(const DistanceField* field, double robot_radius_m,
                                     double safe_clearance_m, const HingeOptions& options = {}) {
    return new ceres::AutoDiffCostFunction<StaticClearanceCost, 1, 2>(
        new StaticClearanceCost(field, robot_radius_m, safe_clearance_m, options));
  }

 private:
  const DistanceField* field_;
  double threshold_;
  HingeOptions options_;
};

}  // namespace covnav::collision
