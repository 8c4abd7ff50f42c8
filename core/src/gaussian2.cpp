#include "covnav/core/gaussian2.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>

#include "covnav/core/error.h"

namespace covnav::core {

std::string checkSpd(const Eigen::Matrix2d& cov) {
  // The stream only on the failure paths: this runs for every predicted step.
  if (!cov.allFinite()) {
    std::ostringstream os;
    os << "covariance has a non-finite entry [" << cov(0, 0) << ", " << cov(0, 1) << "; "
       << cov(1, 0) << ", " << cov(1, 1) << "]";
    return os.str();
  }
  const double scale = std::max({std::abs(cov(0, 0)), std::abs(cov(1, 1)), 1e-300});
  if (std::abs(cov(0, 1) - cov(1, 0)) > 1e-9 * scale) {
    std::ostringstream os;
    os << "covariance is not symmetric (off-diagonals " << cov(0, 1) << " and " << cov(1, 0) << ")";
    return os.str();
  }
  const double a = cov(0, 0), b = 0.5 * (cov(0, 1) + cov(1, 0)), c = cov(1, 1);
  const double det = a * c - b * b;
  if (!(a > 0.0) || !(c > 0.0) || !(det > 0.0)) {
    std::ostringstream os;
    os << "covariance is not positive definite (sxx " << a << ", sxy " << b << ", syy " << c
       << ", det " << det << ")";
    return os.str();
  }
  return {};
}

Gaussian2::Gaussian2(const Eigen::Vector2d& mean_m, const Eigen::Matrix2d& cov_m2)
    : mean_(mean_m), cov_(cov_m2) {
  if (!mean_.allFinite()) {
    std::ostringstream os;
    os << "Gaussian2: mean is not finite (" << mean_.x() << ", " << mean_.y() << ")";
    throw Error(os.str());
  }
  const std::string problem = checkSpd(cov_);
  if (!problem.empty()) throw Error("Gaussian2: " + problem);
  const double off = 0.5 * (cov_(0, 1) + cov_(1, 0));
  cov_(0, 1) = cov_(1, 0) = off;
}

Gaussian2 Gaussian2::fromSigmaRho(const Eigen::Vector2d& mean_m, double sigma_x_m, double sigma_y_m,
                                  double rho) {
  if (!(sigma_x_m > 0.0) || !(sigma_y_m > 0.0) || !std::isfinite(sigma_x_m) ||
      !std::isfinite(sigma_y_m) || !(std::abs(rho) < 1.0)) {
    std::ostringstream os;
    os << "Gaussian2::fromSigmaRho: need sigma > 0 and |rho| < 1, got sigma_x " << sigma_x_m
       << ", sigma_y " << sigma_y_m << ", rho " << rho;
    throw Error(os.str());
  }
  Eigen::Matrix2d cov;
  const double sxy = rho * sigma_x_m * sigma_y_m;
  cov << sigma_x_m * sigma_x_m, sxy, sxy, sigma_y_m * sigma_y_m;
  return Gaussian2(mean_m, cov);
}

double Gaussian2::det() const { return cov_(0, 0) * cov_(1, 1) - cov_(0, 1) * cov_(1, 0); }

double Gaussian2::sqrtDet() const { return std::sqrt(det()); }

double Gaussian2::mahalanobisSq(const Eigen::Vector2d& p_world) const {
  const Eigen::Vector2d d = p_world - mean_;
  const double a = cov_(0, 0), b = cov_(0, 1), c = cov_(1, 1);
  // Inverse of [[a, b], [b, c]] is [[c, -b], [-b, a]] / det.
  return (c * d.x() * d.x() - 2.0 * b * d.x() * d.y() + a * d.y() * d.y()) / det();
}

double Gaussian2::logPdf(const Eigen::Vector2d& p_world) const {
  constexpr double kLog2Pi = 1.8378770664093453;
  return -0.5 * mahalanobisSq(p_world) - 0.5 * std::log(det()) - kLog2Pi;
}

}  // namespace covnav::core
