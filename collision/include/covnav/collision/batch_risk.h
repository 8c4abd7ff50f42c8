#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "covnav/core/gaussian2.h"
#include "covnav/core/isa.h"

namespace covnav::collision {

/// Many Gaussians (pedestrians, or one pedestrian at many instants) as structure-of-arrays plain
/// doubles, the layout the vectorised kernels read: means in metres, covariances in square metres,
/// world frame. Every element is a valid Gaussian (finite mean, SPD covariance): add() checks it.
/// A value type; reuse one (clear() keeps the capacity) to pack without allocating.
class GaussianBatch final {
 public:
  GaussianBatch() = default;
  /// Packs a vector of Gaussians (already valid: no checks).
  explicit GaussianBatch(const std::vector<core::Gaussian2>& gaussians);

  /// Appends one Gaussian (already valid: no checks).
  void add(const core::Gaussian2& g);
  /// Appends mean (x, y) and covariance [[xx, xy], [xy, yy]]; throws covnav::Error when the mean
  /// is not finite or the covariance is not SPD (the message names the element's index).
  void add(double mean_x, double mean_y, double cov_xx, double cov_xy, double cov_yy);
  void clear();
  void reserve(std::size_t n);
  std::size_t size() const { return mean_x_.size(); }
  bool empty() const { return mean_x_.empty(); }

  const double* meanX() const { return mean_x_.data(); }
  const double* meanY() const { return mean_y_.data(); }
  const double* covXX() const { return cov_xx_.data(); }
  const double* covXY() const { return cov_xy_.data(); }
  const double* covYY() const { return cov_yy_.data(); }

 private:
  std::vector<double> mean_x_, mean_y_, cov_xx_, cov_xy_, cov_yy_;
};

/// Robot discs as structure-of-arrays: centre (x, y) in world metres and radius R (robot radius
/// + pedestrian radius) in metres. Element i is paired with Gaussian i (e.g. the robot's position
/// along a candidate motion at the instants of a prediction).
class DiscBatch final {
 public:
  /// Appends a disc; throws covnav::Error when the centre is not finite or R is negative or not
  /// finite (the message names the element's index).
  void add(const Eigen::Vector2d& p_world, double radius_m);
  void clear();
  void reserve(std::size_t n);
  std::size_t size() const { return x_.size(); }

  const double* x() const { return x_.data(); }
  const double* y() const { return y_.data(); }
  const double* radius() const { return radius_.data(); }

 private:
  std::vector<double> x_, y_, radius_;
};

/// How discProbabilityBatch() computed one answer.
enum class BatchPath : std::uint8_t {
  kTrivial,   ///< R = 0, or P is 0 or 1 in double (far outside, deep inside, beyond 8 sigma)
  kVector,    ///< the vectorised midpoint rule over the ellipse angle (the batch fast path)
  kScalar,    ///< discProbability() for one element (flat limit, extreme covariance ratios)
  kScreened,  ///< an upper bound below BatchRiskOptions::screen_below: the answer is that bound
};

/// Configuration of discProbabilityBatch().
struct BatchRiskOptions {
  /// Which cheap upper bounds screen an element before its exact integral.
  enum class Screening {
    kNone,       ///< every answer is the exact probability
    kHalfPlane,  ///< the half-plane bound (Zhu & Alonso-Mora 2019), the tighter one mostly
    kAnnulus,    ///< the Mahalanobis annulus bound
    kBoth,       ///< the smaller of the two
  };
  Screening screening = Screening::kNone;
  /// With screening: an element whose bound is below this gets the bound as its answer (so the
  /// answer is >= the exact P and < screen_below); the others get the exact P. Choose it below
  /// the smallest probability whose exact value the caller needs, e.g. a per-step limit divided by
  /// the number of pedestrians.
  double screen_below = 1e-4;
  /// Instruction set of the kernels; kAuto is core::activeIsa() (COVNAV_ISA or the CPU).
  core::Isa isa = core::Isa::kAuto;
  /// Empty when usable, else what is wrong.
  std::string validate() const;
};

/// What discProbabilityBatch() did: the path of every answer and the counts.
struct BatchInfo {
  std::vector<BatchPath> paths;  ///< one per element
  std::size_t trivial = 0, vector = 0, scalar = 0, screened = 0;
  core::Isa isa = core::Isa::kAuto;  ///< the instruction set that ran (never kAuto after a call)
};

/// Exact P(|x_i - p| <= R) for every x_i ~ N(mu_i, Sigma_i) of the batch, one robot disc (centre
/// p_world, radius R): out[i], out has g.size() elements. Absolute error below 1e-9 against
/// discProbabilityReference() on the tested cases (1e-6 is the contract), like discProbability();
/// the value of an element depends only on that element and the instruction set, not on its
/// position in the batch, and is bit-identical between calls. Vectorised with run-time
/// instruction-set dispatch; docs/collision.md ("Batch API") has the method and its speed.
/// Thread-safe. Throws covnav::Error for a non-finite p, a negative or non-finite R, options that
/// fail validate(), or an instruction set the CPU lacks.
void discProbabilityBatch(const GaussianBatch& g, const Eigen::Vector2d& p_world, double radius_m,
                          double* out, const BatchRiskOptions& options = {},
                          BatchInfo* info = nullptr);

/// The same with disc i paired with Gaussian i; throws covnav::Error when the sizes differ.
void discProbabilityBatch(const GaussianBatch& g, const DiscBatch& discs, double* out,
                          const BatchRiskOptions& options = {}, BatchInfo* info = nullptr);

/// halfPlaneBound() for every element, vectorised across elements (relative difference from the
/// scalar function below 1e-12 on pedestrian-like cases, 1e-9 at 1e4:1 anisotropy, where the
/// determinant's rounding differs). Throws like discProbabilityBatch().
void halfPlaneBoundBatch(const GaussianBatch& g, const Eigen::Vector2d& p_world, double radius_m,
                         double* out, core::Isa isa = core::Isa::kAuto);
void halfPlaneBoundBatch(const GaussianBatch& g, const DiscBatch& discs, double* out,
                         core::Isa isa = core::Isa::kAuto);

/// annulusBound() for every element, vectorised across elements. Throws like
/// discProbabilityBatch().
void annulusBoundBatch(const GaussianBatch& g, const Eigen::Vector2d& p_world, double radius_m,
                       double* out, core::Isa isa = core::Isa::kAuto);
void annulusBoundBatch(const GaussianBatch& g, const DiscBatch& discs, double* out,
                       core::Isa isa = core::Isa::kAuto);

}  // namespace covnav::collision
