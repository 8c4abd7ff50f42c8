#pragma once

// The float GEMM of nn_kernels.h, written once over a SIMD traits class S and instantiated by
// nn_kernels_sse2.cpp and nn_kernels_avx2.cpp with their own flags. Internal linkage only (an
// anonymous namespace) and no standard-library templates, so no function compiled for one
// instruction set can be chosen by the linker for the other.
//
// S provides: V (S::kLanes floats), zero(), load, store, broadcast, madd(a, b, c) = c + a b (fused
// on AVX2) and the scalar maddScalar(a, b, c) with the same rounding as one lane of madd.

#include "networks/nn_kernels.h"

namespace covnav::prediction::detail {
namespace {

template <class S>
struct NnGemm {
  using V = typename S::V;
  static constexpr int kLanes = S::kLanes;

  /// Rows [i, i + 2 kLanes) of columns [j, j + cols), cols <= 4: 2 x cols accumulators in
  /// registers, one pass over k.
  template <int kCols>
  static void block2(int i, int j, int k, const float* a, int lda, const float* b, int ldb,
                     float* c, int ldc, bool acc) {
    V r0[kCols], r1[kCols];
    for (int q = 0; q < kCols; ++q) {
      r0[q] = acc ? S::load(c + i + (j + q) * ldc) : S::zero();
      r1[q] = acc ? S::load(c + i + kLanes + (j + q) * ldc) : S::zero();
    }
    for (int p = 0; p < k; ++p) {
      const V a0 = S::load(a + i + p * lda), a1 = S::load(a + i + kLanes + p * lda);
      for (int q = 0; q < kCols; ++q) {
        const V bq = S::broadcast(b[p + (j + q) * ldb]);
        r0[q] = S::madd(a0, bq, r0[q]);
        r1[q] = S::madd(a1, bq, r1[q]);
      }
    }
    for (int q = 0; q < kCols; ++q) {
      S::store(c + i + (j + q) * ldc, r0[q]);
      S::store(c + i + kLanes + (j + q) * ldc, r1[q]);
    }
  }

  /// Rows [i, i + kLanes) of columns [j, j + cols).
  template <int kCols>
  static void block1(int i, int j, int k, const float* a, int lda, const float* b, int ldb,
                     float* c, int ldc, bool acc) {
    V r[kCols];
    for (int q = 0; q < kCols; ++q) r[q] = acc ? S::load(c + i + (j + q) * ldc) : S::zero();
    for (int p = 0; p < k; ++p) {
      const V a0 = S::load(a + i + p * lda);
      for (int q = 0; q < kCols; ++q) r[q] = S::madd(a0, S::broadcast(b[p + (j + q) * ldb]), r[q]);
    }
    for (int q = 0; q < kCols; ++q) S::store(c + i + (j + q) * ldc, r[q]);
  }

  template <int kCols>
  static void columns(int m, int j, int k, const float* a, int lda, const float* b, int ldb,
                      float* c, int ldc, bool acc) {
    int i = 0;
    for (; i + 2 * kLanes <= m; i += 2 * kLanes)
      block2<kCols>(i, j, k, a, lda, b, ldb, c, ldc, acc);
    for (; i + kLanes <= m; i += kLanes) block1<kCols>(i, j, k, a, lda, b, ldb, c, ldc, acc);
    for (; i < m; ++i) {  // the last rows one at a time, same rounding as a vector lane
      for (int q = 0; q < kCols; ++q) {
        float s = acc ? c[i + (j + q) * ldc] : 0.0f;
        for (int p = 0; p < k; ++p) s = S::maddScalar(a[i + p * lda], b[p + (j + q) * ldb], s);
        c[i + (j + q) * ldc] = s;
      }
    }
  }

  static void gemm(int m, int n, int k, const float* a, int lda, const float* b, int ldb, float* c,
                   int ldc, bool acc) {
    int j = 0;
    for (; j + 4 <= n; j += 4) columns<4>(m, j, k, a, lda, b, ldb, c, ldc, acc);
    for (; j < n; ++j) columns<1>(m, j, k, a, lda, b, ldb, c, ldc, acc);
  }
};

}  // namespace
}  // namespace covnav::prediction::detail
