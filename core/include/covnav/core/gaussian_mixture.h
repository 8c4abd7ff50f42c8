#pragma once

#include <vector>

#include "covnav/core/gaussian2.h"

namespace covnav::core {

/// A finite mixture of bivariate Gaussians at one time step. Gaussian predictors use a single
/// component of weight 1. Invariant: at least one component, weights > 0 summing to 1 (within
/// 1e-6; the constructor renormalizes within that tolerance).
class GaussianMixture2 final {
 public:
  struct Component {
    double weight;
    Gaussian2 gaussian;
  };

  /// A single-component mixture.
  explicit GaussianMixture2(const Gaussian2& g);
  /// Throws covnav::Error on an empty list, a non-positive or non-finite weight, or weights that
  /// do not sum to 1 within 1e-6.
  explicit GaussianMixture2(std::vector<Component> components);

  const std::vector<Component>& components() const { return components_; }
  std::size_t size() const { return components_.size(); }
  /// The highest-weight component (the first of equal ones): how Trajectron++ is evaluated.
  const Gaussian2& top() const;
  /// Log density of the mixture at a world point, computed with log-sum-exp.
  double logPdf(const Eigen::Vector2d& p_world) const;
  /// Mixture mean (weighted mean of the component means).
  Eigen::Vector2d mean() const;

 private:
  std::vector<Component> components_;
};

}  // namespace covnav::core
