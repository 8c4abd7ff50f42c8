#pragma once

// Private numerical helpers of covnav::collision: normal tails, a portable seeded generator and an
// adaptive Gauss-Kronrod rule templated on the floating-point type.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace covnav::collision::detail {

/// Upper tail of the standard normal, Q(x) = P(N(0,1) > x), accurate in both tails.
template <typename Real>
Real normalUpperTail(Real x) {
  using std::erfc;
  return Real(0.5) * erfc(x / std::sqrt(Real(2)));
}

/// Phi(b) - Phi(a) for a <= b without cancellation in either tail.
template <typename Real>
Real normalInterval(Real a, Real b) {
  if (!(b > a)) return Real(0);
  if (a >= Real(0)) return normalUpperTail(a) - normalUpperTail(b);
  if (b <= Real(0)) return normalUpperTail(-b) - normalUpperTail(-a);
  return Real(1) - normalUpperTail(-a) - normalUpperTail(b);
}

/// A seeded generator whose output does not depend on the standard library's distributions
/// (std::normal_distribution differs between implementations): mt19937_64 bits, 53-bit uniforms,
/// Marsaglia's polar method for normals.
class Rng final {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Standard normal.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, s;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// Globally adaptive Gauss-Kronrod (7/15 points, QUADPACK QK15 nodes): the panel with the
/// largest error estimate |K15 - G7| is bisected until the summed estimate is below the
/// tolerance, the estimate stops shrinking below the rounding floor, or the panel budget is spent.
template <typename Real>
class GaussKronrod15 final {
 public:
  /// Stops when the summed error estimate is below max(tolerance, relative * |integral|).
  GaussKronrod15(Real tolerance, int max_panels, Real relative = Real(0))
      : tolerance_(tolerance), relative_(relative), max_panels_(max_panels) {}

  /// Integral of f over [a, b]; error() is the final summed error estimate.
  template <typename F>
  Real integrate(const F& f, Real a, Real b) {
    std::vector<Panel> heap;
    heap.push_back(panel(f, a, b));
    Real total = heap.front().value, error = heap.front().error;
    auto less = [](const Panel& x, const Panel& y) { return x.error < y.error; };
    while (error > std::max(tolerance_, relative_ * std::abs(total)) &&
           static_cast<int>(heap.size()) < max_panels_) {
      std::pop_heap(heap.begin(), heap.end(), less);
      const Panel worst = heap.back();
      heap.pop_back();
      const Real floor = Real(50) * std::numeric_limits<Real>::epsilon() * worst.magnitude;
      if (worst.error <= floor || !(worst.b - worst.a > Real(0))) {
        heap.push_back(worst);  // rounding-limited: refining cannot help
        std::push_heap(heap.begin(), heap.end(), less);
        break;
      }
      const Real mid = Real(0.5) * (worst.a + worst.b);
      const Panel left = panel(f, worst.a, mid), right = panel(f, mid, worst.b);
      total += left.value + right.value - worst.value;
      error += left.error + right.error - worst.error;
      heap.push_back(left);
      std::push_heap(heap.begin(), heap.end(), less);
      heap.push_back(right);
      std::push_heap(heap.begin(), heap.end(), less);
    }
    // Re-sum to drop the rounding accumulated by the running updates.
    total = 0;
    error = 0;
    for (const Panel& p : heap) total += p.value, error += p.error;
    error_ = error;
    return total;
  }
  int evaluations() const { return evaluations_; }
  Real error() const { return error_; }

 private:
  struct Panel {
    Real a, b, value, error, magnitude;
  };

  template <typename F>
  Panel panel(const F& f, Real a, Real b) {
    // Nodes and weights of QUADPACK's qk15 (Kronrod nodes; the odd ones are Gauss nodes).
    static const Real xgk[8] = {
        Real(0.991455371120812639206854697526329L), Real(0.949107912342758524526189684047851L),
        Real(0.864864423359769072789712788640926L), Real(0.741531185599394439863864773280788L),
        Real(0.586087235467691130294144845693013L), Real(0.405845151377397166906606412076961L),
        Real(0.207784955007898467600689403773245L), Real(0.000000000000000000000000000000000L)};
    static const Real wgk[8] = {
        Real(0.022935322010529224963732008058970L), Real(0.063092092629978553290700663189204L),
        Real(0.104790010322250183839876322541518L), Real(0.140653259715525918745189590510238L),
        Real(0.169004726639267902826583426598550L), Real(0.190350578064785409913256402421014L),
        Real(0.204432940075298892414161999234649L), Real(0.209482141084727828012999174891714L)};
    static const Real wg[4] = {
        Real(0.129484966168869693270611432679082L), Real(0.279705391489276667901467771423780L),
        Real(0.381830050505118944950369775488975L), Real(0.417959183673469387755102040816327L)};
    const Real center = Real(0.5) * (a + b);
    const Real half = Real(0.5) * (b - a);
    const Real fc = f(center);
    Real k = fc * wgk[7], g = fc * wg[3], m = std::abs(fc) * wgk[7];
    for (int j = 0; j < 7; ++j) {
      const Real dx = half * xgk[j];
      const Real f1 = f(center - dx), f2 = f(center + dx);
      k += wgk[j] * (f1 + f2);
      m += wgk[j] * (std::abs(f1) + std::abs(f2));
      if (j % 2 == 1) g += wg[j / 2] * (f1 + f2);
    }
    evaluations_ += 15;
    return {a, b, k * half, std::abs((k - g) * half), m * std::abs(half)};
  }

  Real tolerance_;
  Real relative_;
  int max_panels_;
  int evaluations_ = 0;
  Real error_ = 0;
};

}  // namespace covnav::collision::detail
