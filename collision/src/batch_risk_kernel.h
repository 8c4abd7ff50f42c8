#pragma once

// The batch disc-probability and bound kernels, written once over a SIMD traits class S and
// instantiated by batch_risk_sse2.cpp, batch_risk_avx2.cpp and batch_risk_avx512.cpp, each compiled
// with its own instruction-set flags. Everything here has internal linkage (an anonymous namespace)
// and uses only intrinsics, plain arithmetic and C math functions, so no function compiled for one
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
  static constexpr int kAlign = 8 * kLanes < 16 ? 16 : 8 * kLanes;  ///< bytes of one vector
  /// Node counts are rounded up to a multiple of this (4, or the lane count where it is larger).
  static constexpr int kNodeRound = kLanes > 4 ? kLanes : 4;

  /// exp(x) for x <= 0 by Cody-Waite reduction and the Taylor series of e^r to r^kDegree on
  /// |r| <= ln 2 / 2: relative error about 1e-16 with the default degree 10 (truncation below
  /// 3e-13 relative), below 2.5e-10 with degree 8 (the exact kernel's integrand, where the answer
  /// needs 1e-9). Arguments below -700 give exp(-700) (no subnormals; every caller multiplies such
  /// a term into something negligible).
  template <int kDegree = 10>
  static V expNeg(V x) {
    static_assert(kDegree >= 2 && kDegree <= 10, "expNeg: degree 2..10");
    x = S::max(x, S::set1(-700.0));
    const V magic = S::set1(kRoundMagic);
    const V k = S::sub(S::fma(x, S::set1(kLog2e), magic), magic);
    V r = S::fnma(k, S::set1(kLn2Hi), x);
    r = S::fnma(k, S::set1(kLn2Lo), r);
    static constexpr double kInvFact[11] = {1.0,         1.0,          0.5,          1.0 / 6.0,
                                            1.0 / 24,    1.0 / 120,    1.0 / 720,    1.0 / 5040,
                                            1.0 / 40320, 1.0 / 362880, 1.0 / 3628800};
    V p = S::set1(kInvFact[kDegree]);
    for (int i = kDegree - 1; i >= 0; --i) p = S::fma(p, r, S::set1(kInvFact[i]));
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
  /// Returned as numerator and denominator, so that the kernel divides once for both tails of a
  /// node.
  static void millsRational(V x, V* num, V* den) {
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
    *num = horner(kP, x);
    *den = horner(kQ, x);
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

  /// The inputs of kLanes elements from `first`; past the end, copies of the last element.
  struct Block {
    V mx, my, cxx, cxy, cyy, px, py, r;
  };
  static V gather(const double* p, std::size_t first, std::size_t stride, std::size_t n) {
    if (stride == 0) return S::set1(p[0]);
    if (first + kLanes <= n) return S::load(p + first);
    alignas(kAlign) double tmp[kLanes];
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

  /// One element after its set-up: either a final answer (`value`, NaN where the scalar
  /// discProbability() must answer) or the parameters of its node loop (`nodes` > 0).
  struct Prepared {
    alignas(kAlign) double lane_c[kLanes];  ///< cos and sin of the first kLanes node angles
    alignas(kAlign) double lane_s[kLanes];
    double a1, a2, e1, e2;
    double cl, sl;  ///< the rotation by kLanes steps
    double weight;  ///< a2 * step: the midpoint weight with the Jacobian's constant factor
    double value;
    int nodes;
  };

  /// The whitened geometry of kLanes elements, element j in lane j, as the per-element decisions
  /// of classify() read it.
  struct Lanes {
    alignas(kAlign) double r[kLanes], s[kLanes], acx[kLanes], acy[kLanes], l2[kLanes], a1[kLanes],
        a2[kLanes], ratio[kLanes], e1[kLanes], e2[kLanes], chi[kLanes], clo[kLanes], shi[kLanes],
        slo[kLanes];
  };

  /// The whitened geometry across lanes into *l: eigen2() of the covariance, the whitened
  /// ellipse's semi-axes a1, a2 and centre (e1, e2), and the clipped window's cosines and sines;
  /// a2 and the window's upper cosine and sine also as vectors, for the node angles.
  static void whiten(const Block& b, Lanes* l, V* a2_out, V* c_hi_out, V* sn_hi_out) {
    const V zero = S::set1(0.0), one = S::set1(1.0), half = S::set1(0.5);
    const V cx = S::sub(b.px, b.mx), cy = S::sub(b.py, b.my);
    const V s_max = S::sqrt(S::mul(S::set1(2.0), S::max(b.cxx, b.cyy)));
    const V acx = S::abs(cx), acy = S::abs(cy);
    // eigen2() across lanes: [[a, b], [b, c]] scaled by max(a, c), small eigenvalue det / l1.
    const V scale = S::max(b.cxx, b.cyy), inv_scale = S::div(one, scale);
    const V an = S::mul(b.cxx, inv_scale), bn = S::mul(b.cxy, inv_scale),
            cn = S::mul(b.cyy, inv_scale);
    const V hd = S::mul(half, S::sub(an, cn));
    const V rad = S::sqrt(S::fma(hd, hd, S::mul(bn, bn)));
    const V l1n = S::fma(half, S::add(an, cn), rad);
    const V detn = S::fnma(bn, bn, S::mul(an, cn));
    const V l1 = S::mul(l1n, scale);
    const V l2 = S::mul(S::max(S::div(detn, l1n), zero), scale);
    const V hd_pos = S::lessEqual(zero, hd);
    const V vx = S::select(hd_pos, S::add(hd, rad), bn),
            vy = S::select(hd_pos, bn, S::sub(rad, hd));
    const V vn = S::sqrt(S::fma(vx, vx, S::mul(vy, vy)));
    const V vn_pos = S::greater(vn, zero);
    const V inv_vn = S::div(one, S::select(vn_pos, vn, one));
    const V ux = S::select(vn_pos, S::mul(vx, inv_vn), one);
    const V uy = S::select(vn_pos, S::mul(vy, inv_vn), zero);
    // The whitened ellipse: semi-axes a1, a2, centre (e1, e2); the clipped window's cosines.
    const V s1 = S::sqrt(l1), s2 = S::sqrt(l2);
    const V inv_s1 = S::div(one, s1), inv_s2 = S::div(one, s2);
    const V a1 = S::mul(b.r, inv_s1), a2 = S::mul(b.r, inv_s2);
    const V ratio = S::mul(a1, S::mul(s2, inv_s1));
    const V e1 = S::mul(S::fma(ux, cx, S::mul(uy, cy)), inv_s1);
    const V e2 = S::mul(S::fnma(uy, cx, S::mul(ux, cy)), inv_s2);
    const V inv_a2 = S::div(s2, b.r);
    const V c_hi = S::min(S::mul(S::add(e2, S::set1(kBatchClip)), inv_a2), one);
    const V c_lo = S::max(S::mul(S::sub(e2, S::set1(kBatchClip)), inv_a2), S::set1(-1.0));
    const V sn_hi = S::sqrt(S::max(S::mul(S::sub(one, c_hi), S::add(one, c_hi)), zero));
    const V sn_lo = S::sqrt(S::max(S::mul(S::sub(one, c_lo), S::add(one, c_lo)), zero));
    S::store(l->r, b.r);
    S::store(l->s, s_max);
    S::store(l->acx, acx);
    S::store(l->acy, acy);
    S::store(l->l2, l2);
    S::store(l->a1, a1);
    S::store(l->a2, a2);
    S::store(l->ratio, ratio);
    S::store(l->e1, e1);
    S::store(l->e2, e2);
    S::store(l->chi, c_hi);
    S::store(l->clo, c_lo);
    S::store(l->shi, sn_hi);
    S::store(l->slo, sn_lo);
    *a2_out = a2;
    *c_hi_out = c_hi;
    *sn_hi_out = sn_hi;
  }

  /// The decisions of element j: a trivial answer (*path kPathTrivial, o->value 0 or 1), the
  /// scalar discProbability() (kPathScalar, NaN), or the node loop (kPathVector, o->nodes > 0,
  /// its angle window into *span and its node count into *nodes; both left alone otherwise).
  static void classify(const Lanes& l, int j, Prepared* o, std::uint8_t* path, double* span_out,
                       double* nodes_out) {
    o->nodes = 0;
    o->value = 0.0;
    *path = kPathTrivial;
    const double radius = l.r[j];
    if (radius == 0.0) return;
    if ((l.acx[j] > l.acy[j] ? l.acx[j] : l.acy[j]) > radius + 40.0 * l.s[j]) return;
    if (l.acx[j] + l.acy[j] < radius - 40.0 * l.s[j]) {
      o->value = 1.0;
      return;
    }
    *path = kPathScalar;
    o->value = NAN;
    if (!(l.l2[j] > 0.0)) return;
    if (l.ratio[j] >= 2e9 || l.a2[j] > kBatchMaxA2) return;  // flat limit or huge ratio
    *path = kPathTrivial;
    o->value = 0.0;
    if (std::fabs(l.e1[j]) > l.a1[j] + 9.0) return;  // every inner band below Q(9) = 1e-19
    const double ch = l.chi[j], cl = l.clo[j], sh = l.shi[j], sl = l.slo[j];
    if (!(ch > cl)) return;  // the ellipse lies beyond |y| = kBatchClip
    const double span =
        ch == 1.0 && cl == -1.0 ? kBatchPi : std::atan2(sl * ch - cl * sh, ch * cl + sh * sl);
    const double wanted = std::ceil(span * l.a2[j] + kBatchExtraNodes);
    int nodes = wanted > kBatchMinNodes ? static_cast<int>(wanted) : kBatchMinNodes;
    nodes = (nodes + kNodeRound - 1) / kNodeRound * kNodeRound;
    *path = kPathScalar;
    o->value = NAN;
    if (nodes > kBatchMaxNodes || !(span > 0.0)) return;
    *path = kPathVector;
    o->nodes = nodes;
    *span_out = span;
    *nodes_out = nodes;
  }

  /// Nodes t_a + (k + 1/2) step, k = 0 .. nodes - 1: rotations of (cos t_a, sin t_a), with the
  /// half step's sine and cosine by their Taylor series (|step / 2| <= pi / 16). The first kLanes
  /// nodes' cosines and sines into v_c and v_s ([node lane][element]), the rotation by kLanes
  /// steps into *rc and *rs.
  static void nodeAngles(V step, V c_hi, V sn_hi, double (*v_c)[kLanes], double (*v_s)[kLanes],
                         V* rc_out, V* rs_out) {
    const V one = S::set1(1.0), half = S::set1(0.5);
    const V x = S::mul(half, step), x2 = S::mul(x, x);
    V ps = S::set1(-1.0 / 39916800), pc = S::set1(1.0 / 479001600.0);
    for (double c : {1.0 / 362880, -1.0 / 5040, 1.0 / 120, -1.0 / 6, 1.0})
      ps = S::fma(ps, x2, S::set1(c));
    for (double c : {-1.0 / 3628800, 1.0 / 40320, -1.0 / 720, 1.0 / 24, -0.5, 1.0})
      pc = S::fma(pc, x2, S::set1(c));
    const V sh = S::mul(x, ps), chh = pc;
    const V cs = S::fnma(S::add(sh, sh), sh, one), ss = S::mul(S::add(sh, sh), chh);
    V lc = S::fnma(sn_hi, sh, S::mul(c_hi, chh));
    V ls = S::fma(c_hi, sh, S::mul(sn_hi, chh));
    V rc = cs, rs = ss;  // the rotation by j + 1 steps
    S::store(v_c[0], lc);
    S::store(v_s[0], ls);
    for (int k = 1; k < kLanes; ++k) {
      const V nc = S::fnma(ls, ss, S::mul(lc, cs));
      ls = S::fma(lc, ss, S::mul(ls, cs));
      lc = nc;
      S::store(v_c[k], lc);
      S::store(v_s[k], ls);
      const V rn = S::fnma(rs, ss, S::mul(rc, cs));
      rs = S::fma(rc, ss, S::mul(rs, cs));
      rc = rn;
    }
    *rc_out = rc;
    *rs_out = rs;
  }

  /// The set-up of kLanes elements at once, element j in lane j (out[j], path[j]; lanes past
  /// `count` are copies of the last element and are not written): the whitened geometry, the
  /// trivial exits and the node angles. Same whitened ellipse-angle integral as the scalar fast
  /// path, but one midpoint rule with an a priori node count (a multiple of 4, of 8 on AVX-512)
  /// instead of nested doubling, the nodes in vector lanes. The square roots, divisions, the eigen
  /// decomposition and the node rotations run across the elements' lanes; only the decisions, the
  /// node count and the one atan2 of a partial window are per element. No lane reads another's, so
  /// an element's result does not depend on its neighbours in the batch.
  static void prepare(const Block& b, std::size_t count, Prepared* out, std::uint8_t* path) {
    Lanes l;
    V a2, c_hi, sn_hi;
    whiten(b, &l, &a2, &c_hi, &sn_hi);
    alignas(kAlign) double l_span[kLanes], l_nodes[kLanes];
    for (int j = 0; j < kLanes; ++j) {
      l_span[j] = 0.0;
      l_nodes[j] = 1.0;
      if (static_cast<std::size_t>(j) < count)
        classify(l, j, &out[j], &path[j], &l_span[j], &l_nodes[j]);
    }
    const V step = S::div(S::load(l_span), S::load(l_nodes));
    alignas(kAlign) double v_c[kLanes][kLanes], v_s[kLanes][kLanes];  // [node lane][element]
    V rc, rs;
    nodeAngles(step, c_hi, sn_hi, v_c, v_s, &rc, &rs);
    alignas(kAlign) double l_cl[kLanes], l_sl[kLanes], l_w[kLanes];
    S::store(l_cl, rc);
    S::store(l_sl, rs);
    S::store(l_w, S::mul(a2, step));
    for (std::size_t j = 0; j < count; ++j) {
      Prepared& o = out[j];
      if (o.nodes <= 0) continue;
      for (int k = 0; k < kLanes; ++k) {
        o.lane_c[k] = v_c[k][j];
        o.lane_s[k] = v_s[k][j];
      }
      o.a1 = l.a1[j];
      o.a2 = l.a2[j];
      o.e1 = l.e1[j];
      o.e2 = l.e2[j];
      o.cl = l_cl[j];
      o.sl = l_sl[j];
      o.weight = l_w[j];
    }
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
      const V ey = expNeg<8>(hy);
      V n_lo, d_lo, n_hi, d_hi;
      millsRational(S::abs(lo), &n_lo, &d_lo);
      millsRational(S::abs(hi), &n_hi, &d_hi);
      const V ta = S::mul(expNeg<8>(S::fma(m_half, S::mul(lo, lo), hy)), n_lo);
      const V tb = S::mul(expNeg<8>(S::fma(m_half, S::mul(hi, hi), hy)), n_hi);
      const V inner = S::sub(S::negSelect(lo, ey, zero), S::negSelect(hi, ey, zero));
      // sgn(lo) ta / d_lo - sgn(hi) tb / d_hi over one division (d >= 1, no pole).
      const V tails = S::div(S::fnma(S::copySign(tb, hi), d_lo, S::mul(S::copySign(ta, lo), d_hi)),
                             S::mul(d_lo, d_hi));
      const V band = S::fma(inner, S::set1(kBatchInvSqrt2Pi), S::mul(tails, S::set1(kBatchInv2Pi)));
      acc = S::fma(st, band, acc);
      const V cn = S::fnma(s, v_sl, S::mul(c, v_cl));
      s = S::fma(c, v_sl, S::mul(s, v_cl));
      c = cn;
    }
    alignas(kAlign) double lanes[kLanes];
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
      for (std::size_t k = 0; k < count; k += kLanes) {
        const std::size_t lanes = count - k < kLanes ? count - k : kLanes;
        prepare(block(a, first + k), lanes, &prepared[k], &path[k]);
      }
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = first + k;
        if (a.screening != 0 && a.out[i] < a.screen_below) {
          path[k] = kPathScreened;  // the bound stays
          continue;
        }
        a.out[i] = prepared[k].nodes > 0 ? integrate(prepared[k]) : prepared[k].value;
      }
    }
  }

  // ---- bounds, vectorised across elements -------------------------------------------------------

  static void put(const BatchKernelArgs& a, std::size_t i, V v) {
    if (i + kLanes <= a.n) {
      S::store(a.out + i, v);
      return;
    }
    alignas(kAlign) double tmp[kLanes];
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
