#include "networks/nn_kernels.h"

namespace covnav::prediction::detail {

const NnKernels& nnKernels(core::Isa isa) {
  switch (core::resolveIsa(isa)) {
    case core::Isa::kAvx512:
      return nnKernelsAvx512();
    case core::Isa::kAvx2:
      return nnKernelsAvx2();
    default:
      return nnKernelsSse2();
  }
}

}  // namespace covnav::prediction::detail
