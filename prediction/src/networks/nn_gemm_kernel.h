#pragma once

// The float GEMM of nn_kernels.h, written once over a SIMD traits class S and instantiated by
// nn_kernels_sse2.cpp and nn_kernels_avx2.cpp with their own flags. Internal linkage only (an
// anonymous namespace) and no standard-library templates, so no function compiled for one
// instruction set can be chosen by the linker for the other.
//
// S provides: V (S::kLanes floats), kGemmVecs (vectors of rows per register block: 2, or 4 with
// AVX-512's 32 registers), zero(), load, store, broadcast, madd(a, b, c) = c + a b (fused on
// AVX2 and AVX-512) and the scalar maddScalar(a, b, c) with the same rounding as one lane of madd.

#include "networks/nn_kernels.h"

namespace covnav::prediction::detail {
namespace {

template <class S>
struct NnGemm {
  using V = typename S::V;
  static constexpr int kLanes = S::kLanes;

  /// Rows [i, i + kVecs kLanes) of columns [j, j + kCols), kCols <= 4: kVecs x kCols
  /// accumulators in registers, one pass over k.
  template <int kVecs, int kCols>
  static void block(int i, int j, int k, const float* a, int lda, const float* b, int ldb, float* c,
                    int ldc, bool acc) {
    V r[kVecs][kCols];
    for (int q = 0; q < kCols; ++q) {
      for (int v = 0; v < kVecs; ++v) {
        r[v][q] = acc ? S::load(c + i + v * kLanes + (j + q) * ldc) : S::zero();
      }
    }
    for (int p = 0; p < k; ++p) {
      V av[kVecs];
      for (int v = 0; v < kVecs; ++v) av[v] = S::load(a + i + v * kLanes + p * lda);
      for (int q = 0; q < kCols; ++q) {
        const V bq = S::broadcast(b[p + (j + q) * ldb]);
        for (int v = 0; v < kVecs; ++v) r[v][q] = S::madd(av[v], bq, r[v][q]);
      }
    }
    for (int q = 0; q < kCols; ++q) {
      for (int v = 0; v < kVecs; ++v) S::store(c + i + v * kLanes + (j + q) * ldc, r[v][q]);
    }
  }

  template <int kCols>
  static void columns(int m, int j, int k, const float* a, int lda, const float* b, int ldb,
                      float* c, int ldc, bool acc) {
    int i = 0;
    // S::kGemmVecs vectors of rows per block where the registers allow it (AVX-512's 32), then
    // two, then one: the order of every element's sum over k is the same in all of them.
    if constexpr (S::kGemmVecs > 2) {
      for (; i + S::kGemmVecs * kLanes <= m; i += S::kGemmVecs * kLanes)
        block<S::kGemmVecs, kCols>(i, j, k, a, lda, b, ldb, c, ldc, acc);
    }
    for (; i + 2 * kLanes <= m; i += 2 * kLanes)
      block<2, kCols>(i, j, k, a, lda, b, ldb, c, ldc, acc);
    for (; i + kLanes <= m; i += kLanes) block<1, kCols>(i, j, k, a, lda, b, ldb, c, ldc, acc);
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
