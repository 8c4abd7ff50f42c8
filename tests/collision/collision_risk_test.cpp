#include "covnav/collision/collision_risk.h"

#include <gtest/gtest.h>

#include <string>

#include "covnav/collision/disc_cases.h"
#include "covnav/collision/disc_probability.h"
#include "covnav/core/error.h"

using covnav::Error;
using covnav::core::Gaussian2;
using covnav::core::GaussianMixture2;
using namespace covnav::collision;

TEST(CollisionRisk, FactoryBuildsEveryNamedMethod) {
  for (const auto& name : collisionRiskMethods()) {
    CollisionRiskOptions options;
    options.method = name;
    EXPECT_TRUE(options.validate().empty()) << name;
    const auto risk = makeCollisionRisk(options);
    EXPECT_EQ(risk->name(), name);
    EXPECT_EQ(risk->isUpperBound(), name == "halfplane" || name == "annulus");
  }
}

TEST(CollisionRisk, UnknownMethodListsTheKnownOnes) {
  CollisionRiskOptions options;
  options.method = "magic";
  const std::string problem = options.validate();
  EXPECT_NE(problem.find("magic"), std::string::npos);
  EXPECT_NE(problem.find("halfplane"), std::string::npos);
  EXPECT_THROW(makeCollisionRisk(options), Error);
  options.method = "mc";
  options.mc_samples = 0;
  EXPECT_FALSE(options.validate().empty());
}

TEST(CollisionRisk, MethodsAgreeWithTheFreeFunctions) {
  CollisionRiskOptions exact_o, hp_o, an_o;
  hp_o.method = "halfplane";
  an_o.method = "annulus";
  const auto exact = makeCollisionRisk(exact_o), hp = makeCollisionRisk(hp_o),
             an = makeCollisionRisk(an_o);
  for (const auto& c : covnav::collision::typicalDiscCases(50, 41)) {
    EXPECT_EQ(exact->probability(c.g, c.p, c.radius), discProbability(c.g, c.p, c.radius));
    EXPECT_EQ(hp->probability(c.g, c.p, c.radius), halfPlaneBound(c.g, c.p, c.radius));
    EXPECT_EQ(an->probability(c.g, c.p, c.radius), annulusBound(c.g, c.p, c.radius));
  }
}

TEST(CollisionRisk, MonteCarloMethodIsNearExact) {
  CollisionRiskOptions mc_o;
  mc_o.method = "mc";
  mc_o.mc_samples = 200000;
  mc_o.seed = 3;
  const auto mc = makeCollisionRisk(mc_o);
  const Gaussian2 g({0.0, 0.0}, covnav::collision::rotatedCovariance(0.7, 0.4, 1.0));
  const Eigen::Vector2d p(0.8, 0.3);
  const double exact = discProbability(g, p, 0.6);
  const double se = std::sqrt(exact * (1 - exact) / 200000.0);
  EXPECT_NEAR(mc->probability(g, p, 0.6), exact, 3.0 * se);
}

TEST(CollisionRisk, MixtureIsWeightedSumAndBoundsStayBounds) {
  const Gaussian2 a({0.0, 0.0}, covnav::collision::rotatedCovariance(0.5, 0.2, 0.1));
  const Gaussian2 b({1.5, 0.5}, covnav::collision::rotatedCovariance(0.9, 0.6, 2.0));
  const GaussianMixture2 m(std::vector<GaussianMixture2::Component>{{0.25, a}, {0.75, b}});
  CollisionRiskOptions hp_o;
  hp_o.method = "halfplane";
  const auto hp = makeCollisionRisk(hp_o);
  const auto exact = makeCollisionRisk();
  const Eigen::Vector2d p(2.0, -0.5);
  EXPECT_NEAR(exact->probability(m, p, 0.6), discProbability(m, p, 0.6), 1e-15);
  EXPECT_GE(hp->probability(m, p, 0.6), exact->probability(m, p, 0.6));
  EXPECT_NEAR(hp->probability(m, p, 0.6),
              0.25 * halfPlaneBound(a, p, 0.6) + 0.75 * halfPlaneBound(b, p, 0.6), 1e-15);
}
