#include "nn_kernels.h"

namespace covnav::prediction::detail {

const NnKernels& nnKernels(core::Isa isa) {
  return core::resolveIsa(isa) == core::Isa::kAvx2 ? nnKernelsAvx2() : nnKernelsSse2();
}

}  // namespace covnav::prediction::detail
