// The network kernels for AVX2 + FMA (8 floats per vector). This file alone is compiled with
// -mavx2 -mfma (prediction/CMakeLists.txt) and is called only when the CPU has both; see
// nn_gemm_kernel.h and nn_activation_kernel.h.
#include <immintrin.h>

#include "networks/nn_activation_kernel.h"

namespace covnav::prediction::detail {

namespace {

struct Avx2 {
  using V = __m256;
  using I = __m256i;
  static constexpr int kLanes = 8;
  static constexpr int kGemmVecs = 2;
  static V zero() { return _mm256_setzero_ps(); }
  static V load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
  static V broadcast(float x) { return _mm256_set1_ps(x); }
  static V madd(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
  static float maddScalar(float a, float b, float c) { return __builtin_fmaf(a, b, c); }
  static V add(V a, V b) { return _mm256_add_ps(a, b); }
  static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
  static V div(V a, V b) { return _mm256_div_ps(a, b); }
  static V min(V a, V b) { return _mm256_min_ps(a, b); }
  static V max(V a, V b) { return _mm256_max_ps(a, b); }
  static V less(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static V select(V m, V a, V b) { return _mm256_blendv_ps(b, a, m); }
  static V absValue(V a) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), a); }
  static V signBits(V a) { return _mm256_and_ps(_mm256_set1_ps(-0.0f), a); }
  static V orBits(V a, V b) { return _mm256_or_ps(a, b); }
  static I roundToInt(V a) { return _mm256_cvtps_epi32(a); }
  static V toFloat(I n) { return _mm256_cvtepi32_ps(n); }
  static V pow2(I n) {
    return _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_add_epi32(n, _mm256_set1_epi32(127)), 23));
  }
};

}  // namespace

const NnKernels& nnKernelsAvx2() { return nnKernelTable<Avx2>(); }

}  // namespace covnav::prediction::detail
