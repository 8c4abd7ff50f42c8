#include "covnav/collision/convex_decomposition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "covnav/core/error.h"
#include "covnav/core/obstacles.h"

using covnav::Error;
using namespace covnav::collision;

namespace {

bool insideConvex(const Polygon2& ccw, const Eigen::Vector2d& p) {
  for (std::size_t i = 0; i < ccw.size(); ++i) {
    const Eigen::Vector2d a = ccw[i], b = ccw[(i + 1) % ccw.size()];
    if ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x() < 0.0) return false;
  }
  return true;
}

/// A star-shaped simple polygon with n vertices at random radii.
Polygon2 randomStar(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> u(0.3, 1.0);
  Polygon2 v;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n, r = u(rng);
    v.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  return v;
}

/// Checks the contract: convex CCW parts that tile the polygon.
void expectValidDecomposition(const Polygon2& poly, std::mt19937_64& rng) {
  const auto parts = decomposeConvex(poly);
  double area = 0.0;
  for (const auto& part : parts) {
    EXPECT_TRUE(isConvex(part));
    EXPECT_GT(signedArea2(part), 0.0);
    area += signedArea2(part);
  }
  EXPECT_NEAR(area, std::abs(signedArea2(poly)), 1e-9 * std::abs(signedArea2(poly)));
  // Random points: inside the polygon <=> inside exactly one part (parts do not overlap).
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const covnav::core::PolygonObstacle obstacle{poly};
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d p(u(rng), u(rng));
    const double sd = covnav::core::closestPoint(obstacle, p).signed_distance_m;
    if (std::abs(sd) < 1e-6) continue;  // on an edge
    int count = 0;
    for (const auto& part : parts) count += insideConvex(part, p);
    EXPECT_EQ(count, sd < 0.0 ? 1 : 0) << "point " << p.transpose();
  }
}

}  // namespace

TEST(ConvexDecomposition, ConvexInputIsOnePart) {
  const Polygon2 square = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto parts = decomposeConvex(square);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].size(), 4u);
  // Clockwise input comes back counter-clockwise; a collinear vertex is dropped.
  const Polygon2 cw = {{0, 0}, {0, 1}, {1, 1}, {1, 0.5}, {1, 0}};
  const auto p2 = decomposeConvex(cw);
  ASSERT_EQ(p2.size(), 1u);
  EXPECT_EQ(p2[0].size(), 4u);
  EXPECT_GT(signedArea2(p2[0]), 0.0);
}

TEST(ConvexDecomposition, LShapeAndUShapeGiveFewParts) {
  std::mt19937_64 rng(1);
  const Polygon2 l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(decomposeConvex(l).size(), 2u);
  expectValidDecomposition(l, rng);
  const Polygon2 u = {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_EQ(decomposeConvex(u).size(), 3u);
  expectValidDecomposition(u, rng);
}

TEST(ConvexDecomposition, RandomStarsTileExactly) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const Polygon2 star = randomStar(rng, 5 + trial % 20);
    expectValidDecomposition(star, rng);
    // Hertel-Mehlhorn: no more parts than the triangulation's n - 2.
    EXPECT_LE(decomposeConvex(star).size(), star.size() - 2);
  }
}

TEST(ConvexDecomposition, InvalidPolygonsThrow) {
  EXPECT_THROW(decomposeConvex({{0, 0}, {1, 1}}), Error);
  EXPECT_THROW(decomposeConvex({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), Error);  // bow-tie
  EXPECT_THROW(decomposeConvex({{0, 0}, {1, 0}, {2, 0}}), Error);          // zero area
}
