// The network kernels for the x86-64 baseline (SSE2, 4 floats per vector); see nn_gemm_kernel.h
// and nn_activation_kernel.h.
#include <emmintrin.h>

#include "networks/nn_activation_kernel.h"

namespace covnav::prediction::detail {

namespace {

struct Sse2 {
  using V = __m128;
  using I = __m128i;
  static constexpr int kLanes = 4;
  static constexpr int kGemmVecs = 2;
  static V zero() { return _mm_setzero_ps(); }
  static V load(const float* p) { return _mm_loadu_ps(p); }
  static void store(float* p, V v) { _mm_storeu_ps(p, v); }
  static V broadcast(float x) { return _mm_set1_ps(x); }
  static V madd(V a, V b, V c) { return _mm_add_ps(c, _mm_mul_ps(a, b)); }
  static float maddScalar(float a, float b, float c) { return c + a * b; }
  static V add(V a, V b) { return _mm_add_ps(a, b); }
  static V sub(V a, V b) { return _mm_sub_ps(a, b); }
  static V mul(V a, V b) { return _mm_mul_ps(a, b); }
  static V div(V a, V b) { return _mm_div_ps(a, b); }
  static V min(V a, V b) { return _mm_min_ps(a, b); }
  static V max(V a, V b) { return _mm_max_ps(a, b); }
  static V less(V a, V b) { return _mm_cmplt_ps(a, b); }
  static V select(V m, V a, V b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
  static V absValue(V a) { return _mm_andnot_ps(_mm_set1_ps(-0.0f), a); }
  static V signBits(V a) { return _mm_and_ps(_mm_set1_ps(-0.0f), a); }
  static V orBits(V a, V b) { return _mm_or_ps(a, b); }
  static I roundToInt(V a) { return _mm_cvtps_epi32(a); }
  static V toFloat(I n) { return _mm_cvtepi32_ps(n); }
  static V pow2(I n) {
    return _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(n, _mm_set1_epi32(127)), 23));
  }
};

}  // namespace

const NnKernels& nnKernelsSse2() { return nnKernelTable<Sse2>(); }

}  // namespace covnav::prediction::detail
