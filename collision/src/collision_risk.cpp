#include "covnav/collision/collision_risk.h"

#include <algorithm>

#include "covnav/collision/disc_probability.h"
#include "covnav/core/error.h"

namespace covnav::collision {

double CollisionRisk::probability(const core::GaussianMixture2& m, const Eigen::Vector2d& p_world,
                                  double radius_m) const {
  double p = 0.0;
  for (const auto& comp : m.components()) {
    p += comp.weight * probability(comp.gaussian, p_world, radius_m);
  }
  return std::clamp(p, 0.0, 1.0);
}

namespace {

class ExactRisk final : public CollisionRisk {
 public:
  std::string name() const override { return "exact"; }
  bool isUpperBound() const override { return false; }
  double probability(const core::Gaussian2& g, const Eigen::Vector2d& p, double r) const override {
    return discProbability(g, p, r);
  }
};

class HalfPlaneRisk final : public CollisionRisk {
 public:
  std::string name() const override { return "halfplane"; }
  bool isUpperBound() const override { return true; }
  double probability(const core::Gaussian2& g, const Eigen::Vector2d& p, double r) const override {
    return halfPlaneBound(g, p, r);
  }
};

class AnnulusRisk final : public CollisionRisk {
 public:
  std::string name() const override { return "annulus"; }
  bool isUpperBound() const override { return true; }
  double probability(const core::Gaussian2& g, const Eigen::Vector2d& p, double r) const override {
    return annulusBound(g, p, r);
  }
};

class MonteCarloRisk final : public CollisionRisk {
 public:
  MonteCarloRisk(std::size_t samples, std::uint64_t seed) : samples_(samples), seed_(seed) {}
  std::string name() const override { return "mc"; }
  bool isUpperBound() const override { return false; }
  double probability(const core::Gaussian2& g, const Eigen::Vector2d& p, double r) const override {
    return discProbabilityMonteCarlo(g, p, r, samples_, seed_).probability;
  }

 private:
  std::size_t samples_;
  std::uint64_t seed_;
};

}  // namespace

const std::vector<std::string>& collisionRiskMethods() {
  static const std::vector<std::string> names = {"exact", "halfplane", "annulus", "mc"};
  return names;
}

std::string CollisionRiskOptions::validate() const {
  const auto& names = collisionRiskMethods();
  if (std::find(names.begin(), names.end(), method) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    return "unknown collision-risk method '" + method + "' (known: " + known + ")";
  }
  if (method == "mc" && mc_samples == 0) return "mc_samples must be at least 1";
  return {};
}

std::unique_ptr<CollisionRisk> makeCollisionRisk(const CollisionRiskOptions& options) {
  const std::string problem = options.validate();
  if (!problem.empty()) throw Error("makeCollisionRisk: " + problem);
  if (options.method == "exact") return std::make_unique<ExactRisk>();
  if (options.method == "halfplane") return std::make_unique<HalfPlaneRisk>();
  if (options.method == "annulus") return std::make_unique<AnnulusRisk>();
  return std::make_unique<MonteCarloRisk>(options.mc_samples, options.seed);
}

}  // namespace covnav::collision
