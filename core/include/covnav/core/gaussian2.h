#pragma once

#include <Eigen/Core>

namespace covnav::core {

/// A bivariate Gaussian in the world frame: mean in metres, covariance in square metres.
/// Invariant (checked by the constructor): finite mean, symmetric positive-definite covariance.
/// A value type: 48 bytes, cheap to copy.
class Gaussian2 final {
 public:
  /// Throws covnav::Error when the mean is not finite or the covariance is not SPD
  /// (asymmetric by more than 1e-9 relative, non-finite, or with an eigenvalue <= 0).
  Gaussian2(const Eigen::Vector2d& mean_m, const Eigen::Matrix2d& cov_m2);

  /// From standard deviations (m) and correlation coefficient rho in (-1, 1).
  static Gaussian2 fromSigmaRho(const Eigen::Vector2d& mean_m, double sigma_x_m, double sigma_y_m,
                                double rho);

  const Eigen::Vector2d& mean() const { return mean_; }
  const Eigen::Matrix2d& cov() const { return cov_; }

  /// Squared Mahalanobis distance of a world point (dimensionless).
  double mahalanobisSq(const Eigen::Vector2d& p_world) const;
  /// Log density at a world point (log of 1/m^2).
  double logPdf(const Eigen::Vector2d& p_world) const;
  /// sqrt(det(Sigma)) in m^2: the sharpness of the distribution (area of the 1-sigma ellipse / pi).
  double sqrtDet() const;
  /// Determinant of the covariance (m^4).
  double det() const;

 private:
  Eigen::Vector2d mean_;
  Eigen::Matrix2d cov_;
};

/// Returns an empty string when cov is SPD and finite, else a description of what is wrong.
std::string checkSpd(const Eigen::Matrix2d& cov);

}  // namespace covnav::core
