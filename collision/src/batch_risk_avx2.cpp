// The batch kernels for AVX2 + FMA (4 doubles per vector). This file alone is compiled with
// -mavx2 -mfma (collision/CMakeLists.txt) and is called only when the CPU has both; see
// batch_risk_kernel.h.
#include <immintrin.h>

#include "batch_risk_kernel.h"

namespace covnav::collision::detail {

namespace {

struct Avx2 {
  using V = __m256d;
  static constexpr int kLanes = 4;
  static V set1(double x) { return _mm256_set1_pd(x); }
  static V load(const double* p) { return _mm256_loadu_pd(p); }
  static void store(double* p, V v) { _mm256_storeu_pd(p, v); }
  static V add(V a, V b) { return _mm256_add_pd(a, b); }
  static V sub(V a, V b) { return _mm256_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm256_mul_pd(a, b); }
  static V div(V a, V b) { return _mm256_div_pd(a, b); }
  static V sqrt(V a) { return _mm256_sqrt_pd(a); }
  static V min(V a, V b) { return _mm256_min_pd(a, b); }
  static V max(V a, V b) { return _mm256_max_pd(a, b); }
  static V fma(V a, V b, V c) { return _mm256_fmadd_pd(a, b, c); }
  static V fnma(V a, V b, V c) { return _mm256_fnmadd_pd(a, b, c); }
  static V abs(V a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
  static V copySign(V mag, V sign) {
    const V m = _mm256_set1_pd(-0.0);
    return _mm256_or_pd(_mm256_andnot_pd(m, mag), _mm256_and_pd(m, sign));
  }
  static V select(V mask, V a, V b) { return _mm256_blendv_pd(b, a, mask); }
  static V negSelect(V s, V a, V b) { return _mm256_blendv_pd(b, a, s); }
  static V lessEqual(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
  static V equal(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_EQ_OQ); }
  static V greater(V a, V b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
  static V pow2(V k) {
    const V biased = _mm256_add_pd(k, _mm256_set1_pd(kRoundMagic + 1023.0));
    return _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_castpd_si256(biased), 52));
  }
  static void millsRows(const double* table, V x, V* dx, V* c) {
    const __m128i i = _mm256_cvttpd_epi32(_mm256_mul_pd(x, _mm256_set1_pd(16.0)));
    const V centre = _mm256_mul_pd(_mm256_add_pd(_mm256_cvtepi32_pd(i), _mm256_set1_pd(0.5)),
                                   _mm256_set1_pd(1.0 / 16.0));
    *dx = _mm256_sub_pd(x, centre);
    alignas(16) int idx[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(idx), i);
    const double* r0 = table + 8 * idx[0];
    const double* r1 = table + 8 * idx[1];
    const double* r2 = table + 8 * idx[2];
    const double* r3 = table + 8 * idx[3];
    // Rows 0 and 2 in one register, 1 and 3 in another; unpacking gives coefficients k and k + 1
    // of all four lanes (a 4x2 transpose per pair of coefficients).
    auto pair = [&](int k) {
      const V a = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(r0 + k)),
                                       _mm_loadu_pd(r2 + k), 1);
      const V b = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(r1 + k)),
                                       _mm_loadu_pd(r3 + k), 1);
      c[k] = _mm256_unpacklo_pd(a, b);
      c[k + 1] = _mm256_unpackhi_pd(a, b);
    };
    pair(0);
    pair(2);
    pair(4);
    pair(6);
  }
};

}  // namespace

const BatchKernels& batchKernelsAvx2() { return BatchKernel<Avx2>::table(); }

}  // namespace covnav::collision::detail
