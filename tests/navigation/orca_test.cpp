// Tests of ORCA's half-planes and linear programs (navigation/src/controllers/orca_lp.h): closed
// loops of discs that must not touch, and the programs' optima against independent brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "controllers/orca_lp.h"

namespace covnav::navigation {
namespace {

using detail::OrcaLine;
using detail::orcaLines;
using detail::OrcaNeighbour;
using detail::solveOrca;
using Vec = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;

double cross(const Vec& a, const Vec& b) { return a.x() * b.y() - a.y() * b.x(); }

double signedDistance(const OrcaLine& line, const Vec& v) {
  return cross(line.direction, v - line.point);
}

/// The largest violation of the lines at v (negative when v is strictly inside all of them).
double largestViolation(const std::vector<OrcaLine>& lines, const Vec& v) {
  double worst = -std::numeric_limits<double>::infinity();
  for (const OrcaLine& line : lines) worst = std::max(worst, -signedDistance(line, v));
  return worst;
}

bool insideAll(const std::vector<OrcaLine>& lines, const Vec& v, double tol) {
  return lines.empty() || largestViolation(lines, v) <= tol;
}

/// The half-plane {v : v . normal >= offset} as an OrcaLine (normal unit).
OrcaLine halfPlane(const Vec& normal, double offset) {
  OrcaLine line;
  line.point = offset * normal;
  line.direction = Vec(normal.y(), -normal.x());
  return line;
}

/// Uniform points in the disc of radius r.
std::vector<Vec> samplesInDisc(double r, int n, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec> out;
  for (int k = 0; k < n; ++k) {
    const double rho = r * std::sqrt(u(*rng)), phi = 2.0 * kPi * u(*rng);
    out.emplace_back(rho * std::cos(phi), rho * std::sin(phi));
  }
  return out;
}

/// The smallest distance between two points moving linearly: relative position x0 + t dv on
/// [0, t_end].
double closestOver(const Vec& x0, const Vec& dv, double t_end) {
  const double vv = dv.squaredNorm();
  const double t = vv > 0.0 ? std::clamp(-x0.dot(dv) / vv, 0.0, t_end) : 0.0;
  return (x0 + t * dv).norm();
}

/// Toward the goal at `speed`, slowing so as not to overshoot it within one step.
Vec preferredVelocity(const Vec& p, const Vec& goal, double speed_mps, double dt_s) {
  const Vec to = goal - p;
  const double dist = to.norm();
  if (dist < 1e-12) return Vec::Zero();
  return to / dist * std::min(speed_mps, dist / dt_s);
}

struct Disc {
  Vec p, v, goal;
};

OrcaNeighbour asNeighbour(const Disc& d, double radius_m, double responsibility) {
  OrcaNeighbour nb;
  nb.position = d.p;
  nb.velocity = d.v;
  nb.radius_m = radius_m;
  nb.responsibility = responsibility;
  return nb;
}

/// The exact closest-to-v_pref point of disc and lines by enumeration: the optimum is v_pref
/// clipped, the foot of v_pref on a line or on the circle, or a corner of two boundaries.
double bruteForceClosest(const std::vector<OrcaLine>& lines, double s, const Vec& pref) {
  std::vector<Vec> cand = {pref, pref.norm() > 0.0 ? Vec(pref.normalized() * s) : Vec::Zero()};
  for (const OrcaLine& a : lines) {
    const double t0 = (pref - a.point).dot(a.direction);
    cand.push_back(a.point + t0 * a.direction);
    const double b = a.point.dot(a.direction);
    const double disc = b * b - a.point.squaredNorm() + s * s;
    if (disc >= 0.0) {
      cand.push_back(a.point + (-b - std::sqrt(disc)) * a.direction);
      cand.push_back(a.point + (-b + std::sqrt(disc)) * a.direction);
    }
    for (const OrcaLine& c : lines) {
      const double den = cross(c.direction, a.direction);
      if (std::abs(den) < 1e-12) continue;
      cand.push_back(a.point + cross(c.direction, c.point - a.point) / den * a.direction);
    }
  }
  double best = std::numeric_limits<double>::infinity();
  for (const Vec& v : cand) {
    if (v.norm() <= s + 1e-9 && insideAll(lines, v, 1e-9)) best = std::min(best, (v - pref).norm());
  }
  return best;
}

TEST(Orca, TwoAgentsHeadOnPassWithoutContactAndShareTheAvoidance) {
  const double r = 0.3, v_max = 1.2, dt = 0.1, tau = 2.0;
  Disc a{{-4.0, 0.05}, Vec::Zero(), {4.0, -0.05}};
  Disc b{{4.0, -0.05}, Vec::Zero(), {-4.0, 0.05}};
  double closest = 1e9, dev_a = 0.0, dev_b = 0.0, mirror = 0.0;
  for (int step = 0; step < 100; ++step) {
    const Vec pref_a = preferredVelocity(a.p, a.goal, v_max, dt);
    const Vec pref_b = preferredVelocity(b.p, b.goal, v_max, dt);
    const Vec new_a =
        solveOrca(orcaLines(a.p, a.v, r, {asNeighbour(b, r, 0.5)}, tau, dt), v_max, pref_a);
    const Vec new_b =
        solveOrca(orcaLines(b.p, b.v, r, {asNeighbour(a, r, 0.5)}, tau, dt), v_max, pref_b);
    EXPECT_LE(new_a.norm(), v_max + 1e-9);
    EXPECT_LE(new_b.norm(), v_max + 1e-9);
    closest = std::min(closest, closestOver(b.p - a.p, new_b - new_a, dt));
    a.v = new_a;
    b.v = new_b;
    a.p += dt * a.v;
    b.p += dt * b.v;
    dev_a = std::max(dev_a, std::abs(a.p.y()));
    dev_b = std::max(dev_b, std::abs(b.p.y()));
    mirror = std::max(mirror, std::abs(a.p.y() + b.p.y()));
  }
  EXPECT_GE(closest, 2.0 * r - 1e-6);
  EXPECT_LT((a.p - a.goal).norm(), 0.3);
  EXPECT_LT((b.p - b.goal).norm(), 0.3);
  // Both swerved (well beyond the 5 cm start offsets), by the same amount, to opposite sides.
  EXPECT_GT(std::min(dev_a, dev_b), 0.15);
  EXPECT_LE(std::abs(dev_a - dev_b), 0.1 * std::max(dev_a, dev_b));
  EXPECT_LE(mirror, 0.1 * std::max(dev_a, dev_b));
}

TEST(Orca, AnAgentAloneGetsItsPreferredVelocity) {
  const std::vector<OrcaLine> none = orcaLines(Vec::Zero(), Vec(1.0, 0.0), 0.3, {}, 2.0, 0.1);
  EXPECT_TRUE(none.empty());
  bool feasible = false;
  const Vec v = solveOrca(none, 1.5, Vec(0.6, -0.8), &feasible);
  EXPECT_TRUE(feasible);
  EXPECT_NEAR((v - Vec(0.6, -0.8)).norm(), 0.0, 1e-12);
  const Vec clipped = solveOrca(none, 1.5, Vec(3.0, 4.0));
  EXPECT_NEAR((clipped - Vec(0.9, 1.2)).norm(), 0.0, 1e-12);
  // A far neighbour moving away leaves the preferred velocity alone.
  OrcaNeighbour far;
  far.position = Vec(10.0, 0.0);
  far.velocity = Vec(1.0, 0.0);
  const Vec pref(1.0, 0.2);
  const Vec kept = solveOrca(orcaLines(Vec::Zero(), pref, 0.3, {far}, 2.0, 0.1), 1.5, pref);
  EXPECT_NEAR((kept - pref).norm(), 0.0, 1e-12);
}

TEST(Orca, TheLinearProgramMeetsEveryHalfPlaneWhenFeasible) {
  // Parallel lines: the tighter of two facing the same way binds; a strip clips v_pref.
  const Vec tight =
      solveOrca({halfPlane(Vec(0.0, 1.0), 0.5), halfPlane(Vec(0.0, 1.0), 1.0)}, 2.0, Vec(0.3, 0.0));
  EXPECT_NEAR((tight - Vec(0.3, 1.0)).norm(), 0.0, 1e-12);
  bool strip_ok = false;
  const Vec strip = solveOrca({halfPlane(Vec(0.0, 1.0), 0.5), halfPlane(Vec(0.0, -1.0), -0.8)}, 2.0,
                              Vec(0.3, 2.0), &strip_ok);
  EXPECT_TRUE(strip_ok);
  EXPECT_NEAR((strip - Vec(0.3, 0.8)).norm(), 0.0, 1e-12);

  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double s = 2.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vec known = samplesInDisc(1.8, 1, &rng).front();
    std::vector<OrcaLine> lines;
    const int n = 1 + static_cast<int>(u(rng) * 8);
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * kPi * u(rng);
      const Vec normal(std::cos(phi), std::sin(phi));
      lines.push_back(halfPlane(normal, known.dot(normal) - u(rng)));  // `known` inside
    }
    const Vec pref = samplesInDisc(3.0, 1, &rng).front();
    bool feasible = false;
    const Vec v = solveOrca(lines, s, pref, &feasible);
    ASSERT_TRUE(feasible) << "trial " << trial;
    EXPECT_LE(v.norm(), s + 1e-9);
    for (const OrcaLine& line : lines) EXPECT_GE(signedDistance(line, v), -1e-9);
    EXPECT_NEAR((v - pref).norm(), bruteForceClosest(lines, s, pref), 1e-6) << "trial " << trial;
    for (const Vec& q : samplesInDisc(s, 2000, &rng)) {
      if (insideAll(lines, q, 0.0)) {
        EXPECT_GE((q - pref).norm(), (v - pref).norm() - 1e-6);
      }
    }
  }
}

TEST(Orca, AnInfeasibleProgramMinimisesTheLargestViolation) {
  // v_y >= 1 and v_y <= -1: the best is v_y = 0, violating both by 1; v_x is free, so the
  // optimum nearest v_pref is not asked for, only the violation.
  const std::vector<OrcaLine> opposite = {halfPlane(Vec(0.0, 1.0), 1.0),
                                          halfPlane(Vec(0.0, -1.0), 1.0)};
  bool feasible = true;
  const Vec v = solveOrca(opposite, 2.0, Vec(0.5, 0.7), &feasible);
  EXPECT_FALSE(feasible);
  EXPECT_NEAR(largestViolation(opposite, v), 1.0, 1e-9);
  EXPECT_LE(v.norm(), 2.0 + 1e-9);
  // A parallel strip with a gap: v_y >= 1 then v_y <= 0.5; the best is v_y = 0.75.
  const std::vector<OrcaLine> gap = {halfPlane(Vec(0.0, 1.0), 1.0),
                                     halfPlane(Vec(0.0, -1.0), -0.5)};
  const Vec g = solveOrca(gap, 2.0, Vec::Zero(), &feasible);
  EXPECT_FALSE(feasible);
  EXPECT_NEAR(g.y(), 0.75, 1e-9);
  // A line that misses the speed disc: as close to it as the disc allows.
  const Vec miss = solveOrca({halfPlane(Vec(0.6, 0.8), 3.0)}, 2.0, Vec::Zero(), &feasible);
  EXPECT_FALSE(feasible);
  EXPECT_NEAR((miss - Vec(1.2, 1.6)).norm(), 0.0, 1e-9);

  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int infeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<OrcaLine> lines;
    const int n = 2 + static_cast<int>(u(rng) * 7);
    for (int k = 0; k < n; ++k) {
      const double phi = 2.0 * kPi * u(rng);
      lines.push_back(halfPlane(Vec(std::cos(phi), std::sin(phi)), 3.0 * u(rng) - 0.5));
    }
    bool ok = true;
    const Vec w = solveOrca(lines, 1.5, samplesInDisc(2.0, 1, &rng).front(), &ok);
    if (ok) continue;
    ++infeasible;
    EXPECT_LE(w.norm(), 1.5 + 1e-9);
    const double got = largestViolation(lines, w);
    EXPECT_GT(got, -1e-9);  // it was infeasible, so something is violated (or touched)
    for (const Vec& q : samplesInDisc(1.5, 3000, &rng)) {
      EXPECT_LE(got, largestViolation(lines, q) + 1e-6) << "trial " << trial;
    }
  }
  EXPECT_GT(infeasible, 50);
}

TEST(Orca, ANonReactingNeighbourGetsTheWholeAvoidance) {
  // Exactly on the line the problem is mirror-symmetric and ORCA only slows the agent (the
  // known symmetric deadlock); a 5 cm offset of the start breaks the tie, as in a real scene.
  const double r = 0.3, v_max = 1.2, dt = 0.1, tau = 2.0;
  Disc agent{{-3.0, 0.05}, Vec::Zero(), {3.0, 0.05}};
  const Disc standing{Vec::Zero(), Vec::Zero(), Vec::Zero()};
  double closest = 1e9, deviation = 0.0;
  for (int step = 0; step < 80; ++step) {
    const Vec pref = preferredVelocity(agent.p, agent.goal, v_max, dt);
    const auto lines = orcaLines(agent.p, agent.v, r, {asNeighbour(standing, r, 1.0)}, tau, dt);
    bool feasible = false;
    agent.v = solveOrca(lines, v_max, pref, &feasible);
    ASSERT_TRUE(feasible) << "step " << step;
    // It alone makes the velocity safe for the whole horizon, not half of it.
    EXPECT_GE(closestOver(standing.p - agent.p, -agent.v, tau), 2.0 * r - 1e-9) << "step " << step;
    closest = std::min(closest, closestOver(standing.p - agent.p, -agent.v, dt));
    agent.p += dt * agent.v;
    deviation = std::max(deviation, std::abs(agent.p.y()));
  }
  EXPECT_GE(closest, 2.0 * r - 1e-6);
  EXPECT_GT(deviation, 0.5);  // it went round the whole combined radius on its own
  EXPECT_LT((agent.p - agent.goal).norm(), 0.3);
}

TEST(Orca, OverlappingDiscsArePushedApartWithinOneStep) {
  // Fast enough (4 m/s) that one step can undo the deepest overlap (0.6 m at 6 m/s relative).
  const double r = 0.3, dt = 0.1, tau = 2.0, v_max = 4.0;
  struct Case {
    Vec pa, va, pb, vb;
  };
  const std::vector<Case> cases = {
      {{0.0, 0.0}, {0.0, 0.0}, {0.4, 0.0}, {0.0, 0.0}},
      {{0.0, 0.0}, {0.5, 0.1}, {0.3, 0.25}, {-0.4, 0.0}},
      {{1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0 + 1e-4}, {0.0, 0.0}},
      {{0.0, 0.0}, {0.2, 0.0}, {0.1, 0.0}, {-0.8, 0.0}},  // closing at 1 m/s
  };
  for (const Case& c : cases) {
    OrcaNeighbour nb_b{c.pb, c.vb, r, 0.5}, nb_a{c.pa, c.va, r, 0.5};
    const auto line_a = orcaLines(c.pa, c.va, r, {nb_b}, tau, dt);
    const auto line_b = orcaLines(c.pb, c.vb, r, {nb_a}, tau, dt);
    // Both keep heading at each other if they could.
    bool feasible_a = false, feasible_b = false;
    const Vec new_a = solveOrca(line_a, v_max, (c.pb - c.pa).normalized(), &feasible_a);
    const Vec new_b = solveOrca(line_b, v_max, (c.pa - c.pb).normalized(), &feasible_b);
    ASSERT_TRUE(feasible_a && feasible_b);
    ASSERT_TRUE(new_a.allFinite() && new_b.allFinite());
    const Vec x = c.pb - c.pa, x_next = x + dt * (new_b - new_a);
    EXPECT_GT(x.dot(new_b - new_a), 0.0);  // the distance grows
    EXPECT_GT(x_next.norm(), x.norm());
    EXPECT_GE(x_next.norm(), 2.0 * r - 1e-9);  // and they are apart after one step
  }
  // Coincident centres: still a finite line and velocity.
  const auto same = orcaLines(Vec::Zero(), Vec::Zero(), r, {OrcaNeighbour{}}, tau, dt);
  ASSERT_EQ(same.size(), 1u);
  EXPECT_TRUE(same[0].point.allFinite() && same[0].direction.allFinite());
  EXPECT_TRUE(solveOrca(same, v_max, Vec(1.0, 0.0)).allFinite());
}

TEST(Orca, ReciprocalHalfPlanesExcludeEveryCollisionWithinTheHorizon) {
  // Any velocities the two agents pick in their own half-planes keep them apart for tau: the
  // relative velocity is then outside the truncated velocity obstacle. And an agent whose current
  // relative velocity is already safe keeps its current velocity permitted.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0), w(0.0, 1.0);
  const double tau = 2.0, dt = 0.1;
  for (int trial = 0; trial < 400; ++trial) {
    const double ra = 0.2 + 0.3 * w(rng), rb = 0.2 + 0.3 * w(rng);
    const Vec pa(u(rng), u(rng)), pb(u(rng), u(rng)), va(u(rng), u(rng)), vb(u(rng), u(rng));
    if ((pb - pa).norm() <= ra + rb) continue;
    const OrcaLine la = orcaLines(pa, va, ra, {OrcaNeighbour{pb, vb, rb, 0.5}}, tau, dt)[0];
    const OrcaLine lb = orcaLines(pb, vb, rb, {OrcaNeighbour{pa, va, ra, 0.5}}, tau, dt)[0];
    EXPECT_NEAR(la.direction.norm(), 1.0, 1e-12);
    EXPECT_NEAR((la.direction + lb.direction).norm(), 0.0, 1e-9);  // mirror images
    if (closestOver(pb - pa, vb - va, tau) >= ra + rb) {
      EXPECT_GE(signedDistance(la, va), -1e-9);
    } else {
      EXPECT_LT(signedDistance(la, va), 1e-9);
    }
    for (int k = 0; k < 50; ++k) {
      Vec a = la.point + 4.0 * u(rng) * la.direction, b = lb.point + 4.0 * u(rng) * lb.direction;
      a += 2.0 * w(rng) * Vec(-la.direction.y(), la.direction.x());  // into the half-plane
      b += 2.0 * w(rng) * Vec(-lb.direction.y(), lb.direction.x());
      EXPECT_GE(closestOver(pb - pa, b - a, tau), ra + rb - 1e-9) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace covnav::navigation
