#include "covnav/collision/disc_probability.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "check_query.h"
#include "covnav/collision/normal_tail.h"
#include "covnav/core/error.h"
#include "eigen2.h"
#include "mills_ratio.h"
#include "numerics.h"

namespace covnav::collision {

namespace detail {

/// The disc problem in the whitened eigen frame of Sigma. With Sigma = l1 u1 u1' + l2 u2 u2'
/// (l1 >= l2) and w_i = u_i.(x - mu) / sqrt(l_i), w ~ N(0, I) and the disc becomes the ellipse
/// with centre e = (u1.c / s1, u2.c / s2), c = p - mu, and semi-axes R / s1 <= R / s2. Quantities
/// marked "/l1" are divided by l1 so that nothing overflows for tiny or huge covariances.
struct DiscGeometry {
  double s1 = 1.0, s2 = 1.0;  ///< sqrt(l1) >= sqrt(l2), metres
  Eigen::Vector2d u1{1.0, 0.0}, u2{0.0, 1.0};
  double c_norm = 0.0;  ///< |p - mu|, metres
  double e1 = 0.0, e2 = 0.0;
  double radius = 0.0;
  double q = 1.0;      ///< l2 / l1 in (0, 1]
  double rr = 0.0;     ///< R^2 / l1
  double gamma = 0.0;  ///< (|c|^2 - R^2) / l1: negative when mu is inside the disc
};

void checkQuery(const Eigen::Vector2d& p_world, double radius_m, const char* who) {
  if (!p_world.allFinite()) {
    std::ostringstream os;
    os << who << ": the disc centre is not finite (" << p_world.x() << ", " << p_world.y() << ")";
    throw Error(os.str());
  }
  if (!(radius_m >= 0.0) || !std::isfinite(radius_m)) {
    std::ostringstream os;
    os << who << ": the radius must be finite and >= 0 m, got " << radius_m;
    throw Error(os.str());
  }
}

namespace {

constexpr double kPi = 3.14159265358979323846;

/// eigen2() of eigen2.h on Eigen types.
void eigen2(const Eigen::Matrix2d& cov, double* l1, double* l2, Eigen::Vector2d* u1) {
  detail::eigen2(cov(0, 0), cov(0, 1), cov(1, 1), l1, l2, &u1->x(), &u1->y());
}

}  // namespace

DiscGeometry makeGeometry(const core::Gaussian2& g, const Eigen::Vector2d& p, double radius) {
  DiscGeometry geo;
  double l1, l2;
  eigen2(g.cov(), &l1, &l2, &geo.u1);
  if (!(l2 > 0.0)) l2 = l1 * 1e-300;  // rounding of a numerically singular but SPD matrix
  geo.u2 = Eigen::Vector2d(-geo.u1.y(), geo.u1.x());
  geo.s1 = std::sqrt(l1);
  geo.s2 = std::sqrt(l2);
  geo.q = l2 / l1;
  geo.radius = radius;
  const Eigen::Vector2d c = p - g.mean();
  geo.c_norm = c.norm();
  geo.e1 = geo.u1.dot(c) / geo.s1;
  geo.e2 = geo.u2.dot(c) / geo.s2;
  const double cr = geo.c_norm / geo.s1, rn = radius / geo.s1;
  geo.rr = rn * rn;
  geo.gamma = (cr - rn) * (cr + rn);
  return geo;
}

namespace {

constexpr double kInvSqrt2Pi = 0.398942280401432677939946059934381868;

constexpr double kInv2Pi = 0.159154943091895335768883763372514362;

/// phi(y) [Phi(e + h) - Phi(e - h)] for h >= 0, the trapezoid's integrand without its Jacobian.
/// Each normal tail is written phi * M (Mills ratio) and its exponent merged with phi(y)'s, so a
/// node costs one or two exp calls; tails below 1e-18 of the kept terms are skipped. A Taylor
/// series for small h keeps the relative accuracy of tiny discs (truncation < 1e-15 relative).
double weightedBand(const double* mills, double y, double e, double h) {
  const double y2 = y * y;
  if (h < 1e-3) {
    return kInv2Pi * std::exp(-0.5 * (y2 + e * e)) * 2.0 * h * (1.0 + (e * e - 1.0) * h * h / 6.0);
  }
  const double a = e - h, b = e + h, a2 = a * a, b2 = b * b;
  if (a >= 0.0) {  // both ends in the upper tail: Q(a) - Q(b)
    double v = std::exp(-0.5 * (y2 + a2)) * millsRatioFast(mills, a);
    if (b2 - a2 < 84.0) v -= std::exp(-0.5 * (y2 + b2)) * millsRatioFast(mills, b);
    return kInv2Pi * v;
  }
  if (b <= 0.0) {  // both in the lower tail: Q(-b) - Q(-a)
    double v = std::exp(-0.5 * (y2 + b2)) * millsRatioFast(mills, -b);
    if (a2 - b2 < 84.0) v -= std::exp(-0.5 * (y2 + a2)) * millsRatioFast(mills, -a);
    return kInv2Pi * v;
  }
  // a < 0 < b: 1 - Q(-a) - Q(b)
  double v = kInvSqrt2Pi * std::exp(-0.5 * y2);
  if (a2 < 84.0) v -= kInv2Pi * std::exp(-0.5 * (y2 + a2)) * millsRatioFast(mills, -a);
  if (b2 < 84.0) v -= kInv2Pi * std::exp(-0.5 * (y2 + b2)) * millsRatioFast(mills, b);
  return v;
}

// ---- fast path: trapezoid rule over the ellipse angle -------------------------------------
//
// In the whitened eigen frame the disc is the ellipse w = e + (a1 sin t, -a2 cos t) scaled into
// chords: for the outer coordinate y = e2 - a2 cos(t) the inner coordinate spans
// e1 +- a1 sin(t), so
//   P = integral_0^pi phi(e2 - a2 cos t) a2 sin t [Phi(e1 + a1 sin t) - Phi(e1 - a1 sin t)] dt.
// The integrand is analytic and even about t = 0 and t = pi (no square-root end points), and it
// is negligible where |y| > kClip, so the trapezoid rule on the sub-range |y| <= kClip converges
// like the trapezoid rule for a Gaussian on the real line: spectrally. Nested doubling from a
// spacing of about kFirstSpacing standard deviations along y gives the error estimate.

constexpr double kClip = 8.0;          // outer mass beyond |y| = 8: 2 Q(8) = 1.2e-15
constexpr double kFirstSpacing = 0.9;  // first node spacing along y, in standard deviations
constexpr double kAbsTol = 1e-9;       // accept when two levels differ by less than this ...
constexpr double kRelTol = 1e-7;       // ... or by this fraction of the value
constexpr int kMaxNodes = 4096;

bool ellipseAngleTrapezoid(const DiscGeometry& geo, double* p, int* evals) {
  const double a1 = geo.radius / geo.s1, a2 = geo.radius / geo.s2;
  const double e1 = geo.e1, e2 = geo.e2;
  const double c_hi = std::min(1.0, (e2 + kClip) / a2), c_lo = std::max(-1.0, (e2 - kClip) / a2);
  if (!(c_hi > c_lo)) {  // the ellipse lies beyond |y| = kClip
    *p = 0.0;
    return true;
  }
  const double t_a = std::acos(c_hi), t_b = std::acos(c_lo);
  const double* mills = millsTable();
  // Angles are t = t0 + d with |d| <= half. Keeping (sin d, 1 - cos d) instead of (cos t, sin t)
  // makes the rounding of y = e2 - a2 cos t scale with the window, not with a2 (which reaches
  // 1e12 for tiny covariances).
  const double t0 = 0.5 * (t_a + t_b), half = 0.5 * (t_b - t_a);
  const double c0 = std::cos(t0), s0 = std::sin(t0);
  const double y0 = e2 - a2 * c0;
  auto f = [&](double sin_d, double vers_d) {  // vers_d = 1 - cos d
    const double y = y0 + a2 * (s0 * sin_d + c0 * vers_d);
    const double sin_t = s0 - s0 * vers_d + c0 * sin_d;
    return a2 * sin_t * weightedBand(mills, y, e1, a1 * sin_t);
  };
  auto versine = [](double d) {
    const double h = std::sin(0.5 * d);
    return 2.0 * h * h;
  };
  const double span = 2.0 * half;
  int n = static_cast<int>(std::min<double>(kMaxNodes, std::ceil(span * a2 / kFirstSpacing)));
  n = std::max(n, 8);
  double step = span / n;
  const double sin_half = std::sin(half), vers_half = versine(half);
  double sum = 0.5 * (f(-sin_half, vers_half) + f(sin_half, vers_half));
  // Rotation by the node step as (sin, 1 - cos); rotate() applies it to (sin d, 1 - cos d) with
  // rounding relative to those small quantities.
  double ss = std::sin(step), vs = versine(step);
  auto rotate = [&](double* sd, double* vd) {
    const double sd_next = *sd * (1.0 - vs) + (1.0 - *vd) * ss;
    *vd = *vd + vs - *vd * vs + *sd * ss;
    *sd = sd_next;
  };
  // Adds f at d = start + step, start + 2 step, ... (count nodes) from (sin, vers) of `start`.
  auto add = [&](double sd, double vd, int count) {
    for (int k = 0; k < count; ++k) {
      rotate(&sd, &vd);
      sum += f(sd, vd);
    }
    *evals += count;
  };
  add(-sin_half, vers_half, n - 1);
  *evals += 2;
  double estimate = sum * step;
  while (2 * n <= kMaxNodes) {
    // Halve the step; the half-angle formulas keep the relative accuracy (cos(s/2) from vers(s)).
    const double ss_old = ss, vs_old = vs;
    const double c_half = std::sqrt(1.0 - 0.5 * vs_old);
    const double ss_half = ss_old / (2.0 * c_half), vs_half = vs_old / (2.0 * (1.0 + c_half));
    step *= 0.5;
    // The new nodes are -half + step, -half + 3 step, ...: the first one a half step in, then
    // strides of the old step.
    double sd = -sin_half, vd = vers_half;
    ss = ss_half;
    vs = vs_half;
    rotate(&sd, &vd);
    sum += f(sd, vd);
    ss = ss_old;
    vs = vs_old;
    add(sd, vd, n - 1);
    *evals += 1;
    ss = ss_half;
    vs = vs_half;
    n *= 2;
    const double refined = sum * step;
    if (std::abs(refined - estimate) <= std::max(kAbsTol, kRelTol * std::abs(refined))) {
      *p = refined;
      return true;
    }
    estimate = refined;
  }
  return false;
}

}  // namespace

// ---- robust path: Cartesian integral in the whitened eigen frame ----------------------------
//
// P = integral over the outer whitened coordinate y of phi(y) [Phi(e_i + h(y)) - Phi(e_i - h(y))]
// with h(y) the inner half chord of the ellipse. The outer range is clipped to [-L, L]; where it
// ends at the ellipse, y = end -+ s^2 removes the square-root singularity of h.
template <typename Real>
Real cartesianProbability(const DiscGeometry& geo, bool outer_minor, Real tolerance, Real clip,
                          int max_panels, int* evals) {
  const Real s_o = outer_minor ? geo.s2 : geo.s1, s_i = outer_minor ? geo.s1 : geo.s2;
  const Real e_o = outer_minor ? geo.e2 : geo.e1, e_i = outer_minor ? geo.e1 : geo.e2;
  const Real a_o = Real(geo.radius) / s_o;  // outer semi-axis of the whitened ellipse
  const Real ratio = s_o / s_i;             // inner semi-axis / outer semi-axis
  const Real lo = e_o - a_o, hi = e_o + a_o, width = Real(2) * a_o;
  const Real ya = std::max(-clip, lo), yb = std::min(clip, hi);
  if (!(yb > ya)) return Real(0);
  const Real inv_sqrt_2pi = Real(0.398942280401432677939946059934381868L);
  auto phi = [&](Real y) { return inv_sqrt_2pi * std::exp(Real(-0.5) * y * y); };
  auto band = [&](Real h) { return normalInterval<Real>(e_i - h, e_i + h); };
  GaussKronrod15<Real> quad(tolerance, max_panels);
  // Plain variable: h = ratio * sqrt((hi - y)(y - lo)).
  auto plain = [&](Real y) {
    const Real u = std::max(Real(0), (hi - y) * (y - lo));
    return phi(y) * band(ratio * std::sqrt(u));
  };
  // Substituted near an end of the ellipse: y = end -+ s^2, (end distance) = s^2.
  auto near_hi = [&](Real s) {
    const Real y = hi - s * s;
    const Real h = ratio * s * std::sqrt(std::max(Real(0), width - s * s));
    return Real(2) * s * phi(y) * band(h);
  };
  auto near_lo = [&](Real s) {
    const Real y = lo + s * s;
    const Real h = ratio * s * std::sqrt(std::max(Real(0), width - s * s));
    return Real(2) * s * phi(y) * band(h);
  };
  const bool lo_end = lo >= -clip, hi_end = hi <= clip;
  Real result = 0;
  if (lo_end && hi_end) {
    const Real mid = Real(0.5) * (ya + yb);
    result = quad.integrate(near_lo, Real(0), std::sqrt(mid - lo)) +
             quad.integrate(near_hi, Real(0), std::sqrt(hi - mid));
  } else if (lo_end) {
    result = quad.integrate(near_lo, Real(0), std::sqrt(yb - lo));
  } else if (hi_end) {
    result = quad.integrate(near_hi, Real(0), std::sqrt(hi - ya));
  } else {
    // Split at the density's peak when it lies inside the range.
    if (ya < 0 && yb > 0) {
      result = quad.integrate(plain, ya, Real(0)) + quad.integrate(plain, Real(0), yb);
    } else {
      result = quad.integrate(plain, ya, yb);
    }
  }
  *evals += quad.evaluations();
  return result;
}

}  // namespace detail

namespace {

using detail::DiscGeometry;
using Path = DiscProbabilityInfo::Path;

double clamp01(double p) { return std::clamp(p, 0.0, 1.0); }

/// |p - mu| - R accurate to a few ulps of the gap itself (not of R): p - mu by TwoSum, the squares
/// by FMA products and a compensated sum, then (|c|^2 - R^2) / (|c| + R).
double accurateGap(const Eigen::Vector2d& p, const Eigen::Vector2d& mu, double radius) {
  auto two_sum = [](double a, double b, double* err) {
    const double s = a + b, bb = s - a;
    *err = (a - (s - bb)) + (b - bb);
    return s;
  };
  double ex, ey;
  const double cx = two_sum(p.x(), -mu.x(), &ex), cy = two_sum(p.y(), -mu.y(), &ey);
  const double xx = cx * cx, yy = cy * cy, rr = radius * radius;
  const double exx = std::fma(cx, cx, -xx), eyy = std::fma(cy, cy, -yy),
               err = std::fma(radius, radius, -rr);
  double e1, e2;
  const double s1 = two_sum(xx, yy, &e1);
  const double s2 = two_sum(s1, -rr, &e2);
  const double num = s2 + (e1 + e2 + exx + eyy - err + 2.0 * (cx * ex + cy * ey));
  return num / (std::hypot(cx, cy) + radius);
}

/// The half-plane limit Q((|c| - R) / sigma_n), used once the disc boundary is flat at the
/// covariance's scale: the sliver between the circle and its tangent at the point nearest to mu
/// is at most w^2 / R thick at lateral offset w, so (with |Phi(a + b) - Phi(a)| <= b /
/// sqrt(2 pi) and E w^2 <= s1^2) its mass is below 0.4 s1^2 / (R s2). See docs/collision.md.
double flatLimit(const DiscGeometry& geo, const core::Gaussian2& g, const Eigen::Vector2d& p) {
  if (geo.c_norm == 0.0) return 1.0;
  // n = c / |c| in the eigen frame: (n.u1, n.u2) = (e1 s1, e2 s2) / |c|.
  const double n1 = geo.e1 * geo.s1 / geo.c_norm, n2 = geo.e2 * geo.s2 / geo.c_norm;
  const double sigma_n = geo.s1 * std::sqrt(n1 * n1 + geo.q * n2 * n2);
  return normalUpperTail(accurateGap(p, g.mean(), geo.radius) / sigma_n);
}

}  // namespace

double discProbability(const core::Gaussian2& g, const Eigen::Vector2d& p_world, double radius_m,
                       DiscProbabilityInfo* info) {
  detail::checkQuery(p_world, radius_m, "discProbability");
  DiscProbabilityInfo local;
  DiscProbabilityInfo& out = info ? *info : local;
  out = DiscProbabilityInfo{};
  if (radius_m == 0.0) return 0.0;
  // Far outside or deep inside (more than 40 sigma_max from the boundary): P < exp(-800).
  const Eigen::Vector2d c = p_world - g.mean();
  const double s_max = std::sqrt(std::max(g.cov()(0, 0), g.cov()(1, 1)) * 2.0);
  if (std::max(std::abs(c.x()), std::abs(c.y())) > radius_m + 40.0 * s_max) return 0.0;
  if (std::abs(c.x()) + std::abs(c.y()) < radius_m - 40.0 * s_max) return 1.0;
  const DiscGeometry geo = detail::makeGeometry(g, p_world, radius_m);
  // Flat limit, error below 0.4 s1^2 / (R s2) <= 2e-10 (see flatLimit).
  if ((radius_m / geo.s1) * (geo.s2 / geo.s1) >= 2e9) {
    out.path = Path::kFlat;
    return clamp01(flatLimit(geo, g, p_world));
  }
  double p = 0.0;
  out.path = Path::kTrapezoid;
  if (detail::ellipseAngleTrapezoid(geo, &p, &out.evaluations) && std::isfinite(p)) {
    return clamp01(p);
  }
  out.path = Path::kAdaptive;
  p = detail::cartesianProbability<double>(geo, true, 1e-12, 9.0, 2000, &out.evaluations);
  return clamp01(p);
}

double discProbability(const core::GaussianMixture2& m, const Eigen::Vector2d& p_world,
                       double radius_m) {
  double p = 0.0;
  for (const auto& comp : m.components()) {
    p += comp.weight * discProbability(comp.gaussian, p_world, radius_m);
  }
  return clamp01(p);
}

double discProbabilityReference(const core::Gaussian2& g, const Eigen::Vector2d& p_world,
                                double radius_m) {
  detail::checkQuery(p_world, radius_m, "discProbabilityReference");
  if (radius_m == 0.0) return 0.0;
  const DiscGeometry geo = detail::makeGeometry(g, p_world, radius_m);
  int evals = 0;
  const long double p =
      detail::cartesianProbability<long double>(geo, true, 1e-15L, 10.0L, 20000, &evals);
  return clamp01(static_cast<double>(p));
}

double halfPlaneBound(const core::Gaussian2& g, const Eigen::Vector2d& p_world, double radius_m) {
  detail::checkQuery(p_world, radius_m, "halfPlaneBound");
  if (radius_m == 0.0) return 0.0;
  const Eigen::Vector2d c = p_world - g.mean();
  const double dist = c.norm();
  const Eigen::Matrix2d& s = g.cov();
  double var_n;
  if (dist > 0.0) {
    const Eigen::Vector2d n = c / dist;
    var_n = n.x() * n.x() * s(0, 0) + 2.0 * n.x() * n.y() * s(0, 1) + n.y() * n.y() * s(1, 1);
  } else {
    const double hd = 0.5 * (s(0, 0) - s(1, 1));
    const double l1 = 0.5 * (s(0, 0) + s(1, 1)) + std::sqrt(hd * hd + s(0, 1) * s(0, 1));
    // p = mu: every direction gives Phi(R / sqrt(n' Sigma n)); the largest variance, along the
    // major axis, gives the smallest (tightest) bound Phi(R / s1).
    var_n = l1;
  }
  return clamp01(normalUpperTail((dist - radius_m) / std::sqrt(var_n)));
}

double annulusBound(const core::Gaussian2& g, const Eigen::Vector2d& p_world, double radius_m) {
  detail::checkQuery(p_world, radius_m, "annulusBound");
  if (radius_m == 0.0) return 0.0;
  const Eigen::Matrix2d& s = g.cov();
  const double hd = 0.5 * (s(0, 0) - s(1, 1));
  const double l1 = 0.5 * (s(0, 0) + s(1, 1)) + std::sqrt(hd * hd + s(0, 1) * s(0, 1));
  const double l_min = g.det() / l1;
  const double rho = radius_m / std::sqrt(l_min);
  const double d = std::sqrt(g.mahalanobisSq(p_world));
  if (d <= rho) return clamp01(-std::expm1(-0.5 * (d + rho) * (d + rho)));
  const double lo = d - rho;
  // exp(-lo^2/2) - exp(-hi^2/2) with hi^2 - lo^2 = 4 d rho.
  return clamp01(std::exp(-0.5 * lo * lo) * -std::expm1(-2.0 * d * rho));
}

MonteCarloEstimate discProbabilityMonteCarlo(const core::Gaussian2& g,
                                             const Eigen::Vector2d& p_world, double radius_m,
                                             std::size_t samples, std::uint64_t seed) {
  detail::checkQuery(p_world, radius_m, "discProbabilityMonteCarlo");
  if (samples == 0) throw Error("discProbabilityMonteCarlo: need at least one sample");
  const Eigen::Matrix2d chol = g.cov().llt().matrixL();
  detail::Rng rng(seed);
  const double r2 = radius_m * radius_m;
  std::size_t hits = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const Eigen::Vector2d z(rng.normal(), rng.normal());
    const Eigen::Vector2d x = g.mean() + chol * z;
    if ((x - p_world).squaredNorm() <= r2) ++hits;
  }
  MonteCarloEstimate est;
  est.samples = samples;
  est.probability = static_cast<double>(hits) / static_cast<double>(samples);
  est.std_error =
      std::sqrt(est.probability * (1.0 - est.probability) / static_cast<double>(samples));
  return est;
}

}  // namespace covnav::collision
