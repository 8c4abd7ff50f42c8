#include "covnav/collision/static_world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "covnav/core/error.h"

using covnav::Error;
using namespace covnav::core;
using covnav::collision::StaticWorld;

namespace {

/// A seeded world of n mixed obstacles in a 40 m x 40 m square.
std::vector<Obstacle> randomWorld(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(-20.0, 20.0), size(0.2, 1.2), ang(0.0, M_PI);
  std::vector<Obstacle> out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d c(pos(rng), pos(rng));
    switch (i % 5) {
      case 0:
        out.push_back(CircleObstacle{c, size(rng)});
        break;
      case 1:
        out.push_back(BoxObstacle{c, {size(rng), size(rng)}, ang(rng)});
        break;
      case 2: {
        const double a = ang(rng), l = 2.0 * size(rng);
        out.push_back(SegmentObstacle{c, c + l * Eigen::Vector2d(std::cos(a), std::sin(a)),
                                      i % 10 == 2 ? 0.0 : 0.3 * size(rng)});
        break;
      }
      case 3: {  // convex pentagon
        PolygonObstacle p;
        const double r = size(rng);
        for (int k = 0; k < 5; ++k) {
          p.vertices_m.push_back(c +
                                 r * Eigen::Vector2d(std::cos(1.2566 * k), std::sin(1.2566 * k)));
        }
        out.push_back(p);
        break;
      }
      default: {  // non-convex L
        const double s = size(rng);
        out.push_back(
            PolygonObstacle{{c, c + Eigen::Vector2d(2 * s, 0), c + Eigen::Vector2d(2 * s, s),
                             c + Eigen::Vector2d(s, s), c + Eigen::Vector2d(s, 2 * s),
                             c + Eigen::Vector2d(0, 2 * s)}});
      }
    }
  }
  return out;
}

double bruteForce(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : obstacles) best = std::min(best, closestPoint(o, p).signed_distance_m);
  return best;
}

}  // namespace

TEST(StaticWorld, SignedDistanceMatchesBruteForceOverHundredsOfObstacles) {
  const auto obstacles = randomWorld(300, 3);
  const StaticWorld world(obstacles);
  EXPECT_GT(world.partCount(), obstacles.size());  // the L shapes are split
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> pos(-21.0, 21.0);
  int inside = 0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector2d p(pos(rng), pos(rng));
    const double expected = bruteForce(obstacles, p);
    const auto nearest = world.nearest(p);
    ASSERT_NEAR(nearest.signed_distance_m, expected, 1e-5) << "at " << p.transpose();
    ASSERT_LT(nearest.obstacle, obstacles.size());
    EXPECT_NEAR(closestPoint(obstacles[nearest.obstacle], p).signed_distance_m, expected, 1e-5);
    inside += expected < 0.0;
  }
  EXPECT_GT(inside, 20);  // the sample covers points inside obstacles too
}

TEST(StaticWorld, DiscCollisionAgreesWithTheDistance) {
  const auto obstacles = randomWorld(200, 5);
  const StaticWorld world(obstacles);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> pos(-21.0, 21.0);
  int hits = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector2d p(pos(rng), pos(rng));
    const double sd = bruteForce(obstacles, p);
    const double r = 0.3;
    if (std::abs(sd - r) < 1e-4) continue;  // grazing contact: either answer is fine
    const bool hit = world.inCollision(p, r);
    EXPECT_EQ(hit, sd < r) << "at " << p.transpose() << " sd " << sd;
    EXPECT_NEAR(world.clearance(p, r), sd - r, 1e-5);
    hits += hit;
  }
  EXPECT_GT(hits, 50);
}

TEST(StaticWorld, EmptyWorldAndInvalidObstacles) {
  const StaticWorld empty({});
  EXPECT_FALSE(empty.inCollision({0, 0}, 1.0));
  EXPECT_TRUE(std::isinf(empty.signedDistance({0, 0})));
  Eigen::Vector2d lo, hi;
  EXPECT_FALSE(empty.bounds(&lo, &hi));
  try {
    StaticWorld bad({CircleObstacle{{0, 0}, 1.0}, CircleObstacle{{0, 0}, -1.0}});
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle 1"), std::string::npos) << e.what();
  }
  const StaticWorld one({CircleObstacle{{0, 0}, 1.0}});
  EXPECT_THROW(one.inCollision({0, 0}, -1.0), Error);
  EXPECT_THROW(one.signedDistance({NAN, 0}), Error);
  EXPECT_TRUE(one.inCollision({1.0, 0.0}, 0.0));  // a point on the boundary touches
}

TEST(StaticWorld, WallsAreCapsulesAndBoundsCoverEverything) {
  const StaticWorld world({SegmentObstacle{{0, 0}, {4, 0}, 0.2}, BoxObstacle{{10, 0}, {1, 2}, 0}});
  EXPECT_NEAR(world.signedDistance({2, 1}), 0.9, 1e-9);
  EXPECT_NEAR(world.signedDistance({5, 0}), 0.9, 1e-9);  // rounded end
  EXPECT_NEAR(world.signedDistance({10, 0}), -1.0, 1e-9);
  EXPECT_TRUE(world.inCollision({4.5, 0.0}, 0.45));
  EXPECT_FALSE(world.inCollision({4.5, 0.0}, 0.35));
  Eigen::Vector2d lo, hi;
  ASSERT_TRUE(world.bounds(&lo, &hi));
  EXPECT_LE(lo.x(), -0.1);
  EXPECT_GE(hi.x(), 11.0);
  EXPECT_LE(lo.y(), -2.0);
  EXPECT_GE(hi.y(), 2.0);
}
