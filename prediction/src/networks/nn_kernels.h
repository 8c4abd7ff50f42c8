#pragma once

// covnav's own hot network kernels, one translation unit per instruction set
// (nn_kernels_sse2.cpp, nn_kernels_avx2.cpp, nn_kernels_avx512.cpp) chosen once at run time through
// core::activeIsa(). Only plain pointers and integers cross this boundary (no Eigen type, no
// template), so nothing compiled with AVX2 flags can be linked into the baseline path: the hazard
// of compiling Eigen itself with different flags in units that link together does not arise.

#include "covnav/core/isa.h"

namespace covnav::prediction::detail {

/// The kernels of one instruction set.
struct NnKernels {
  /// C = A B (or C += A B with `accumulate`), column-major float matrices: A [m, k] with leading
  /// dimension lda, B [k, n] (ldb), C [m, n] (ldc). Every element is one sum over k in increasing
  /// order (fused multiply-adds on AVX2), so a result does not depend on the shapes around it, on
  /// alignment or on the call: bit-identical between calls and threads on one instruction set.
  void (*gemm)(int m, int n, int k, const float* a, int lda, const float* b, int ldb, float* c,
               int ldc, bool accumulate);
  /// x <- exp(x), sigmoid(x) or tanh(x) for `count` contiguous floats (nn_activation_kernel.h
  /// gives the functions and their accuracy).
  void (*exp)(int count, float* x);
  void (*sigmoid)(int count, float* x);
  void (*tanh)(int count, float* x);
  /// The LSTM cell update of n columns: g [4H, n] the pre-activations W_ih x + W_hh h without
  /// bias (gate order i, f, g, o; leading dimension 4H), b [4H] the summed biases, c and h [H, n]
  /// (leading dimension H): c <- sigmoid(f) c + sigmoid(i) tanh(g), h <- sigmoid(o) tanh(c).
  void (*lstm)(int H, int n, const float* g, const float* b, float* h, float* c);
  /// The GRU cell update of n columns: gi = W_ih x + b_ih and gh = W_hh h + b_hh, each [3H, n]
  /// (gate order r, z, n; leading dimension 3H), h [H, n]: r = sigmoid(gi_r + gh_r),
  /// z = sigmoid(gi_z + gh_z), u = tanh(gi_n + r gh_n), h <- (1 - z) u + z h.
  void (*gru)(int H, int n, const float* gi, const float* gh, float* h);
};

/// The kernels for `isa` (kAuto: core::activeIsa()); throws covnav::Error when the CPU lacks it.
const NnKernels& nnKernels(core::Isa isa = core::Isa::kAuto);

const NnKernels& nnKernelsSse2();
const NnKernels& nnKernelsAvx2();
/// AVX-512: the same operations per element as AVX2 on 16 floats per vector, so its results are
/// bit-identical to nnKernelsAvx2()'s (tests/prediction/nn_kernels_test.cpp checks it).
const NnKernels& nnKernelsAvx512();

}  // namespace covnav::prediction::detail
