#include <gtest/gtest.h>

#include <cmath>

#include "covnav/core/obstacles.h"

using namespace covnav::core;

TEST(Obstacles, ValidationNamesTheProblem) {
  EXPECT_TRUE(validateObstacle(CircleObstacle{{0, 0}, 1.0}).empty());
  EXPECT_FALSE(validateObstacle(CircleObstacle{{0, 0}, -1.0}).empty());
  EXPECT_FALSE(validateObstacle(CircleObstacle{{NAN, 0}, 1.0}).empty());
  EXPECT_FALSE(validateObstacle(BoxObstacle{{0, 0}, {0, 1}, 0}).empty());
  EXPECT_FALSE(validateObstacle(PolygonObstacle{{{0, 0}, {1, 0}}}).empty());
  // A bow-tie crosses itself.
  const auto msg = validateObstacle(PolygonObstacle{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}});
  EXPECT_NE(msg.find("cross"), std::string::npos) << msg;
  EXPECT_TRUE(validateObstacle(PolygonObstacle{{{0, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}}).empty());
  EXPECT_FALSE(validateObstacle(SegmentObstacle{{0, 0}, {0, 0}, 0}).empty());
}

TEST(Obstacles, SignedDistances) {
  EXPECT_NEAR(closestPoint(CircleObstacle{{0, 0}, 1.0}, {3, 0}).signed_distance_m, 2.0, 1e-12);
  EXPECT_NEAR(closestPoint(CircleObstacle{{0, 0}, 1.0}, {0.5, 0}).signed_distance_m, -0.5, 1e-12);
  const BoxObstacle box{{0, 0}, {1, 0.5}, M_PI / 2};  // long axis along y after rotation
  EXPECT_NEAR(closestPoint(box, {0, 3}).signed_distance_m, 2.0, 1e-9);
  EXPECT_NEAR(closestPoint(box, {2, 0}).signed_distance_m, 1.5, 1e-9);
  EXPECT_NEAR(closestPoint(box, {0, 0}).signed_distance_m, -0.5, 1e-9);
  // Non-convex "U": the notch point (1, 1.8) is outside, 0.8 m above the notch bottom (1, 1).
  const PolygonObstacle u{{{0, 0}, {2, 0}, {2, 2}, {1, 1}, {0, 2}}};
  const auto c = closestPoint(u, {1, 1.8});
  EXPECT_GT(c.signed_distance_m, 0.0);
  EXPECT_LT(c.signed_distance_m, 0.8);
  const SegmentObstacle wall{{0, 0}, {4, 0}, 0.2};
  EXPECT_NEAR(closestPoint(wall, {2, 1}).signed_distance_m, 0.9, 1e-12);
  EXPECT_NEAR(closestPoint(wall, {5, 0}).signed_distance_m, 0.9, 1e-12);
}

TEST(Obstacles, CircleOutlineContainsTheDisc) {
  const auto v = obstacleOutline(CircleObstacle{{1, 1}, 2.0}, 8);
  ASSERT_EQ(v.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector2d mid = 0.5 * (v[i] + v[(i + 1) % 8]);
    EXPECT_NEAR((mid - Eigen::Vector2d(1, 1)).norm(), 2.0, 1e-9);  // edges touch the circle
  }
}
