// Tests of covnav::navigation: the continuous-time closest approach of two moving points (the
// closed loop's contact check). The NavigationLoop's own tests need a registered predictor and
// live with the closed loop's (tests/scenarios/closed_loop_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "covnav/navigation/closest_approach.h"

namespace covnav::navigation {
namespace {

TEST(ClosestApproach, MatchesDenseSamplingOfRandomPaths) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> ta = {0.0, 0.3, 0.7, 1.0}, tb = {0.1, 0.5, 1.2};
    std::vector<Eigen::Vector2d> pa, pb;
    for (std::size_t i = 0; i < ta.size(); ++i) pa.emplace_back(u(rng), u(rng));
    for (std::size_t i = 0; i < tb.size(); ++i) pb.emplace_back(u(rng), u(rng));
    const ClosestApproach ca = closestApproach(ta, pa, tb, pb);
    // Independent: the distance at 20001 instants of the common span [0.1, 1.0].
    double best = 1e9;
    for (int k = 0; k <= 20000; ++k) {
      const double t = 0.1 + 0.9 * k / 20000.0;
      best = std::min(best, (positionAt(ta, pa, t) - positionAt(tb, pb, t)).norm());
    }
    EXPECT_LE(ca.distance_m, best + 1e-12);
    EXPECT_NEAR(ca.distance_m, best, 1e-3);
    EXPECT_GE(ca.t_s, 0.1 - 1e-12);
    EXPECT_LE(ca.t_s, 1.0 + 1e-12);
  }
}

TEST(ClosestApproach, FindsAContactBetweenFrames) {
  // A pedestrian at 2.5 m/s crosses the standing robot's position between its samples at
  // t = 0 and t = 0.8 (2 m away at both): sampling at the frames alone misses it.
  const ClosestApproach ca = closestApproach({0.0, 0.8}, {{0.0, 0.0}, {0.0, 0.0}}, {0.0, 0.8},
                                             {{-1.0, -0.2}, {1.0, -0.2}});
  EXPECT_NEAR(ca.distance_m, 0.2, 1e-12);
  EXPECT_NEAR(ca.t_s, 0.4, 1e-12);
  // No common time: infinite.
  EXPECT_FALSE(std::isfinite(
      closestApproach({0.0, 1.0}, {{0, 0}, {0, 0}}, {2.0, 3.0}, {{0, 0}, {0, 0}}).distance_m));
}

}  // namespace
}  // namespace covnav::navigation
