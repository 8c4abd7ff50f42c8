#pragma once

// A second reference for the disc probability, sharing no code with the collision module:
// quadrature in world-frame polar coordinates about the disc centre p, with the density written
// through the Cholesky factor L of Sigma (Sigma = L L'). Along the ray p + r u(theta) the exponent
// |L^-1 (p - mu + r u)|^2 is quadratic in r, so the radial integral over [0, R] is done in closed
// form; the angle is integrated by globally adaptive Gauss-Kronrod (7-15) in long double, with
// the angle toward the mean as a breakpoint.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

#include "covnav/core/gaussian2.h"

namespace covnav::test {

namespace polar_detail {

using Real = long double;

struct Setup {
  Real l00, l10, l11;  // Cholesky factor of Sigma
  Real cx, cy;         // p - mu
  Real radius;
};

/// Solves L z = v (forward substitution).
inline void whiten(const Setup& s, Real vx, Real vy, Real* zx, Real* zy) {
  *zx = vx / s.l00;
  *zy = (vy - s.l10 * *zx) / s.l11;
}

/// The integral over r in [0, R] of r exp(-|L^-1 (c + r u)|^2 / 2), u = (cos t, sin t).
inline Real radial(const Setup& s, Real t) {
  Real ux, uy, qx, qy;
  whiten(s, std::cos(t), std::sin(t), &ux, &uy);
  whiten(s, s.cx, s.cy, &qx, &qy);
  const Real a = ux * ux + uy * uy;  // > 0
  const Real b = ux * qx + uy * qy;
  const Real q = qx * qx + qy * qy;
  const Real beta = b / a;
  const Real m = std::max(Real(0), q - b * b / a);  // whitened distance^2 of the ray's line
  const Real R = s.radius;
  // With s = r + beta: integral of (s - beta) exp(-a s^2 / 2) over [beta, R + beta].
  const Real h = std::sqrt(a / 2);
  const Real lo = beta, hi = R + beta;
  const Real e_part = (std::exp(-a * lo * lo / 2) - std::exp(-a * hi * hi / 2)) / a;
  // erf(hi h) - erf(lo h), with erfc where both are large and of one sign (no cancellation).
  Real erf_diff;
  if (lo * h > 3) {
    erf_diff = std::erfc(lo * h) - std::erfc(hi * h);
  } else if (hi * h < -3) {
    erf_diff = std::erfc(-hi * h) - std::erfc(-lo * h);
  } else {
    erf_diff = std::erf(hi * h) - std::erf(lo * h);
  }
  const Real g_part = beta * std::sqrt(M_PIl / (2 * a)) * erf_diff;
  return std::exp(-m / 2) * (e_part - g_part);
}

struct Panel {
  Real a, b, value, error;
  bool operator<(const Panel& o) const { return error < o.error; }
};

inline Panel kronrod(const Setup& s, Real a, Real b) {
  static const Real xk[8] = {
      0.991455371120812639206854697526329L, 0.949107912342758524526189684047851L,
      0.864864423359769072789712788640926L, 0.741531185599394439863864773280788L,
      0.586087235467691130294144845693013L, 0.405845151377397166906606412076961L,
      0.207784955007898467600689403773245L, 0.0L};
  static const Real wk[8] = {
      0.022935322010529224963732008058970L, 0.063092092629978553290700663189204L,
      0.104790010322250183839876322541518L, 0.140653259715525918745189590510238L,
      0.169004726639267902826583426598550L, 0.190350578064785409913256402421014L,
      0.204432940075298892414161999234649L, 0.209482141084727828012999174891714L};
  static const Real wg[4] = {
      0.129484966168869693270611432679082L, 0.279705391489276667901467771423780L,
      0.381830050505118944950369775488975L, 0.417959183673469387755102040816327L};
  const Real c = (a + b) / 2, h = (b - a) / 2;
  Real k = wk[7] * radial(s, c), g = wg[3] * radial(s, c);
  for (int i = 0; i < 7; ++i) {
    const Real f = radial(s, c - h * xk[i]) + radial(s, c + h * xk[i]);
    k += wk[i] * f;
    if (i % 2 == 1) g += wg[i / 2] * f;
  }
  return {a, b, k * h, std::abs((k - g) * h)};
}

}  // namespace polar_detail

/// P(|x - p| <= R) for x ~ g by the polar quadrature above (absolute tolerance ~1e-15).
inline double discProbabilityPolar(const core::Gaussian2& g, const Eigen::Vector2d& p, double R) {
  using namespace polar_detail;
  if (R <= 0) return 0.0;
  const Eigen::Matrix<Real, 2, 2> cov = g.cov().cast<Real>();
  Setup s;
  s.l00 = std::sqrt(cov(0, 0));
  s.l10 = cov(1, 0) / s.l00;
  s.l11 = std::sqrt(cov(1, 1) - s.l10 * s.l10);
  s.cx = static_cast<Real>(p.x()) - static_cast<Real>(g.mean().x());
  s.cy = static_cast<Real>(p.y()) - static_cast<Real>(g.mean().y());
  s.radius = R;
  // Breakpoints: 32 equal panels, plus the direction from p toward the mean.
  std::vector<Real> cuts;
  const int n0 = 32;
  for (int i = 0; i <= n0; ++i) cuts.push_back(2 * M_PIl * i / n0);
  if (s.cx != 0 || s.cy != 0) {
    Real t = std::atan2(-s.cy, -s.cx);
    if (t < 0) t += 2 * M_PIl;
    cuts.push_back(t);
  }
  std::sort(cuts.begin(), cuts.end());
  std::priority_queue<Panel> queue;
  Real total = 0, err = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] - cuts[i] <= 0) continue;
    const Panel pn = kronrod(s, cuts[i], cuts[i + 1]);
    total += pn.value;
    err += pn.error;
    queue.push(pn);
  }
  const Real norm = 2 * M_PIl * s.l00 * s.l11;  // 2 pi sqrt(det Sigma)
  for (int it = 0; it < 20000 && err > 1e-16L * norm; ++it) {
    const Panel worst = queue.top();
    queue.pop();
    const Real mid = (worst.a + worst.b) / 2;
    const Panel left = kronrod(s, worst.a, mid), right = kronrod(s, mid, worst.b);
    total += left.value + right.value - worst.value;
    err += left.error + right.error - worst.error;
    queue.push(left);
    queue.push(right);
  }
  return std::clamp(static_cast<double>(total / norm), 0.0, 1.0);
}

}  // namespace covnav::test
