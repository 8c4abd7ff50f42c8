#include "covnav/collision/distance_field.h"

#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>
#include <random>

#include "covnav/core/error.h"

using covnav::Error;
using namespace covnav::core;
using namespace covnav::collision;

namespace {

StaticWorld testWorld() {
  return StaticWorld({CircleObstacle{{0, 0}, 1.0}, BoxObstacle{{4, 1}, {1.0, 0.5}, 0.3},
                      SegmentObstacle{{-3, -3}, {3, -3}, 0.2},
                      PolygonObstacle{{{-4, 2}, {-2, 2}, {-2, 3}, {-3, 3}, {-3, 4}, {-4, 4}}}});
}

}  // namespace

TEST(DistanceField, InterpolatesTheNodesExactly) {
  const StaticWorld world = testWorld();
  const DistanceField field(world, {-6, -5}, {6, 5}, 0.1);
  EXPECT_EQ(field.cols(), 121);
  EXPECT_EQ(field.rows(), 101);
  for (int i = 3; i < field.cols(); i += 17) {
    for (int j = 2; j < field.rows(); j += 13) {
      const Eigen::Vector2d p = field.lo() + field.resolution() * Eigen::Vector2d(i, j);
      EXPECT_NEAR(field.value(p), field.node(i, j), 1e-12);
      EXPECT_NEAR(field.node(i, j), world.signedDistance(p), 1e-12);
    }
  }
}

TEST(DistanceField, CloseToTheExactDistance) {
  const StaticWorld world = testWorld();
  const DistanceField field = DistanceField::fromWorld(world, {0.05, 1.0});
  const Eigen::Vector2d hi =
      field.lo() + field.resolution() * Eigen::Vector2d(field.cols() - 1, field.rows() - 1);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> ux(field.lo().x(), hi.x()), uy(field.lo().y(), hi.y());
  double worst = 0.0, sum = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    const double err = std::abs(field.value(p) - world.signedDistance(p));
    worst = std::max(worst, err);
    sum += err;
  }
  // The distance is 1-Lipschitz with kinks (medial axis, corners): errors are O(resolution) at
  // worst and far smaller on average.
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(sum / n, 2e-3);
}

TEST(DistanceField, AnalyticGradientMatchesFiniteDifferences) {
  const StaticWorld world = testWorld();
  const DistanceField field(world, {-6, -5}, {6, 5}, 0.1);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> ux(-5.8, 5.8), uy(-4.8, 4.8);
  const double h = 1e-6;
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector2d p(ux(rng), uy(rng));
    Eigen::Vector2d g;
    field.value(p, &g);
    const double gx = (field.value(Eigen::Vector2d(p + Eigen::Vector2d(h, 0))) -
                       field.value(Eigen::Vector2d(p - Eigen::Vector2d(h, 0)))) /
                      (2 * h);
    const double gy = (field.value(Eigen::Vector2d(p + Eigen::Vector2d(0, h))) -
                       field.value(Eigen::Vector2d(p - Eigen::Vector2d(0, h)))) /
                      (2 * h);
    EXPECT_NEAR(g.x(), gx, 1e-6);
    EXPECT_NEAR(g.y(), gy, 1e-6);
  }
}

TEST(DistanceField, JetsGiveTheAnalyticGradient) {
  const StaticWorld world = testWorld();
  const DistanceField field(world, {-6, -5}, {6, 5}, 0.1);
  using Jet = ceres::Jet<double, 2>;
  for (const Eigen::Vector2d p : {Eigen::Vector2d(1.3, 0.2), Eigen::Vector2d(-2.71, 3.5),
                                  Eigen::Vector2d(4.0, -2.9), Eigen::Vector2d(0.05, 1.95)}) {
    Eigen::Vector2d g;
    const double v = field.value(p, &g);
    const Jet j = field.value(Jet(p.x(), 0), Jet(p.y(), 1));
    EXPECT_NEAR(j.a, v, 1e-14);
    EXPECT_NEAR(j.v[0], g.x(), 1e-12);
    EXPECT_NEAR(j.v[1], g.y(), 1e-12);
  }
}

TEST(DistanceField, ClampsOutsideTheGridAndRejectsBadBoxes) {
  const StaticWorld world = testWorld();
  const DistanceField field(world, {-6, -5}, {6, 5}, 0.1);
  Eigen::Vector2d g;
  const double outside = field.value(Eigen::Vector2d(10.0, 0.0), &g);
  EXPECT_NEAR(outside, field.value(Eigen::Vector2d(6.0, 0.0)), 1e-12);
  EXPECT_EQ(g.x(), 0.0);
  EXPECT_THROW(DistanceField(world, {0, 0}, {-1, 1}, 0.1), Error);
  EXPECT_THROW(DistanceField(world, {0, 0}, {1, 1}, 0.0), Error);
  DistanceFieldOptions bad;
  bad.margin_m = -1.0;
  EXPECT_FALSE(bad.validate().empty());
}
