// The batch kernels for the x86-64 baseline (SSE2, 2 doubles per vector). Compiled with the
// library's default flags; see batch_risk_kernel.h.
#include <emmintrin.h>

#include "batch_risk_kernel.h"

namespace covnav::collision::detail {

namespace {

struct Sse2 {
  using V = __m128d;
  static constexpr int kLanes = 2;
  static V set1(double x) { return _mm_set1_pd(x); }
  static V load(const double* p) { return _mm_loadu_pd(p); }
  static void store(double* p, V v) { _mm_storeu_pd(p, v); }
  static V add(V a, V b) { return _mm_add_pd(a, b); }
  static V sub(V a, V b) { return _mm_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm_mul_pd(a, b); }
  static V div(V a, V b) { return _mm_div_pd(a, b); }
  static V sqrt(V a) { return _mm_sqrt_pd(a); }
  static V min(V a, V b) { return _mm_min_pd(a, b); }
  static V max(V a, V b) { return _mm_max_pd(a, b); }
  static V fma(V a, V b, V c) { return _mm_add_pd(_mm_mul_pd(a, b), c); }
  static V fnma(V a, V b, V c) { return _mm_sub_pd(c, _mm_mul_pd(a, b)); }
  static V abs(V a) { return _mm_andnot_pd(_mm_set1_pd(-0.0), a); }
  static V copySign(V mag, V sign) {
    const V m = _mm_set1_pd(-0.0);
    return _mm_or_pd(_mm_andnot_pd(m, mag), _mm_and_pd(m, sign));
  }
  static V select(V mask, V a, V b) {
    return _mm_or_pd(_mm_and_pd(mask, a), _mm_andnot_pd(mask, b));
  }
  static V negSelect(V s, V a, V b) {
    // Each lane's sign bit spread over the lane: the high 32-bit half shifted arithmetically.
    const __m128i hi = _mm_srai_epi32(_mm_castpd_si128(s), 31);
    return select(_mm_castsi128_pd(_mm_shuffle_epi32(hi, _MM_SHUFFLE(3, 3, 1, 1))), a, b);
  }
  static V lessEqual(V a, V b) { return _mm_cmple_pd(a, b); }
  static V equal(V a, V b) { return _mm_cmpeq_pd(a, b); }
  static V greater(V a, V b) { return _mm_cmpgt_pd(a, b); }
  static V pow2(V k) {
    const V biased = _mm_add_pd(k, _mm_set1_pd(kRoundMagic + 1023.0));
    return _mm_castsi128_pd(_mm_slli_epi64(_mm_castpd_si128(biased), 52));
  }
  static void millsRows(const double* table, V x, V* dx, V* c) {
    const __m128i i = _mm_cvttpd_epi32(_mm_mul_pd(x, _mm_set1_pd(16.0)));
    const V centre =
        _mm_mul_pd(_mm_add_pd(_mm_cvtepi32_pd(i), _mm_set1_pd(0.5)), _mm_set1_pd(1.0 / 16.0));
    *dx = _mm_sub_pd(x, centre);
    const double* r0 = table + 8 * _mm_cvtsi128_si32(i);
    const double* r1 = table + 8 * _mm_cvtsi128_si32(_mm_shuffle_epi32(i, 1));
    auto pair = [&](int k) {
      const V a = _mm_loadu_pd(r0 + k), b = _mm_loadu_pd(r1 + k);
      c[k] = _mm_unpacklo_pd(a, b);
      c[k + 1] = _mm_unpackhi_pd(a, b);
    };
    pair(0);
    pair(2);
    pair(4);
    pair(6);
  }
};

}  // namespace

const BatchKernels& batchKernelsSse2() { return BatchKernel<Sse2>::table(); }

}  // namespace covnav::collision::detail
