#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "covnav/core/gaussian_mixture.h"

namespace covnav::prediction {

/// The radial law of a Gaussian scale mixture: covariance multipliers s_j of one base covariance
/// with weights w_j. Under it the squared base Mahalanobis distance d^2 of a truth has the
/// survival function sum_j w_j exp(-d^2 / (2 s_j)), a mixture of exponentials in d^2, so only
/// such laws can be represented (docs/calibration.md).
struct ScaleMixtureLaw {
  std::vector<double> scales;   ///< s_j > 0
  std::vector<double> weights;  ///< w_j >= 0, summing to 1
  /// P(d^2 <= d2) ignoring the sigma floor.
  double cdf(double d2) const;
  /// The d^2 with cdf(d^2) = level (bisection to 1e-12 relative); level in (0, 1).
  double quantileD2(double level) const;
  /// Empty when valid, else what is wrong.
  std::string validate() const;
};

/// The covariance with its eigenvalues raised to at least floor_m^2 (same eigenvectors): no
/// standard deviation below floor_m. floor_m = 0 returns the covariance unchanged.
Eigen::Matrix2d floorCovariance(const Eigen::Matrix2d& cov_m2, double floor_m);

/// The scale mixture of a base Gaussian: components N(mean, floorCovariance(extra_scale * s_j *
/// Sigma, floor_m)) with the law's weights; components of zero weight are left out, and
/// consecutive components the floor makes identical are merged into one (same distribution).
core::GaussianMixture2 scaleMixtureOf(const core::Gaussian2& base, const ScaleMixtureLaw& law,
                                      double floor_m, double extra_scale = 1.0);

/// What fitScaleMixtureWeights reports.
struct ScaleMixtureFit {
  std::vector<double> weights;
  double mean_nll = 0.0;       ///< nats per point at the optimum
  double base_mean_nll = 0.0;  ///< the base Gaussian's (floored) NLL on the same points
  int iterations = 0;
  bool converged = false;
};

/// Maximum-likelihood weights of fixed scales by EM accelerated with SQUAREM (the
/// log-likelihood is concave in the weights, so the fixed point is the global optimum):
/// truths[i] scored under scaleMixtureOf(base[i]). The likelihood uses the floored components,
/// so the weights are exact ML for the mixture the predictor emits. Converged when no weight
/// moves by more than `tolerance` or the log-likelihood by more than 1e-13 relative in one
/// cycle; stops after max_iterations EM steps otherwise.
/// Throws covnav::Error on empty or mismatched input or invalid scales.
ScaleMixtureFit fitScaleMixtureWeights(const std::vector<core::Gaussian2>& base,
                                       const std::vector<Eigen::Vector2d>& truths,
                                       const std::vector<double>& scales, double floor_m,
                                       int max_iterations = 2000, double tolerance = 1e-9);

/// Settings of OnlineScaleMixture.
struct OnlineScaleMixtureOptions {
  /// Dirichlet prior strength lambda in pseudo-points: the offline weights count as lambda
  /// revealed truths.
  double prior_strength = 100.0;
  /// Per revealed truth, the weight of every earlier one is multiplied by this (1 = none; rho
  /// gives an effective memory of about 1 / (1 - rho) truths).
  double forgetting = 1.0;
  /// The most recent truths kept (their component likelihoods, 8 J bytes each); older ones are
  /// forgotten entirely.
  int window = 2000;
  /// SQUAREM-accelerated EM cycles (3 EM steps each) over the kept truths after each update,
  /// warm-started from the last weights.
  int em_iterations = 1;
  /// Share of the prior mean spread uniformly over the scales, so that a scale the offline fit
  /// left at zero weight can still gain weight online.
  double uniform_share = 0.01;
  /// Emitted weights below this are dropped (the planner pays per component), the rest
  /// renormalized; the online statistics keep them.
  double prune_below = 1e-4;
  double floor_m = 0.05;  ///< sigma floor of every component (m)
  /// IncrementalScaleMixture only: kept truths whose responsibilities are recomputed under the
  /// current weights after each new truth (the incremental E-step, O(J) each).
  int revisits = 2;
  std::string validate() const;  ///< empty when valid, else what is wrong
};

/// Online maximum a posteriori weights of a Gaussian scale mixture with fixed scales
/// (docs/calibration.md, "Online scale mixture"). Each revealed truth y of a base Gaussian
/// N(mu, Sigma) is kept as its component likelihoods L_j = N(y; mu, floor(s_j Sigma)), with a
/// weight v that the forgetting factor shrinks at every later truth (at most `window` truths
/// kept). The weights maximise sum_i v_i log sum_j w_j L_ij + sum_j a_j log w_j with the
/// pseudo-counts a_j = lambda w0'_j, w0' = (1 - u) w0 + u / J the offline weights w0 with the
/// uniform share u: EM, w_j = (a_j + sum_i v_i r_ij) / (lambda + sum_i v_i), r_ij the
/// responsibilities, accelerated by SQUAREM, warm-started and run em_iterations cycles per
/// truth (so it converges over the updates; the log-posterior is concave in w). Not thread-safe
/// (OgsmPredictor guards it).
class OnlineScaleMixture final {
 public:
  /// Throws covnav::Error on invalid options or a prior that is not a valid law.
  OnlineScaleMixture(ScaleMixtureLaw prior, const OnlineScaleMixtureOptions& options);
  /// The current law with the weights as emitted (pruned and renormalized).
  const ScaleMixtureLaw& law() const { return law_; }
  /// The current weights before pruning.
  const std::vector<double>& weights() const { return weights_; }
  /// One revealed truth of a base Gaussian. Throws covnav::Error on a non-finite truth.
  void update(const core::Gaussian2& base, const Eigen::Vector2d& truth);
  /// The total weight of the kept truths (their count without forgetting).
  double count() const;
  /// Back to the prior.
  void reset();

 private:
  void iterate();
  void refresh();
  ScaleMixtureLaw prior_;
  OnlineScaleMixtureOptions options_;
  std::vector<double> prior_counts_, weights_;
  std::vector<double> lik_;     ///< ring buffer [window][J], each row scaled to max 1
  std::vector<double> weight_;  ///< ring buffer [window]: v_i
  std::size_t next_ = 0, kept_ = 0;
  ScaleMixtureLaw law_;
};

/// The online MAP weights of OnlineScaleMixture's model (the same prior, forgetting and
/// window) at O(J) cost per revealed truth, J the number of scales: incremental EM (Neal and
/// Hinton 1998) on sufficient statistics. Each kept truth i holds its component likelihoods L_ij
/// and its responsibilities r_ij, computed under the weights when it was last visited; the
/// running sums S_j = sum_i v_i r_ij and N = sum_i v_i (v_i = rho^age) give the weights
/// w_j = (a_j + S_j) / (lambda + N), the M-step, in O(J). A new truth is scored under the current
/// weights and added (the older ones' v shrink by rho: S and N are multiplied by rho); then
/// `revisits` kept truths, in turn among the most recent ones that hold 99 % of the forgetting
/// weight (all kept ones with rho = 1), get their responsibilities recomputed under the current
/// weights and S corrected by v_i (r_new - r_old). No pass over the kept truths per update: S and
/// N are recomputed from the kept responsibilities once every `window` updates (amortised O(J)),
/// so rounding cannot accumulate. Revisiting all kept truths repeatedly (sweep()) is incremental
/// EM on fixed data, which converges to the MAP weights (the log-posterior is concave in w).
/// Not thread-safe (OgsmPredictor guards it). docs/calibration.md, section 6.
class IncrementalScaleMixture final {
 public:
  /// Throws covnav::Error on invalid options or a prior that is not a valid law.
  IncrementalScaleMixture(ScaleMixtureLaw prior, const OnlineScaleMixtureOptions& options);
  /// The current law with the weights as emitted (pruned and renormalized).
  const ScaleMixtureLaw& law() const { return law_; }
  /// The current weights before pruning: (a_j + S_j) / (lambda + N).
  const std::vector<double>& weights() const { return weights_; }
  /// One revealed truth of a base Gaussian, O(J (1 + revisits)). Throws covnav::Error on a
  /// non-finite truth.
  void update(const core::Gaussian2& base, const Eigen::Vector2d& truth);
  /// `n` more revisits without a new truth (cycling over every kept truth whatever rho):
  /// refinement on fixed data, for tests and offline use; the predictor never calls it.
  void sweep(int n);
  /// The running sums S_j.
  const std::vector<double>& responsibilitySums() const { return sums_; }
  /// The running sum N of the kept truths' weights (their count without forgetting).
  double count() const { return count_; }
  /// One kept truth: its forgetting weight v = rho^age, its component likelihoods (relative to
  /// the largest, so in (0, 1]) and its stored responsibilities.
  struct Kept {
    double weight = 0.0;
    std::vector<double> likelihoods, responsibilities;
  };
  /// The kept truths, oldest first (a copy: O(window J)).
  std::vector<Kept> kept() const;
  /// Back to the prior.
  void reset();

 private:
  std::size_t slotOfAge(std::size_t age) const;
  void revisit(std::size_t age);
  void recomputeSums();
  void mStep();    ///< weights_ from the sums
  void refresh();  ///< mStep() and the emitted law
  ScaleMixtureLaw prior_;
  OnlineScaleMixtureOptions options_;
  std::vector<double> prior_counts_, log_scales_, inv_scales_, weights_, sums_;
  double count_ = 0.0;
  std::vector<double> lik_, resp_;  ///< ring buffers [window][J]
  std::vector<double> decay_;       ///< rho^age for age 0 .. window
  std::size_t next_ = 0, kept_ = 0, recent_ = 1, cursor_ = 0;
  std::uint64_t absorbed_ = 0;
  ScaleMixtureLaw law_;
};

}  // namespace covnav::prediction
