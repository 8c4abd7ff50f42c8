// Tests of collision::sharedDrawDiscDifference, the term of the planner's shared-draw chain,
// against the exact disc probability and an independent reference.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <random>
#include <vector>

#include "covnav/collision/disc_probability.h"
#include "covnav/collision/shared_draw.h"

namespace covnav::collision {
namespace {

/// A point from two draws of `d`, y drawn first: the order in which GCC evaluated the arguments
/// of `Eigen::Vector2d(d(rng), d(rng))` (unspecified in C++; clang goes left to right), which
/// these tests' case sets were made with. Spelled out, every compiler draws the same cases.
template <typename Dist>
Eigen::Vector2d drawPoint(Dist& d, std::mt19937_64& rng) {
  const double y = d(rng);
  const double x = d(rng);
  return {x, y};
}

using Real = long double;

// Reference for P(x in D and the same draw outside E_prev) in whitened coordinates: x = mu + L e,
// x_prev = mu_p + L_p e, e ~ N(0, I). Polar grid in e-space about the origin, 6000 angles,
// each ray's intervals (quadratic roots) handled in closed form, long double: shares no code
// with the planner's quadrature (which works in world coordinates about the mean, 16-48 rays).
Real referenceTerm(const Eigen::Vector2d& mu, const Eigen::Matrix2d& cov,
                   const Eigen::Vector2d& mu_p, const Eigen::Matrix2d& cov_p,
                   const Eigen::Vector2d& p, double radius, const Eigen::Vector2d& p_prev,
                   double radius_prev) {
  const Eigen::Matrix2d l = cov.llt().matrixL(), lp = cov_p.llt().matrixL();
  // |mu + L e - p|^2 <= R^2 along e = s u: |L u|^2 s^2 + 2 (mu - p).L u s + |mu - p|^2 - R^2.
  auto roots = [](const Eigen::Vector2d& c, const Eigen::Vector2d& v, Real r, Real* a, Real* b) {
    const Real A = v.squaredNorm(), B = c.dot(v), C = Real(c.squaredNorm()) - r * r;
    const Real disc = B * B - A * C;
    if (disc < 0) return false;
    const Real s = std::sqrt(disc);
    *a = (-B - s) / A;
    *b = (-B + s) / A;
    return true;
  };
  auto mass = [](Real a, Real b) {  // chi_2 mass of [a, b], a, b >= 0
    if (!(b > a)) return Real(0);
    return std::exp(-a * a / 2) - std::exp(-b * b / 2);
  };
  const int n = 6000;
  Real total = 0;
  for (int i = 0; i < n; ++i) {
    const Real th = 2 * M_PIl * (i + Real(0.5)) / n;
    const Eigen::Vector2d u(static_cast<double>(std::cos(th)), static_cast<double>(std::sin(th)));
    Real a, b;
    if (!roots(mu - p, l * u, radius, &a, &b)) continue;
    a = std::max(a, Real(0));
    if (!(b > a)) continue;
    Real m = mass(a, b);
    Real c1, c2;
    if (radius_prev >= 0 && roots(mu_p - p_prev, lp * u, radius_prev, &c1, &c2))
      m -= mass(std::max(a, std::max(c1, Real(0))), std::min(b, c2));
    total += m;
  }
  return total / n;
}

Eigen::Matrix2d randomCov(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> sig(0.06, 1.2), rho(-0.8, 0.8);
  const double sx = sig(rng), sy = sig(rng), r = rho(rng);
  Eigen::Matrix2d c;
  c << sx * sx, r * sx * sy, r * sx * sy, sy * sy;
  return c;
}

TEST(SharedDraw, TermWithoutPreviousEventIsTheDiscProbability) {
  // Without a previous event the chain term is P(D): against the exact disc probability.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-2.5, 2.5), rad(0.3, 1.2);
  double worst = 0.0;
  int counted = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Matrix2d cov = randomCov(rng);
    const Eigen::Vector2d mu = drawPoint(pos, rng), p(0.0, 0.0);
    const double r = rad(rng);
    const double exact = discProbability(core::Gaussian2(mu, cov), p, r);
    const double term =
        sharedDrawDifference(mu, cov, {p, p, r}, mu, cov, {p, p, -1.0}, 1e-4 * exact);
    if (exact < 1e-9) continue;
    ++counted;
    worst = std::max(worst, std::abs(term - exact) / exact);
  }
  std::cout << "[chain] " << counted << " cases, largest relative error of P(D) " << worst << "\n";
  EXPECT_GT(counted, 1500);
  EXPECT_LT(worst, 2e-3);
}

TEST(SharedDraw, TermMatchesAReference) {
  // Successive intervals as the planner forms them: the previous event 0.2 s earlier, the robot
  // and the agent moved, the covariance grown a little and rotated.
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), step(-0.35, 0.35), rad(0.6, 1.0),
      grow(0.9, 1.15);
  double worst = 0.0, worst_abs = 0.0, worst_coarse = -1.0;
  int counted = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Matrix2d cov_p = randomCov(rng);
    Eigen::Matrix2d cov = cov_p * grow(rng);
    cov(0, 1) = cov(1, 0) = cov(0, 1) + 0.05 * std::sqrt(cov(0, 0) * cov(1, 1)) * step(rng);
    const Eigen::Vector2d mu_p = drawPoint(pos, rng);
    const Eigen::Vector2d mu = mu_p + drawPoint(step, rng);
    const Eigen::Vector2d p_prev = drawPoint(step, rng), p(0.0, 0.0);
    const double r_prev = rad(rng), r = rad(rng);
    const double pd = discProbability(core::Gaussian2(mu, cov), p, r);
    const double term =
        sharedDrawDifference(mu, cov, {p, p, r}, mu_p, cov_p, {p_prev, p_prev, r_prev}, 1e-4 * pd);
    const double ref =
        static_cast<double>(referenceTerm(mu, cov, mu_p, cov_p, p, r, p_prev, r_prev));
    ASSERT_LE(term, pd * 1.002 + 1e-15) << i;
    if (pd < 1e-9) continue;
    ++counted;
    // Relative to the disc probability (the Boole term the chain replaces).
    worst = std::max(worst, std::abs(term - ref) / pd);
    // An upper bound up to the quadrature: never below the reference by more than its error.
    EXPECT_GE(term, ref - 1e-3 * pd) << i;
    worst_abs = std::max(worst_abs, std::abs(term - ref));
    // At the planner's accuracy (the quadrature stops at 1 % of the term, 1e-7 absolute;
    // planner/src/crowd_risk.cpp): the error estimate misses some of the kinks where B's trace
    // on the ray begins or ends, so the term can fall below the reference: by at most 11.2 % of
    // it here (the rule before session 14, 1e-3 of the disc probability with two panels, by
    // 11.2 % too).
    const ScaleComponent one;
    const double coarse = sharedDrawDifferenceScaled(mu, cov, {p, p, r}, mu_p, cov_p,
                                                     {p_prev, p_prev, r_prev}, &one, 1, 1e-7, 1e-2);
    worst_coarse = std::max(worst_coarse, (ref - coarse) / (ref + 1e-7));
    EXPECT_GE(coarse, ref - 0.15 * ref - 1e-7) << i;
  }
  std::cout << "[chain] at the planner's accuracy the term is at most " << worst_coarse
            << " of the reference below it\n";
  std::cout << "[chain] " << counted << " chained cases, largest |term - reference| / P(D) "
            << worst << ", absolute " << worst_abs << "\n";
  EXPECT_GT(counted, 250);
  EXPECT_LT(worst, 5e-3);
}

TEST(SharedDraw, CapsuleTermMatchesMonteCarlo) {
  // Capsules as the planner forms them (the robot's relative chord over 0.2 s), the previous one
  // a step behind: against Monte Carlo of the shared draw itself (point-to-segment distances).
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> pos(-1.5, 1.5), step(-0.3, 0.3), rad(0.6, 0.9);
  std::normal_distribution<double> n01;
  auto inside = [](const Eigen::Vector2d& x, const Capsule& k) {
    const Eigen::Vector2d s = k.b_m - k.a_m;
    const double l2 = s.squaredNorm();
    const double f = l2 > 0 ? std::clamp((x - k.a_m).dot(s) / l2, 0.0, 1.0) : 0.0;
    return (x - (k.a_m + f * s)).norm() <= k.radius_m;
  };
  int checked = 0;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Matrix2d cov_p = randomCov(rng), cov = cov_p * 1.05;
    const Eigen::Vector2d mu_p = drawPoint(pos, rng), mu = mu_p + drawPoint(step, rng);
    const Eigen::Vector2d a1 = drawPoint(step, rng), shift = drawPoint(step, rng);
    const Capsule prev{a1 - shift, a1, rad(rng)}, now{a1, a1 + shift, rad(rng)};
    const double pa = sharedDrawDifference(mu, cov, now, mu, cov, {now.a_m, now.a_m, -1.0}, 1e-7);
    const double term = sharedDrawDifference(mu, cov, now, mu_p, cov_p, prev, 1e-4 * pa);
    if (pa < 0.02) continue;
    const Eigen::Matrix2d l = cov.llt().matrixL(), lp = cov_p.llt().matrixL();
    const int n = 100000;
    int hit_a = 0, hit = 0;
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d e(n01(rng), n01(rng));
      const bool in_a = inside(mu + l * e, now);
      hit_a += in_a;
      hit += in_a && !inside(mu_p + lp * e, prev);
    }
    const double f_a = static_cast<double>(hit_a) / n, f = static_cast<double>(hit) / n;
    EXPECT_NEAR(pa, f_a, 4.5 * std::sqrt(f_a * (1 - f_a) / n) + 1e-4) << i;
    EXPECT_NEAR(term, f, 4.5 * std::sqrt(f * (1 - f) / n) + 1e-4) << i;
    ++checked;
  }
  EXPECT_GT(checked, 15);
}

TEST(SharedDraw, AScaleFamilyInOneQuadratureIsTheWeightedSumOfItsMembers) {
  // A Gaussian scale mixture (covnet_gsm: one mean, covariance multipliers 1/16 .. 64) in one
  // quadrature against each member's own term and against the independent reference, chained
  // (the previous event a step behind) and not.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), step(-0.35, 0.35), rad(0.6, 1.0),
      grow(0.9, 1.15), weight(0.05, 1.0);
  const double multipliers[] = {1.0 / 16, 0.25, 1.0, 4.0, 16.0, 64.0};
  double worst_sum = 0.0, worst_ref = 0.0;
  int counted = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Matrix2d cov_p = randomCov(rng), cov = cov_p * grow(rng);
    const Eigen::Vector2d mu_p = drawPoint(pos, rng), mu = mu_p + drawPoint(step, rng);
    const Eigen::Vector2d p_prev = drawPoint(step, rng), p(0.0, 0.0);
    const double r_prev = i % 3 == 0 ? -1.0 : rad(rng), r = rad(rng);
    std::vector<ScaleComponent> members;
    double wsum = 0.0;
    for (double m : multipliers)
      if (i % 2 == 0 || m <= 4.0)
        members.push_back({m, weight(rng)}), wsum += members.back().weight;
    for (auto& m : members) m.weight /= wsum;
    double separate = 0.0, reference = 0.0, pd = 0.0;
    for (const auto& m : members) {
      const double pd_m = discProbability(core::Gaussian2(mu, m.scale * cov), p, r);
      pd += m.weight * pd_m;
      separate +=
          m.weight * sharedDrawDifference(mu, m.scale * cov, {p, p, r}, mu_p, m.scale * cov_p,
                                          {p_prev, p_prev, r_prev}, 1e-6 * pd_m + 1e-12);
      reference += m.weight * static_cast<double>(referenceTerm(
                                  mu, m.scale * cov, mu_p, m.scale * cov_p, p, r, p_prev, r_prev));
    }
    const double family =
        sharedDrawDifferenceScaled(mu, cov, {p, p, r}, mu_p, cov_p, {p_prev, p_prev, r_prev},
                                   members.data(), members.size(), 1e-4 * pd + 1e-12);
    // The same at the members' own accuracy: the sum itself, not the quadrature, is compared.
    const double tight =
        sharedDrawDifferenceScaled(mu, cov, {p, p, r}, mu_p, cov_p, {p_prev, p_prev, r_prev},
                                   members.data(), members.size(), 1e-7 * pd + 1e-13);
    ASSERT_GE(family, 0.0) << i;
    if (pd < 1e-9) continue;
    ++counted;
    worst_sum = std::max(worst_sum, std::abs(tight - separate) / pd);
    worst_ref = std::max(worst_ref, std::abs(family - reference) / pd);
    // An upper bound up to the quadrature: never below the reference by more than its error.
    EXPECT_GE(family, reference - 1e-3 * pd) << i;
  }
  std::cout << "[chain] " << counted << " scale families, largest |family - sum of members| / "
            << "P(D) " << worst_sum << ", against the reference " << worst_ref << "\n";
  EXPECT_GT(counted, 250);
  EXPECT_LT(worst_sum, 5e-5);  // both include their error estimates (1.4e-5 measured)
  EXPECT_LT(worst_ref, 5e-3);
  // One member of scale 1 and weight 1 is sharedDrawDifference itself, bit for bit.
  const Eigen::Matrix2d cov = randomCov(rng);
  const ScaleComponent one;
  const Capsule now{{0.1, 0.2}, {0.3, 0.1}, 0.7}, before{{0.0, 0.25}, {0.1, 0.2}, 0.65};
  EXPECT_EQ(sharedDrawDifferenceScaled({0.5, 0.4}, cov, now, {0.45, 0.42}, cov * 0.95, before, &one,
                                       1, 1e-6),
            sharedDrawDifference({0.5, 0.4}, cov, now, {0.45, 0.42}, cov * 0.95, before, 1e-6));
  for (const ScaleComponent& wrong : {ScaleComponent{std::nan(""), 1.0}, ScaleComponent{1.0, -0.1},
                                      ScaleComponent{1.0, std::nan("")}})
    EXPECT_EQ(sharedDrawDifferenceScaled({0.5, 0.4}, cov, now, {0.45, 0.42}, cov, before, &wrong, 1,
                                         1e-6),
              -1.0);
  EXPECT_EQ(
      sharedDrawDifferenceScaled({0.5, 0.4}, cov, now, {0.45, 0.42}, cov, before, &one, 0, 1e-6),
      -1.0);
  EXPECT_EQ(sharedDrawDifferenceScaled({0.5, 0.4}, cov, now, {0.45, 0.42}, cov, before, &one, 1,
                                       1e-6, std::nan("")),
            -1.0);
  const ScaleComponent bad{0.0, 1.0};
  EXPECT_EQ(
      sharedDrawDifferenceScaled({0.5, 0.4}, cov, now, {0.45, 0.42}, cov, before, &bad, 1, 1e-6),
      -1.0);
}

}  // namespace
}  // namespace covnav::collision
