#pragma once

// The elementwise kernels of nn_kernels.h (exp, sigmoid, tanh and the fused LSTM and GRU cell
// updates), written once over the SIMD traits class S of nn_gemm_kernel.h and instantiated by
// nn_kernels_sse2.cpp and nn_kernels_avx2.cpp. Internal linkage only, like the GEMM.
//
// Every element is computed by the same vector code wherever it sits: a run's last elements that
// do not fill a vector are copied into a zero-padded vector, computed, and copied back. So an
// element's value depends only on its inputs and the instruction set, never on the count, the
// position or the call (bit-identical between calls and threads on one instruction set).
//
// Accuracy (float32, against double-precision references, tests/prediction/nn_kernels_test.cpp):
// exp and sigmoid within 4 ulp relative; tanh within 4e-7 absolute and 1e-6 relative. The
// functions:
//   exp(x)     = 2^n e^r, n = round(x log2 e), r = x - n ln 2 in two parts (|r| <= ln 2 / 2),
//                e^r by its Taylor series to degree 7 (remainder below 6e-9); x clamped to
//                [-87.3, 88.3], the normal float range of the result;
//   sigmoid(x) = 1 / (1 + exp(-x));
//   tanh(x)    = sign(x) (1 - 2 / (exp(2 |x|) + 1)) for |x| > 1/2, else the odd Taylor series
//                x (1 - x^2/3 + ...) to degree 15 (remainder below 1e-8 relative).
//
// S provides, beyond the GEMM's members: add, sub, mul, div, min, max, andMask(a, m),
// select(m, a, b) (a where the mask m is set), less(a, b) (a mask), absValue, signBits and
// orBits, roundToInt and toFloat (round to nearest), and pow2(n) = 2^n as floats for integer
// vectors n in [-126, 127].

#include "networks/nn_gemm_kernel.h"

namespace covnav::prediction::detail {
namespace {

template <class S>
struct NnActivations {
  using V = typename S::V;
  static constexpr int kLanes = S::kLanes;

  static V exp(V x) {
    // min/max return their second operand when one is NaN, so a NaN x stays NaN.
    x = S::min(S::broadcast(88.3f), S::max(S::broadcast(-87.3f), x));
    const auto n = S::roundToInt(S::mul(x, S::broadcast(1.44269504088896341f)));
    const V fn = S::toFloat(n);
    // ln 2 = 0.693359375 - 2.12194440e-4 (the first part exact in 9 bits, so fn * it is exact).
    V r = S::sub(x, S::mul(fn, S::broadcast(0.693359375f)));
    r = S::madd(fn, S::broadcast(2.12194440e-4f), r);
    V p = S::broadcast(1.0f / 5040.0f);
    p = S::madd(p, r, S::broadcast(1.0f / 720.0f));
    p = S::madd(p, r, S::broadcast(1.0f / 120.0f));
    p = S::madd(p, r, S::broadcast(1.0f / 24.0f));
    p = S::madd(p, r, S::broadcast(1.0f / 6.0f));
    p = S::madd(p, r, S::broadcast(0.5f));
    p = S::madd(p, r, S::broadcast(1.0f));
    p = S::madd(p, r, S::broadcast(1.0f));
    return S::mul(p, S::pow2(n));
  }

  static V sigmoid(V x) {
    const V one = S::broadcast(1.0f);
    return S::div(one, S::add(one, exp(S::sub(S::zero(), x))));
  }

  static V tanh(V x) {
    const V a = S::absValue(x), one = S::broadcast(1.0f);
    // Large |x|: 1 - 2 / (e^{2|x|} + 1), with the sign of x put back.
    const V e = exp(S::add(a, a));
    const V big = S::sub(one, S::div(S::broadcast(2.0f), S::add(e, one)));
    // Small |x|: |x| (1 + x^2 (c1 + x^2 (c2 + ...))), the Taylor coefficients of tanh(x) / x;
    // both branches are computed for |x| and take the sign of x at the end (so tanh(-0) = -0).
    const V x2 = S::mul(a, a);
    V p = S::broadcast(929569.0f / 638512875.0f * -1.0f);  // x^15
    p = S::madd(p, x2, S::broadcast(21844.0f / 6081075.0f));
    p = S::madd(p, x2, S::broadcast(-1382.0f / 155925.0f));
    p = S::madd(p, x2, S::broadcast(62.0f / 2835.0f));
    p = S::madd(p, x2, S::broadcast(-17.0f / 315.0f));
    p = S::madd(p, x2, S::broadcast(2.0f / 15.0f));
    p = S::madd(p, x2, S::broadcast(-1.0f / 3.0f));
    const V small = S::madd(S::mul(p, x2), a, a);
    return S::orBits(S::select(S::less(a, S::broadcast(0.5f)), small, big), S::signBits(x));
  }

  /// f over `count` elements in place.
  template <V (*F)(V)>
  static void apply(int count, float* x) {
    int i = 0;
    for (; i + kLanes <= count; i += kLanes) S::store(x + i, F(S::load(x + i)));
    if (i == count) return;
    float tail[kLanes] = {};
    for (int j = i; j < count; ++j) tail[j - i] = x[j];
    S::store(tail, F(S::load(tail)));
    for (int j = i; j < count; ++j) x[j] = tail[j - i];
  }
  static void expN(int count, float* x) { apply<&exp>(count, x); }
  static void sigmoidN(int count, float* x) { apply<&sigmoid>(count, x); }
  static void tanhN(int count, float* x) { apply<&tanh>(count, x); }

  /// Rows [r, r + kLanes) of one LSTM column (see NnKernels::lstm): pre-activations at g + r,
  /// g + H + r, g + 2H + r, g + 3H + r (gate order i, f, g, o), biases likewise at b.
  static void lstmLanes(const float* g, const float* b, int H, const float* c_in, float* c,
                        float* h) {
    const V i = sigmoid(S::add(S::load(g), S::load(b)));
    const V f = sigmoid(S::add(S::load(g + H), S::load(b + H)));
    const V u = tanh(S::add(S::load(g + 2 * H), S::load(b + 2 * H)));
    const V o = sigmoid(S::add(S::load(g + 3 * H), S::load(b + 3 * H)));
    const V cn = S::madd(f, S::load(c_in), S::mul(i, u));
    S::store(c, cn);
    S::store(h, S::mul(o, tanh(cn)));
  }

  static void lstm(int H, int n, const float* g, const float* b, float* h, float* c) {
    for (int j = 0; j < n; ++j) {
      const float* gj = g + static_cast<long>(j) * 4 * H;
      float* cj = c + static_cast<long>(j) * H;
      float* hj = h + static_cast<long>(j) * H;
      int r = 0;
      for (; r + kLanes <= H; r += kLanes) lstmLanes(gj + r, b + r, H, cj + r, cj + r, hj + r);
      if (r == H) continue;
      // The last rows through zero-padded copies: [i f g o] gates of kLanes rows each.
      float gt[4 * kLanes] = {}, bt[4 * kLanes] = {}, ct[kLanes] = {}, co[kLanes], ht[kLanes];
      for (int q = r; q < H; ++q) {
        for (int k = 0; k < 4; ++k) {
          gt[k * kLanes + q - r] = gj[k * H + q];
          bt[k * kLanes + q - r] = b[k * H + q];
        }
        ct[q - r] = cj[q];
      }
      lstmLanes(gt, bt, kLanes, ct, co, ht);
      for (int q = r; q < H; ++q) {
        cj[q] = co[q - r];
        hj[q] = ht[q - r];
      }
    }
  }

  /// Rows [r, r + kLanes) of one GRU column (see NnKernels::gru).
  static void gruLanes(const float* a, const float* bh, int H, const float* h_in, float* h) {
    const V r = sigmoid(S::add(S::load(a), S::load(bh)));
    const V z = sigmoid(S::add(S::load(a + H), S::load(bh + H)));
    const V u = tanh(S::madd(r, S::load(bh + 2 * H), S::load(a + 2 * H)));
    // (1 - z) u + z h = u + z (h - u)
    S::store(h, S::madd(z, S::sub(S::load(h_in), u), u));
  }

  static void gru(int H, int n, const float* gi, const float* gh, float* h) {
    for (int j = 0; j < n; ++j) {
      const float* a = gi + static_cast<long>(j) * 3 * H;
      const float* bh = gh + static_cast<long>(j) * 3 * H;
      float* hj = h + static_cast<long>(j) * H;
      int r = 0;
      for (; r + kLanes <= H; r += kLanes) gruLanes(a + r, bh + r, H, hj + r, hj + r);
      if (r == H) continue;
      float at[3 * kLanes] = {}, bt[3 * kLanes] = {}, hin[kLanes] = {}, ho[kLanes];
      for (int q = r; q < H; ++q) {
        for (int k = 0; k < 3; ++k) {
          at[k * kLanes + q - r] = a[k * H + q];
          bt[k * kLanes + q - r] = bh[k * H + q];
        }
        hin[q - r] = hj[q];
      }
      gruLanes(at, bt, kLanes, hin, ho);
      for (int q = r; q < H; ++q) hj[q] = ho[q - r];
    }
  }
};

/// The kernel table of instruction set S.
template <class S>
const NnKernels& nnKernelTable() {
  using A = NnActivations<S>;
  static const NnKernels t{&NnGemm<S>::gemm, &A::expN, &A::sigmoidN, &A::tanhN, &A::lstm, &A::gru};
  return t;
}

}  // namespace
}  // namespace covnav::prediction::detail
