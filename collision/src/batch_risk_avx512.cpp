// The batch kernels for AVX-512 (8 doubles per vector). This file alone is compiled with
// -mavx512f -mavx512dq -mavx2 -mfma (collision/CMakeLists.txt) and is called only when the CPU
// and the OS support AVX-512 F and DQ (core::isaSupported); see batch_risk_kernel.h. The
// arithmetic per node is the AVX2 unit's; node counts are rounded up to a multiple of 8 instead
// of 4 and the lanes are summed in another grouping, so results agree with the other units to
// rounding, not bit for bit.
#include <immintrin.h>

#include "batch_risk_kernel.h"

namespace covnav::collision::detail {

namespace {

struct Avx512 {
  using V = __m512d;
  static constexpr int kLanes = 8;
  static V set1(double x) { return _mm512_set1_pd(x); }
  static V load(const double* p) { return _mm512_loadu_pd(p); }
  static void store(double* p, V v) { _mm512_storeu_pd(p, v); }
  static V add(V a, V b) { return _mm512_add_pd(a, b); }
  static V sub(V a, V b) { return _mm512_sub_pd(a, b); }
  static V mul(V a, V b) { return _mm512_mul_pd(a, b); }
  static V div(V a, V b) { return _mm512_div_pd(a, b); }
  static V sqrt(V a) { return _mm512_sqrt_pd(a); }
  static V min(V a, V b) { return _mm512_min_pd(a, b); }
  static V max(V a, V b) { return _mm512_max_pd(a, b); }
  static V fma(V a, V b, V c) { return _mm512_fmadd_pd(a, b, c); }
  static V fnma(V a, V b, V c) { return _mm512_fnmadd_pd(a, b, c); }
  static V abs(V a) { return _mm512_andnot_pd(_mm512_set1_pd(-0.0), a); }
  static V copySign(V mag, V sign) {
    const V m = _mm512_set1_pd(-0.0);
    return _mm512_or_pd(_mm512_andnot_pd(m, mag), _mm512_and_pd(m, sign));
  }
  // Masks travel as vectors of all-ones or all-zeros lanes, as on AVX2 (the kernel's interface);
  // a lane's mask bit is its sign bit, as blendv reads it.
  static __mmask8 bits(V m) { return _mm512_movepi64_mask(_mm512_castpd_si512(m)); }
  static V mask(__mmask8 k) { return _mm512_castsi512_pd(_mm512_movm_epi64(k)); }
  static V select(V m, V a, V b) { return _mm512_mask_blend_pd(bits(m), b, a); }
  static V negSelect(V s, V a, V b) { return _mm512_mask_blend_pd(bits(s), b, a); }
  static V lessEqual(V a, V b) { return mask(_mm512_cmp_pd_mask(a, b, _CMP_LE_OQ)); }
  static V equal(V a, V b) { return mask(_mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ)); }
  static V greater(V a, V b) { return mask(_mm512_cmp_pd_mask(a, b, _CMP_GT_OQ)); }
  static V pow2(V k) {
    const V biased = _mm512_add_pd(k, _mm512_set1_pd(kRoundMagic + 1023.0));
    return _mm512_castsi512_pd(_mm512_slli_epi64(_mm512_castpd_si512(biased), 52));
  }
  static void millsRows(const double* table, V x, V* dx, V* c) {
    const __m256i i = _mm512_cvttpd_epi32(_mm512_mul_pd(x, _mm512_set1_pd(16.0)));
    const V centre = _mm512_mul_pd(_mm512_add_pd(_mm512_cvtepi32_pd(i), _mm512_set1_pd(0.5)),
                                   _mm512_set1_pd(1.0 / 16.0));
    *dx = _mm512_sub_pd(x, centre);
    // Row r of the table starts at 8 r: coefficient k of every lane is one gather.
    const __m256i row = _mm256_slli_epi32(i, 3);
    for (int k = 0; k < 8; ++k) c[k] = _mm512_i32gather_pd(row, table + k, 8);
  }
};

}  // namespace

const BatchKernels& batchKernelsAvx512() { return BatchKernel<Avx512>::table(); }

}  // namespace covnav::collision::detail
