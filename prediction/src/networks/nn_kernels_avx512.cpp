// The network kernels for AVX-512 (16 floats per vector). This file alone is compiled with
// -mavx512f -mavx512dq -mavx2 -mfma (prediction/CMakeLists.txt) and is called only when the CPU
// and the OS support AVX-512 F and DQ (core::isaSupported); see nn_gemm_kernel.h and
// nn_activation_kernel.h. Every element goes through the same operations as on the AVX2 path
// (fused multiply-adds in the same order, the same polynomials, scalar fmaf for rows past the last
// full vector), so the results are bit-identical to it; only the vector width differs.
#include <immintrin.h>

#include "networks/nn_activation_kernel.h"

namespace covnav::prediction::detail {

namespace {

struct Avx512 {
  using V = __m512;
  using I = __m512i;
  static constexpr int kLanes = 16;
  static constexpr int kGemmVecs = 4;
  static V zero() { return _mm512_setzero_ps(); }
  static V load(const float* p) { return _mm512_loadu_ps(p); }
  static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
  static V broadcast(float x) { return _mm512_set1_ps(x); }
  static V madd(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }
  static float maddScalar(float a, float b, float c) { return __builtin_fmaf(a, b, c); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V div(V a, V b) { return _mm512_div_ps(a, b); }
  static V min(V a, V b) { return _mm512_min_ps(a, b); }
  static V max(V a, V b) { return _mm512_max_ps(a, b); }
  // Masks travel as vectors of all-ones or all-zeros lanes, as on AVX2 (the kernels' interface).
  static V less(V a, V b) {
    return _mm512_castsi512_ps(_mm512_movm_epi32(_mm512_cmp_ps_mask(a, b, _CMP_LT_OQ)));
  }
  static V select(V m, V a, V b) {
    return _mm512_mask_blend_ps(_mm512_movepi32_mask(_mm512_castps_si512(m)), b, a);
  }
  static V absValue(V a) { return _mm512_andnot_ps(_mm512_set1_ps(-0.0f), a); }
  static V signBits(V a) { return _mm512_and_ps(_mm512_set1_ps(-0.0f), a); }
  static V orBits(V a, V b) { return _mm512_or_ps(a, b); }
  static I roundToInt(V a) { return _mm512_cvtps_epi32(a); }
  static V toFloat(I n) { return _mm512_cvtepi32_ps(n); }
  static V pow2(I n) {
    return _mm512_castsi512_ps(_mm512_slli_epi32(_mm512_add_epi32(n, _mm512_set1_epi32(127)), 23));
  }
};

}  // namespace

const NnKernels& nnKernelsAvx512() { return nnKernelTable<Avx512>(); }

}  // namespace covnav::prediction::detail
