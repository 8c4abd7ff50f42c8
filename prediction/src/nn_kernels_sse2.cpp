// The network kernels for the x86-64 baseline (SSE2, 4 floats per vector); see nn_gemm_kernel.h.
#include <emmintrin.h>

#include "nn_gemm_kernel.h"

namespace covnav::prediction::detail {

namespace {

struct Sse2 {
  using V = __m128;
  static constexpr int kLanes = 4;
  static V zero() { return _mm_setzero_ps(); }
  static V load(const float* p) { return _mm_loadu_ps(p); }
  static void store(float* p, V v) { _mm_storeu_ps(p, v); }
  static V broadcast(float x) { return _mm_set1_ps(x); }
  static V madd(V a, V b, V c) { return _mm_add_ps(c, _mm_mul_ps(a, b)); }
  static float maddScalar(float a, float b, float c) { return c + a * b; }
};

}  // namespace

const NnKernels& nnKernelsSse2() { return NnGemm<Sse2>::table(); }

}  // namespace covnav::prediction::detail
