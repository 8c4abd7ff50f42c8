// The network kernels for AVX2 + FMA (8 floats per vector). This file alone is compiled with
// -mavx2 -mfma (prediction/CMakeLists.txt) and is called only when the CPU has both; see
// nn_gemm_kernel.h.
#include <immintrin.h>

#include "nn_gemm_kernel.h"

namespace covnav::prediction::detail {

namespace {

struct Avx2 {
  using V = __m256;
  static constexpr int kLanes = 8;
  static V zero() { return _mm256_setzero_ps(); }
  static V load(const float* p) { return _mm256_loadu_ps(p); }
  static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
  static V broadcast(float x) { return _mm256_set1_ps(x); }
  static V madd(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
  static float maddScalar(float a, float b, float c) { return __builtin_fmaf(a, b, c); }
};

}  // namespace

const NnKernels& nnKernelsAvx2() { return NnGemm<Avx2>::table(); }

}  // namespace covnav::prediction::detail
