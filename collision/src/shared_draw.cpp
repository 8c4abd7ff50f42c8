#include "covnav/collision/shared_draw.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "numerics.h"

namespace covnav::collision {

namespace {

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

// The roots t1 <= t2 of |c + t v|^2 = r^2, or false when the line misses the disc.
bool lineDiscRoots(const Eigen::Vector2d& c, const Eigen::Vector2d& v, double r, double* t1,
                   double* t2) {
  const double a = v.squaredNorm();
  if (!(a > 0.0)) return false;
  const double b = c.dot(v), q = c.squaredNorm() - r * r;
  const double disc = b * b - a * q;
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  *t1 = (-b - s) / a;
  *t2 = (-b + s) / a;
  return true;
}

// The interval [t1, t2] of t where o + t v lies in the capsule k, or false when it misses. The
// capsule is convex, so its trace on the line is one interval: the hull of the traces of its two
// end discs and of its straight part.
bool lineCapsule(const Eigen::Vector2d& o, const Eigen::Vector2d& v, const Capsule& k, double* t1,
                 double* t2) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, a, b;
  if (lineDiscRoots(o - k.a_m, v, k.radius_m, &a, &b)) lo = std::min(lo, a), hi = std::max(hi, b);
  const Eigen::Vector2d s = k.b_m - k.a_m;
  const double len = s.norm();
  if (len > 0.0) {
    if (lineDiscRoots(o - k.b_m, v, k.radius_m, &a, &b)) lo = std::min(lo, a), hi = std::max(hi, b);
    const Eigen::Vector2d u = s / len, c = o - k.a_m;
    // Straight part: 0 <= (c + t v).u <= len and |(c + t v) x u| <= r.
    double s_lo = -std::numeric_limits<double>::infinity(), s_hi = -s_lo;
    auto clip = [&](double p0, double p1, double lower,
                    double upper) {  // lower <= p0 + t p1 <= upper
      if (p1 == 0.0) {
        if (p0 < lower || p0 > upper) s_lo = 1.0, s_hi = 0.0;
        return;
      }
      double x = (lower - p0) / p1, y = (upper - p0) / p1;
      if (x > y) std::swap(x, y);
      s_lo = std::max(s_lo, x);
      s_hi = std::min(s_hi, y);
    };
    clip(c.dot(u), v.dot(u), 0.0, len);
    clip(cross(c, u), cross(v, u), -k.radius_m, k.radius_m);
    if (s_hi >= s_lo) lo = std::min(lo, s_lo), hi = std::max(hi, s_hi);
  }
  if (!(hi >= lo)) return false;
  *t1 = lo;
  *t2 = hi;
  return true;
}

double segmentDistance(const Eigen::Vector2d& p, const Capsule& k) {
  const Eigen::Vector2d s = k.b_m - k.a_m;
  const double l2 = s.squaredNorm();
  const double f = l2 > 0.0 ? std::clamp((p - k.a_m).dot(s) / l2, 0.0, 1.0) : 0.0;
  return (p - (k.a_m + f * s)).norm();
}

// Polar mass of a centred Gaussian along a ray with precision q = w' Sigma^-1 w, over t in [a, b]
// (without the 1 / (2 pi sqrt(det Sigma)) normaliser): (e^{-q a^2/2} - e^{-q b^2/2}) / q.
double rayMass(double q, double a, double b) {
  if (!(b > a)) return 0.0;
  const double ea = 0.5 * q * a * a, eb = 0.5 * q * b * b;
  return -std::exp(-ea) * std::expm1(ea - eb) / q;
}

// Lower Cholesky factor of a 2x2 SPD matrix; false when not SPD.
bool cholesky(const Eigen::Matrix2d& c, Eigen::Matrix2d* l) {
  if (!(c(0, 0) > 0.0)) return false;
  const double l00 = std::sqrt(c(0, 0)), l10 = c(0, 1) / l00, r = c(1, 1) - l10 * l10;
  if (!(r > 0.0)) return false;
  *l << l00, 0.0, l10, std::sqrt(r);
  return true;
}

// The arguments sharedDrawDifferenceScaled() needs: at least one member, each with a finite
// scale > 0 and a finite weight >= 0, and a finite relative tolerance >= 0.
bool validScaleArguments(const ScaleComponent* members, std::size_t n, double relative_tolerance) {
  if (n == 0 || members == nullptr || !(relative_tolerance >= 0.0) ||
      !std::isfinite(relative_tolerance))
    return false;
  for (std::size_t j = 0; j < n; ++j)
    if (!(members[j].scale > 0.0) || !std::isfinite(members[j].scale) ||
        !(members[j].weight >= 0.0) || !std::isfinite(members[j].weight))
      return false;
  return true;
}

// What chainMap() found of the previous capsule B.
enum class ChainCase { kBadCovariance, kContained, kOpen };

// The map to the previous interval, M = L_prev L^-1 (l = L, the factor of the current
// covariance), into *m, and whether the image of A and B are surely disjoint into *disjoint;
// kContained when the image of A lies inside B, kBadCovariance when cov_prev is not SPD.
ChainCase chainMap(const Eigen::Matrix2d& l, const Eigen::Vector2d& mu, const Capsule& a,
                   const Eigen::Vector2d& mu_prev, const Eigen::Matrix2d& cov_prev,
                   const Capsule& b, Eigen::Matrix2d* m, bool* disjoint) {
  Eigen::Matrix2d lp;
  if (!cholesky(cov_prev, &lp)) return ChainCase::kBadCovariance;
  *m = lp * l.inverse();
  // Largest singular value of M in closed form, for the containment tests: the image of A is
  // within a.radius_m * smax of the image of A's segment.
  const double fro2 = m->squaredNorm(), det = m->determinant();
  const double smax =
      std::sqrt(0.5 * (fro2 + std::sqrt(std::max(0.0, fro2 * fro2 - 4.0 * det * det))));
  const Eigen::Vector2d ea = *m * (a.a_m - mu) + mu_prev, eb = *m * (a.b_m - mu) + mu_prev;
  const double r = a.radius_m * smax;
  if (std::max(segmentDistance(ea, b), segmentDistance(eb, b)) + r <= b.radius_m)
    return ChainCase::kContained;
  const double gap = (0.5 * (ea + eb) - 0.5 * (b.a_m + b.b_m)).norm() - 0.5 * (eb - ea).norm() -
                     0.5 * (b.b_m - b.a_m).norm();
  *disjoint = gap > r + b.radius_m;
  return ChainCase::kOpen;
}

// The integral of ray(phi) over every direction when mu lies inside A, plus its error estimate:
// four panels from the direction of A's middle (kinks where B's trace begins and ends).
template <class Ray>
double integrateAround(const Ray& ray, const Eigen::Vector2d& mu, const Capsule& a,
                       double tolerance, double relative_tolerance) {
  detail::GaussKronrod15<double> gk(0.25 * tolerance, 64, relative_tolerance);  // four integrals
  double value = 0.0, error = 0.0;
  const Eigen::Vector2d d = 0.5 * (a.a_m + a.b_m) - mu;
  const double phi0 = d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
  for (int i = 0; i < 4; ++i) {
    value += gk.integrate(ray, phi0 + 0.5 * M_PI * (i - 2), phi0 + 0.5 * M_PI * (i - 1));
    error += gk.error();
  }
  return value + error;
}

// The integral of ray(phi) over the directions that meet A when mu lies outside it, plus its
// error estimate: A seen from mu is the hull of its end discs' cones (both < pi/2 wide).
template <class Ray>
double integrateCone(const Ray& ray, const Eigen::Vector2d& mu, const Capsule& a, double tolerance,
                     double relative_tolerance) {
  const Eigen::Vector2d d1 = a.a_m - mu, d2 = a.b_m - mu;
  const double phi1 = std::atan2(d1.y(), d1.x());
  const double al1 = std::asin(std::min(1.0, a.radius_m / d1.norm()));
  const double al2 = std::asin(std::min(1.0, a.radius_m / d2.norm()));
  const double delta = std::remainder(std::atan2(d2.y(), d2.x()) - phi1, 2.0 * M_PI);
  const double lo = std::min(-al1, delta - al2), hi = std::max(al1, delta + al2);
  const double centre = phi1 + 0.5 * (lo + hi), half = 0.5 * (hi - lo);
  // One integral over the whole cone (bisected at its centre first when one panel is not
  // accurate enough), with the two halves' share of the tolerance; phi = centre + half sin(psi)
  // removes the square-root behaviour at the tangent rays.
  detail::GaussKronrod15<double> whole(0.5 * tolerance, 64, relative_tolerance);
  auto f = [&](double psi) { return half * std::cos(psi) * ray(centre + half * std::sin(psi)); };
  const double value = whole.integrate(f, -0.5 * M_PI, 0.5 * M_PI);
  return value + whole.error();
}

}  // namespace

double sharedDrawDifference(const Eigen::Vector2d& mu, const Eigen::Matrix2d& cov, const Capsule& a,
                            const Eigen::Vector2d& mu_prev, const Eigen::Matrix2d& cov_prev,
                            const Capsule& b, double tolerance) {
  const ScaleComponent one;
  return sharedDrawDifferenceScaled(mu, cov, a, mu_prev, cov_prev, b, &one, 1, tolerance, 0.0);
}

double sharedDrawDifferenceScaled(const Eigen::Vector2d& mu, const Eigen::Matrix2d& cov,
                                  const Capsule& a, const Eigen::Vector2d& mu_prev,
                                  const Eigen::Matrix2d& cov_prev, const Capsule& b,
                                  const ScaleComponent* members, std::size_t n, double tolerance,
                                  double relative_tolerance) {
  if (!validScaleArguments(members, n, relative_tolerance)) return -1.0;
  Eigen::Matrix2d l;
  if (!cholesky(cov, &l)) return -1.0;
  if (!(a.radius_m > 0.0)) return 0.0;
  // x_prev = mu_prev + M (x - mu), M = L_prev L^-1: along the ray x = mu + t w the previous
  // position is mu_prev + t M w.
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  bool disjoint = true;
  if (b.radius_m >= 0.0) {
    switch (chainMap(l, mu, a, mu_prev, cov_prev, b, &m, &disjoint)) {
      case ChainCase::kBadCovariance:
        return -1.0;
      case ChainCase::kContained:
        return 0.0;  // A inside B: nothing new
      case ChainCase::kOpen:
        break;
    }
  }
  const double det_s = cov.determinant();
  const double pxx = cov(1, 1) / det_s, pxy = -cov(0, 1) / det_s, pyy = cov(0, 0) / det_s;
  const double norm = 1.0 / (2.0 * M_PI * l(0, 0) * l(1, 1));  // 1 / (2 pi sqrt(det Sigma))
  // Mass along the ray from mu in the unit direction w: the part of A not in B, summed over the
  // members (member j: precision / scale_j, normaliser / scale_j; the same trace on the ray).
  auto along = [&](const Eigen::Vector2d& w) {
    double t1, t2;
    if (!lineCapsule(mu, w, a, &t1, &t2)) return 0.0;
    t1 = std::max(t1, 0.0);
    if (!(t2 > t1)) return 0.0;
    const double q = pxx * w.x() * w.x() + 2.0 * pxy * w.x() * w.y() + pyy * w.y() * w.y();
    double e1, e2;
    const bool overlap = !disjoint && lineCapsule(mu_prev, m * w, b, &e1, &e2);
    double sum = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const double qj = q / members[j].scale;
      double mass = rayMass(qj, t1, t2);
      if (overlap) mass -= rayMass(qj, std::max(t1, e1), std::min(t2, e2));
      sum += members[j].weight * (norm / members[j].scale) * std::max(0.0, mass);
    }
    return sum;
  };
  auto ray = [&](double phi) { return along(Eigen::Vector2d(std::cos(phi), std::sin(phi))); };
  const double bound = segmentDistance(mu, a) <= a.radius_m
                           ? integrateAround(ray, mu, a, tolerance, relative_tolerance)
                           : integrateCone(ray, mu, a, tolerance, relative_tolerance);
  return std::clamp(bound, 0.0, 1.0);
}

}  // namespace covnav::collision
