#pragma once

// The batch disc-probability and bound kernels, written once over a SIMD traits class S and
// instantiated by batch_risk_sse2.cpp and batch_risk_avx2.cpp, each compiled with its own
// instruction-set flags. Everything here has internal linkage (an anonymous namespace) and uses
// only intrinsics, plain arithmetic and C math functions, so no function compiled for one
// instruction set can be chosen by the linker for the other. Method and error analysis:
// docs/collision.md ("Batch API").
//
// S provides: V (a vector of S::kLanes doubles), set1, load, store, add, sub, mul, div, sqrt, min,
// max, fma(a, b, c) = a b + c, fnma(a, b, c) = c - a b, abs, copySign(magnitude, sign),
// negSelect(s, a, b) (a where s has its sign bit set, else b), select(mask, a, b), lessEqual,
// equal, greater (masks), pow2(k) (2^k for integral k in [-1022, 1023]) and
// millsRows(table, x, &dx, c) (the 8 Taylor coefficients of each lane's Mills-table interval and
// the offset from its centre).

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "batch_risk_abi.h"
#include "eigen2.h"

namespace covnav::collision::detail {
namespace {

constexpr double kBatchPi = 3.14159265358979323846;
constexpr double kBatchInvSqrt2Pi = 0.398942280401432677939946059934381868;
constexpr double kBatchInv2Pi = 0.159154943091895335768883763372514362;
constexpr double kLog2e = 1.4426950408889634073599246810018921;
constexpr double kLn2Hi = 0x1.62e42p-1;  // 32 trailing zero bits: k * kLn2Hi is exact
constexpr double kLn2Lo = 0x1.fdf473de6af28p-22;
constexpr double kRoundMagic = 0x1.8p52;  // x + magic - magic rounds x to an integer

/// Node count of the batch midpoint rule: span * a2 + kBatchExtraNodes (span the angle window, a2
/// the major semi-axis of the whitened ellipse, so span * a2 bounds the window's extent along the
/// outer coordinate in standard deviations), at least kBatchMinNodes, rounded up to a multiple of
/// 4. On 3000 pedestrian-like cases span * a2 + 6 nodes already reached 1e-11 against the
/// reference in every case (docs/collision.md); the one more is margin.
constexpr double kBatchExtraNodes = 7.0;
constexpr double kBatchClip = 7.5;  // outer mass beyond |y| = 7.5: 2 Q(7.5) = 6.4e-14
constexpr int kBatchMinNodes = 8;
constexpr int kBatchMaxNodes = 2048;   // beyond: the scalar discProbability()
constexpr double kBatchMaxA2 = 1e4;    // R / sigma_min beyond this: the scalar path (rounding of y)
constexpr double kMillsClamp = 19.99;  // inside the table; M is only needed where phi(x) matters

// BatchPath's values (batch_risk.h).
constexpr std::uint8_t kPathTrivial = 0, kPathVector = 1, kPathScalar = 2, kPathScreened = 3;

template <class S>
struct BatchKernel {
  using V = typename S::V;
  static constexpr int kLanes = S::kLanes;

  /// exp(x) for x <= 0, relative error about 1e-16; arguments below -700 give exp(-700) (no
  /// subnormals; every caller multiplies such a term into something negligible).
  static V expNeg(V x) {
    x = S::max(x, S::set1(-700.0));
    const V magic = S::set1(kRoundMagic);
    const V k = S::sub(S::fma(x, S::set1(kLog2e), magic), magic);
    V r = S::fnma(k, S::set1(kLn2Hi), x);
    r = S::fnma(k, S::set1(kLn2Lo), r);
    // Taylor series to r^10 on |r| <= ln 2 / 2: truncation below 3e-13 relative.
    V p = S::set1(1.0 / 3628800.0);
    p = S::fma(p, r, S::set1(1.0 / 362880.0));
    p = S::fma(p, r, S::set1(1.0 / 40320.0));
    p = S::fma(p, r, S::set1(1.0 / 5040.0));
    p = S::fma(p, r, S::set1(1.0 / 720.0));
    p = S::fma(p, r, S::set1(1.0 / 120.0));
    p = S::fma(p, r, S::set1(1.0 / 24.0));
    p = S::fma(p, r, S::set1(1.0 / 6.0));
    p = S::fma(p, r, S::set1(0.5));
    p = S::fma(p, r, S::set1(1.0));
    p = S::fma(p, r, S::set1(1.0));
    return S::mul(p, S::pow2(k));
  }

  /// exp(x) - 1 for x <= 0 without cancellation near 0: the Taylor series to x^14 for x > -0.5
  /// (truncation below 5e-17 relative), exp(x) - 1 below.
  static V expm1Neg(V x) {
    V p = S::set1(1.0 / 87178291200.0);
    const double inv_fact[13] = {1.0 / 6227020800.0,
                                 1.0 / 479001600.0,
                                 1.0 / 39916800.0,
                                 1.0 / 3628800.0,
                                 1.0 / 362880.0,
                                 1.0 / 40320.0,
                                 1.0 / 5040.0,
                                 1.0 / 720.0,
                                 1.0 / 120.0,
                                 1.0 / 24.0,
                                 1.0 / 6.0,
                                 0.5,
                                 1.0};
    for (double c : inv_fact) p = S::fma(p, x, S::set1(c));
    const V small = S::mul(p, x);
    const V large = S::sub(expNeg(x), S::set1(1.0));
    return S::select(S::greater(x, S::set1(-0.5)), small, large);
  }

  /// Mills ratio M(x) = Q(x) / phi(x) for x >= 0 from the table of normal_tail.cpp, x clamped to
  /// 19.99 (callers multiply M by phi(x) < 1e-86 there).
  static V mills(const double* table, V x) {
    V dx, c[8];
    S::millsRows(table, S::min(x, S::set1(kMillsClamp)), &dx, c);
    const V dx2 = S::mul(dx, dx), dx4 = S::mul(dx2, dx2);
    const V p01 = S::fma(dx, c[1], c[0]), p23 = S::fma(dx, c[3], c[2]);
    const V p45 = S::fma(dx, c[5], c[4]), p67 = S::fma(dx, c[7], c[6]);
    return S::fma(dx4, S::fma(dx2, p67, p45), S::fma(dx2, p23, p01));
  }

  /// M(x) for x >= 0 as a degree 6/7 rational function, relative error below 3e-13 on [0, 9.5]
  /// (coefficients from scripts/fit_mills_rational.py 6 7; all positive, so Horner's rule in x >= 0
  /// does not cancel and Q >= 1 has no pole); x is clamped to 9.5, where callers multiply M by
  /// phi(x) < 1.3e-20. About a third of the cost of mills() in the exact kernel's inner loop.
  static V millsRational(V x) {
    static constexpr double kP[7] = {1.2533141373158289983,    1.3910129085261565842,
                                     0.76257399616821582698,   0.25127542496928357626,
                                     0.051880812574232255867,  0.00636452848076708093,
                                     0.00036724901758968182045};
    static constexpr double kQ[8] = {1.0,
                                     1.9077522844281730648,
                                     1.6306121108465393424,
                                     0.81361439433425782042,
                                     0.25764787751658741743,
                                     0.052247647056647253105,
                                     0.0063645419652807755532,
                                     0.00036724881317279990955};
    x = S::min(x, S::set1(9.5));
    return S::div(horner(kP, x), horner(kQ, x));
  }

  /// sum_i c[i] x^i by Horner's rule (coefficients lowest degree first).
  template <int N>
  static V horner(const double (&c)[N], V x) {
    V p = S::set1(c[N - 1]);
    for (int i = N - 2; i >= 0; --i) p = S::fma(p, x, S::set1(c[i]));
    return p;
  }

  /// Q(z), the standard normal upper tail, in both tails.
  static V upperTail(const double* table, V z) {
    const V t = S::mul(S::mul(expNeg(S::mul(S::set1(-0.5), S::mul(z, z))), mills(table, S::abs(z))),
                       S::set1(kBatchInvSqrt2Pi));
    return S::negSelect(z, S::sub(S::set1(1.0), t), t);
  }

  static V clamp01(V v) { return S::min(S::max(v, S::set1(0.0)), S::set1(1.0)); }

  // ---- exact probability, one element ----------------------------------------------------------

  /// sin and cos of |x| <= pi / 16 by their Taylor series (truncation below 1e-18).
  static void smallSinCos(double x, double* s, double* c) {
    const double x2 = x * x;
    *s = x * (1.0 + x2 * (-1.0 / 6 +
                          x2 * (1.0 / 120 + x2 * (-1.0 / 5040 +
                                                  x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800))))));
    *c = 1.0 +
         x2 * (-0.5 + x2 * (1.0 / 24 +
                            x2 * (-1.0 / 720 +
                                  x2 * (1.0 / 40320 + x2 * (-1.0 / 3628800 + x2 / 479001600.0)))));
  }

  /// One element after its set-up: either a final answer (`value`, NaN where the scalar
  /// discProbability() must answer) or the parameters of its node loop (`nodes` > 0).
  struct Prepared {
    alignas(32) double lane_c[kLanes];  ///< cos and sin of the first kLanes node angles
    alignas(32) double lane_s[kLanes];
    double a1, a2, e1, e2;
    double cl, sl;  ///< the rotation by kLanes steps
    double weight;  ///< a2 * step: the midpoint weight with the Jacobian's constant factor
    double value;
    int nodes;
  };

  /// The set-up of one element: the whitened geometry, the trivial exits and the node angles. Same
  /// whitened ellipse-angle integral as the scalar fast path, but one midpoint rule with an a
  /// priori node count (a multiple of 4) instead of nested doubling, the nodes in vector lanes.
  static void prepare(double mx, double my, double cxx, double cxy, double cyy, double px,
                      double py, double radius, Prepared* out, std::uint8_t* path) {
    out->nodes = 0;
    out->value = 0.0;
    *path = kPathTrivial;
    if (radius == 0.0) return;
    const double cx = px - mx, cy = py - my;
    const double s_max = std::sqrt(2.0 * (cxx > cyy ? cxx : cyy));
    const double acx = std::fabs(cx), acy = std::fabs(cy);
    if ((acx > acy ? acx : acy) > radius + 40.0 * s_max) return;
    if (acx + acy < radius - 40.0 * s_max) {
      out->value = 1.0;
      return;
    }
    double l1, l2, ux, uy;
    eigen2(cxx, cxy, cyy, &l1, &l2, &ux, &uy);
    *path = kPathScalar;
    out->value = NAN;
    if (!(l2 > 0.0)) return;
    const double s1 = std::sqrt(l1), s2 = std::sqrt(l2);
    const double inv_s1 = 1.0 / s1, inv_s2 = 1.0 / s2;
    const double a1 = radius * inv_s1, a2 = radius * inv_s2;
    if (a1 * (s2 * inv_s1) >= 2e9 || a2 > kBatchMaxA2) return;  // flat limit or huge ratio
    const double e1 = (ux * cx + uy * cy) * inv_s1, e2 = (ux * cy - uy * cx) * inv_s2;
    *path = kPathTrivial;
    out->value = 0.0;
    if (std::fabs(e1) > a1 + 9.0) return;  // every inner band below Q(9) = 1e-19
    const double inv_a2 = s2 / radius;
    const double hi_raw = (e2 + kBatchClip) * inv_a2, lo_raw = (e2 - kBatchClip) * inv_a2;
    const double c_hi = hi_raw < 1.0 ? hi_raw : 1.0, c_lo = lo_raw > -1.0 ? lo_raw : -1.0;
    if (!(c_hi > c_lo)) return;  // the ellipse lies beyond |y| = kBatchClip
    const double sn_hi = std::sqrt((1.0 - c_hi) * (1.0 + c_hi));
    const double sn_lo = std::sqrt((1.0 - c_lo) * (1.0 + c_lo));
    const double span = c_hi == 1.0 && c_lo == -1.0
                            ? kBatchPi
                            : std::atan2(sn_lo * c_hi - c_lo * sn_hi, c_hi * c_lo + sn_hi * sn_lo);
    const double wanted = std::ceil(span * a2 + kBatchExtraNodes);
    int nodes = wanted > kBatchMinNodes ? static_cast<int>(wanted) : kBatchMinNodes;
    nodes = (nodes + 3) / 4 * 4;
    *path = kPathScalar;
    out->value = NAN;
    if (nodes > kBatchMaxNodes || !(span > 0.0)) return;
    *path = kPathVector;
    const double step = span / nodes;
    // Nodes t_a + (j + 1/2) step, j = 0 .. nodes - 1: rotations of (cos t_a, sin t_a).
    double sh, ch;
    smallSinCos(0.5 * step, &sh, &ch);
    const double cs = 1.0 - 2.0 * sh * sh, ss = 2.0 * sh * ch;  // the rotation by one step
    out->lane_c[0] = c_hi * ch - sn_hi * sh;
    out->lane_s[0] = sn_hi * ch + c_hi * sh;
    double cl = cs, sl = ss;
    for (int j = 1; j < kLanes; ++j) {
      out->lane_c[j] = out->lane_c[j - 1] * cs - out->lane_s[j - 1] * ss;
      out->lane_s[j] = out->lane_s[j - 1] * cs + out->lane_c[j - 1] * ss;
      const double cn = cl * cs - sl * ss;
      sl = sl * cs + cl * ss;
      cl = cn;
    }
    out->a1 = a1;
    out->a2 = a2;
    out->e1 = e1;
    out->e2 = e2;
    out->cl = cl;
    out->sl = sl;
    out->weight = a2 * step;
    out->nodes = nodes;
  }

  /// The midpoint rule of a prepared element, clamped to [0, 1].
  static double integrate(const Prepared& e) {
    V c = S::load(e.lane_c), s = S::load(e.lane_s), acc = S::set1(0.0);
    const V v_a1 = S::set1(e.a1), v_a2 = S::set1(e.a2), v_e1 = S::set1(e.e1), v_e2 = S::set1(e.e2);
    const V v_cl = S::set1(e.cl), v_sl = S::set1(e.sl), zero = S::set1(0.0), m_half = S::set1(-0.5);
    for (int b = 0; b < e.nodes; b += kLanes) {
      // phi(y) [Phi(e1 + h) - Phi(e1 - h)] sin t with y = e2 - a2 cos t, h = a1 sin t, each tail
      // Q(x) = phi(x) M(|x|) merged with phi(y): Phi(b) - Phi(a) = [b >= 0] - [a >= 0] +
      // sgn(a) phi(a) M(|a|) - sgn(b) phi(b) M(|b|) (signs from the sign bits, so -0 is negative
      // in both the indicator and the sign).
      const V st = S::max(s, zero);
      const V y = S::fnma(v_a2, c, v_e2);
      const V h = S::mul(v_a1, st);
      const V lo = S::sub(v_e1, h), hi = S::add(v_e1, h);
      const V hy = S::mul(m_half, S::mul(y, y));
      const V ey = expNeg(hy);
      const V ta = S::mul(expNeg(S::fma(m_half, S::mul(lo, lo), hy)), millsRational(S::abs(lo)));
      const V tb = S::mul(expNeg(S::fma(m_half, S::mul(hi, hi), hy)), millsRational(S::abs(hi)));
      const V inner = S::sub(S::negSelect(lo, ey, zero), S::negSelect(hi, ey, zero));
      const V tails = S::sub(S::copySign(ta, lo), S::copySign(tb, hi));
      const V band = S::fma(inner, S::set1(kBatchInvSqrt2Pi), S::mul(tails, S::set1(kBatchInv2Pi)));
      acc = S::fma(st, band, acc);
      const V cn = S::fnma(s, v_sl, S::mul(c, v_cl));
      s = S::fma(c, v_sl, S::mul(s, v_cl));
      c = cn;
    }
    alignas(32) double lanes[kLanes];
    S::store(lanes, acc);
    double sum = 0.0;
    for (int j = 0; j < kLanes; ++j) sum += lanes[j];  // fixed order: bit-identical results
    const double p = e.weight * sum;
    return p < 0.0 ? 0.0 : (p > 1.0 ? 1.0 : p);
  }

  /// Elements are set up kChunk at a time before their node loops run: the set-ups' long
  /// dependency chains (square roots, divisions, atan2) of neighbouring elements then overlap.
  static constexpr std::size_t kChunk = 32;

  static void exact(const BatchKernelArgs& a) {
    Prepared prepared[kChunk];
    std::uint8_t scratch[kChunk];
    for (std::size_t first = 0; first < a.n; first += kChunk) {
      const std::size_t count = a.n - first < kChunk ? a.n - first : kChunk;
      std::uint8_t* path = a.path ? a.path + first : scratch;
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = first + k;
        if (a.screening != 0 && a.out[i] < a.screen_below) {
          path[k] = kPathScreened;
          prepared[k].nodes = -1;
          continue;
        }
        const std::size_t d = i * a.disc_stride;
        prepare(a.mean_x[i], a.mean_y[i], a.cov_xx[i], a.cov_xy[i], a.cov_yy[i], a.disc_x[d],
                a.disc_y[d], a.radius[d], &prepared[k], &path[k]);
      }
      for (std::size_t k = 0; k < count; ++k) {
        if (prepared[k].nodes < 0) continue;  // screened: the bound stays
        a.out[first + k] = prepared[k].nodes > 0 ? integrate(prepared[k]) : prepared[k].value;
      }
    }
  }

  // ---- bounds, vectorised across elements -------------------------------------------------------

  /// The inputs of kLanes elements from `first`; past the end, copies of the last element.
  struct Block {
    V mx, my, cxx, cxy, cyy, px, py, r;
  };
  static V gather(const double* p, std::size_t first, std::size_t stride, std::size_t n) {
    if (stride == 0) return S::set1(p[0]);
    if (first + kLanes <= n) return S::load(p + first);
    alignas(32) double tmp[kLanes];
    for (int j = 0; j < kLanes; ++j) tmp[j] = p[first + j < n ? first + j : n - 1];
    return S::load(tmp);
  }
  static Block block(const BatchKernelArgs& a, std::size_t i) {
    return {gather(a.mean_x, i, 1, a.n),
            gather(a.mean_y, i, 1, a.n),
            gather(a.cov_xx, i, 1, a.n),
            gather(a.cov_xy, i, 1, a.n),
            gather(a.cov_yy, i, 1, a.n),
            gather(a.disc_x, i, a.disc_stride, a.n),
            gather(a.disc_y, i, a.disc_stride, a.n),
            gather(a.radius, i, a.disc_stride, a.n)};
  }
  static void put(const BatchKernelArgs& a, std::size_t i, V v) {
    if (i + kLanes <= a.n) {
      S::store(a.out + i, v);
      return;
    }
    alignas(32) double tmp[kLanes];
    S::store(tmp, v);
    for (std::size_t j = 0; i + j < a.n; ++j) a.out[i + j] = tmp[j];
  }
  /// The larger eigenvalue l1.
  static V maxEigen(const Block& b) {
    const V hd = S::mul(S::set1(0.5), S::sub(b.cxx, b.cyy));
    return S::fma(S::set1(0.5), S::add(b.cxx, b.cyy),
                  S::sqrt(S::fma(hd, hd, S::mul(b.cxy, b.cxy))));
  }
  /// The smaller eigenvalue det / l1 and the determinant.
  static V minEigen(const Block& b, V* det) {
    const V hd = S::mul(S::set1(0.5), S::sub(b.cxx, b.cyy));
    const V l1 =
        S::fma(S::set1(0.5), S::add(b.cxx, b.cyy), S::sqrt(S::fma(hd, hd, S::mul(b.cxy, b.cxy))));
    *det = S::fnma(b.cxy, b.cxy, S::mul(b.cxx, b.cyy));
    return S::div(*det, l1);
  }

  static void halfPlane(const BatchKernelArgs& a) {
    const V zero = S::set1(0.0);
    for (std::size_t i = 0; i < a.n; i += kLanes) {
      const Block b = block(a, i);
      const V cx = S::sub(b.px, b.mx), cy = S::sub(b.py, b.my);
      const V d2 = S::fma(cx, cx, S::mul(cy, cy));
      const V var_c = S::fma(
          S::mul(cx, cx), b.cxx,
          S::fma(S::mul(S::set1(2.0), S::mul(cx, cy)), b.cxy, S::mul(S::mul(cy, cy), b.cyy)));
      // At p = mu every direction is a valid half-plane; the major axis (largest variance)
      // gives the tightest bound Phi(R / s1), as collision::halfPlaneBound does.
      const V var_n = S::select(S::greater(d2, zero), S::div(var_c, d2), maxEigen(b));
      const V z = S::div(S::sub(S::sqrt(d2), b.r), S::sqrt(var_n));
      const V q = upperTail(a.mills, z);
      put(a, i, S::select(S::equal(b.r, zero), zero, clamp01(q)));
    }
  }

  static void annulus(const BatchKernelArgs& a) {
    const V zero = S::set1(0.0), m_half = S::set1(-0.5);
    for (std::size_t i = 0; i < a.n; i += kLanes) {
      const Block b = block(a, i);
      V det;
      const V rho = S::div(b.r, S::sqrt(minEigen(b, &det)));
      const V cx = S::sub(b.px, b.mx), cy = S::sub(b.py, b.my);
      const V m2 = S::div(S::fma(S::mul(cx, cx), b.cyy,
                                 S::fnma(S::mul(S::set1(2.0), S::mul(cx, cy)), b.cxy,
                                         S::mul(S::mul(cy, cy), b.cxx))),
                          det);
      const V d = S::sqrt(S::max(m2, zero));
      const V sum = S::add(d, rho), gap = S::sub(d, rho);
      const V inside = S::sub(zero, expm1Neg(S::mul(m_half, S::mul(sum, sum))));
      const V outside = S::mul(expNeg(S::mul(m_half, S::mul(gap, gap))),
                               S::sub(zero, expm1Neg(S::mul(S::set1(-2.0), S::mul(d, rho)))));
      const V v = S::select(S::lessEqual(d, rho), inside, outside);
      put(a, i, S::select(S::equal(b.r, zero), zero, clamp01(v)));
    }
  }

  static const BatchKernels& table() {
    static const BatchKernels k{&exact, &halfPlane, &annulus};
    return k;
  }
};

}  // namespace
}  // namespace covnav::collision::detail
