#pragma once

// What the two chance models (chance_any.cpp, chance_shared_draw.cpp) share: the Gaussian disc
// probability of one component, with its half-plane screening bound.

#include <Eigen/Core>
#include <cmath>
#include <memory>

#include "covnav/collision/disc_probability.h"
#include "covnav/collision/normal_tail.h"
#include "covnav/core/gaussian2.h"
#include "covnav/planner/crowd_risk.h"
#include "covnav/planner/risk_model.h"

namespace covnav::planner::detail {

/// The half-plane upper bound on one component's disc probability (1 inside the disc).
inline double screenBound(const RiskComponent& c, const Eigen::Vector2d& p, double radius) {
  const double dx = p.x() - c.mx, dy = p.y() - c.my;
  const double d = std::sqrt(dx * dx + dy * dy);
  if (!(d > radius)) return 1.0;
  // Half-plane bound: the disc lies in {x : n.(x - p) >= -R}, n = (p - mu) / d.
  const double nx = dx / d, ny = dy / d;
  const double s2 = c.sxx * nx * nx + 2.0 * c.sxy * nx * ny + c.syy * ny * ny;
  return collision::normalUpperTail((d - radius) / std::sqrt(s2));
}

/// One component's disc probability: the exact integral, or the half-plane bound when that is
/// below screen_probability.
inline double chanceComponentRisk(const RiskComponent& c, const Eigen::Vector2d& p, double radius,
                                  double screen_probability) {
  const double bound = screenBound(c, p, radius);
  if (bound < screen_probability) return bound;
  Eigen::Matrix2d cov;
  cov << c.sxx, c.sxy, c.sxy, c.syy;
  return collision::discProbability(core::Gaussian2({c.mx, c.my}, cov), p, radius);
}

/// The chance models' memoryless parts: the kAny interval bound and the instant risk.
class ChanceDisc {
 public:
  explicit ChanceDisc(const CrowdRiskOptions& o)
      : contact_radius_m_(o.robot_radius_m + o.pedestrian_radius_m),
        max_pedestrian_speed_mps_(o.max_pedestrian_speed_mps),
        screen_probability_(o.screen_probability) {}

  double intervalBound(const CrowdPredictions& crowd, double t1_s, double t2_s,
                       const Eigen::Vector2d& p_mid, double robot_travel_m) const {
    return booleIntervalBound(crowd, contact_radius_m_, max_pedestrian_speed_mps_, t1_s, t2_s,
                              p_mid, robot_travel_m, *this);
  }
  double instantRisk(const CrowdPredictions& crowd, double t_s,
                     const Eigen::Vector2d& p_world) const {
    return booleInstantRisk(crowd, contact_radius_m_, t_s, p_world, *this);
  }
  /// The mixture's disc probability.
  double operator()(const std::vector<RiskComponent>& comps, const Eigen::Vector2d& p,
                    double radius) const {
    return mixtureRisk(comps, [&](const RiskComponent& c) {
      return chanceComponentRisk(c, p, radius, screen_probability_);
    });
  }

 private:
  double contact_radius_m_, max_pedestrian_speed_mps_, screen_probability_;
};

/// The chance model with the shared-draw chain over time (chance_shared_draw.cpp).
std::unique_ptr<const RiskModel> makeSharedDrawChance(const CrowdRiskOptions& options);

}  // namespace covnav::planner::detail
