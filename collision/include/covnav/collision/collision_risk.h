#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "covnav/core/gaussian2.h"
#include "covnav/core/gaussian_mixture.h"

namespace covnav::collision {

/// The probability that a robot disc collides with a Gaussian pedestrian: P(|x - p| <= R) for
/// x ~ N(mu, Sigma), R = robot radius + pedestrian radius, metres in the world frame. Either the
/// exact value or a conservative upper bound, chosen by name (makeCollisionRisk). Implementations
/// are immutable, so every method is safe to call from several threads at once.
class CollisionRisk {
 public:
  CollisionRisk() = default;
  virtual ~CollisionRisk() = default;
  CollisionRisk(const CollisionRisk&) = delete;
  CollisionRisk& operator=(const CollisionRisk&) = delete;

  /// The registry name: "exact", "halfplane", "annulus" or "mc".
  virtual std::string name() const = 0;
  /// True when probability() never underestimates the exact probability.
  virtual bool isUpperBound() const = 0;
  /// P (or its bound) for one Gaussian, in [0, 1]. Throws covnav::Error for a non-finite p or a
  /// negative or non-finite radius.
  virtual double probability(const core::Gaussian2& g, const Eigen::Vector2d& p_world,
                             double radius_m) const = 0;
  /// For a mixture: the weighted sum over components (an upper bound stays an upper bound).
  double probability(const core::GaussianMixture2& m, const Eigen::Vector2d& p_world,
                     double radius_m) const;
};

/// Configuration of makeCollisionRisk().
struct CollisionRiskOptions {
  std::string method = "exact";     ///< exact | halfplane | annulus | mc
  std::size_t mc_samples = 100000;  ///< mc only: samples per evaluation
  std::uint64_t seed = 1;           ///< mc only: every evaluation reuses this seed (deterministic)
  /// Empty when the options are usable, else what is wrong (naming the known methods).
  std::string validate() const;
};

/// The known method names, in the order the CLI lists them.
const std::vector<std::string>& collisionRiskMethods();

/// Builds the method named in the options; throws covnav::Error when validate() fails.
std::unique_ptr<CollisionRisk> makeCollisionRisk(const CollisionRiskOptions& options = {});

}  // namespace covnav::collision
