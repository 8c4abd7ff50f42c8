#pragma once

// The boundary between batch_risk.cpp and the per-instruction-set kernels
// (batch_risk_sse2.cpp, batch_risk_avx2.cpp): plain structs of pointers and doubles, no Eigen and
// no templates, so nothing compiled with one set of flags is shared with the other.

#include <cstddef>
#include <cstdint>

namespace covnav::collision::detail {

/// Inputs and outputs of one kernel call. Disc arrays have stride 0 (one disc for every element)
/// or 1 (disc i for element i).
struct BatchKernelArgs {
  std::size_t n = 0;
  const double *mean_x = nullptr, *mean_y = nullptr;
  const double *cov_xx = nullptr, *cov_xy = nullptr, *cov_yy = nullptr;
  const double *disc_x = nullptr, *disc_y = nullptr, *radius = nullptr;
  std::size_t disc_stride = 0;
  const double* mills = nullptr;  ///< millsTable()
  /// 0: none, 1: half-plane, 2: annulus, 3: both (BatchRiskOptions::Screening's order).
  int screening = 0;
  double screen_below = 0.0;
  double* out = nullptr;
  /// Per element, BatchPath's values; may be null. The exact kernel writes NaN to out[i] (and
  /// kScalar to path[i]) where batch_risk.cpp must call the scalar discProbability().
  std::uint8_t* path = nullptr;
};

/// The kernels of one instruction set.
struct BatchKernels {
  void (*exact)(const BatchKernelArgs&);
  void (*half_plane)(const BatchKernelArgs&);
  void (*annulus)(const BatchKernelArgs&);
};

const BatchKernels& batchKernelsSse2();
const BatchKernels& batchKernelsAvx2();
const BatchKernels& batchKernelsAvx512();

}  // namespace covnav::collision::detail
