#pragma once

// covnav's own hot network kernels, one translation unit per instruction set
// (nn_kernels_sse2.cpp, nn_kernels_avx2.cpp) chosen once at run time through core::activeIsa().
// Only plain pointers and integers cross this boundary (no Eigen type, no template), so nothing
// compiled with AVX2 flags can be linked into the baseline path: the hazard of compiling Eigen
// itself with different flags in units that link together does not arise.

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
};

/// The kernels for `isa` (kAuto: core::activeIsa()); throws covnav::Error when the CPU lacks it.
const NnKernels& nnKernels(core::Isa isa = core::Isa::kAuto);

const NnKernels& nnKernelsSse2();
const NnKernels& nnKernelsAvx2();

}  // namespace covnav::prediction::detail
