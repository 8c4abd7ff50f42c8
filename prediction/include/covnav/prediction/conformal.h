#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace covnav::prediction {

/// Split-conformal quantile (Vovk et al. 2005; Lei et al. 2018) of calibration scores at
/// miscoverage alpha: the ceil((n + 1)(1 - alpha))-th smallest of the n scores. If the n scores
/// and a new score are exchangeable, P(new <= quantile) >= 1 - alpha, and, without ties,
/// < 1 - alpha + 1 / (n + 1). Returns +infinity when alpha < 1 / (n + 1) (the data cannot support
/// that level). Throws covnav::Error for alpha outside (0, 1), no scores or a NaN score.
double conformalQuantile(std::vector<double> scores, double alpha);

/// The smallest miscoverage n calibration scores support with a finite set: 1 / (n + 1).
double smallestConformalAlpha(std::size_t n);

/// Settings of AciUpdater.
struct AciOptions {
  double target_miscoverage = 0.0111;  ///< alpha: the long-run rate of truths outside the set
  double gamma = 0.005;                ///< step size of the alpha update
  int steps = 12;                      ///< horizon steps, each with its own alpha
  std::string validate() const;        ///< empty when valid, else what is wrong
};

/// Adaptive conformal inference (Gibbs and Candes 2021): per horizon step k, the level of the
/// next set is 1 - alpha_t with alpha_{t+1} = alpha_t + gamma (alpha - err_t), err_t = 1 when the
/// revealed truth fell outside the set built at alpha_t. Whatever the data, the miss rate over T
/// updates is within (max(alpha_1, 1 - alpha_1) + gamma) / (gamma T) of alpha (their Prop. 4.1),
/// provided a set at alpha_t <= 0 always covers and one at alpha_t >= 1 never does. Not
/// thread-safe (AciPredictor guards it).
class AciUpdater final {
 public:
  explicit AciUpdater(const AciOptions& options = {});
  /// alpha_t of step k (may leave [0, 1]).
  double alpha(int k) const;
  /// One revealed outcome of step k: `covered` when the truth was inside the set built at the
  /// alpha(k) of its prediction.
  void update(int k, bool covered);
  /// Outcomes of step k so far and how many of them were misses.
  std::size_t updates(int k) const;
  std::size_t misses(int k) const;
  /// Back to alpha_1 = target_miscoverage for every step, no outcomes.
  void reset();
  const AciOptions& options() const { return options_; }

 private:
  AciOptions options_;
  std::vector<double> alpha_;
  std::vector<std::size_t> updates_, misses_;
};

}  // namespace covnav::prediction
