// The run-time dispatched network kernels (prediction/src/nn_kernels.h) against a double-precision
// product, on every instruction set this CPU has.
#include "nn_kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace covnav::prediction::detail {
namespace {

std::vector<core::Isa> isas() {
  std::vector<core::Isa> out = {core::Isa::kSse2};
  if (core::isaSupported(core::Isa::kAvx2)) out.push_back(core::Isa::kAvx2);
  return out;
}

std::vector<float> randomFloats(std::size_t n, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

TEST(NnKernels, GemmMatchesADoubleProductForOddShapesAndStrides) {
  std::mt19937 rng(5);
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    const NnKernels& k = nnKernels(isa);
    for (int m : {1, 3, 7, 8, 17, 33, 64}) {
      for (int n : {1, 2, 5, 12}) {
        for (int kk : {1, 3, 16, 33}) {
          const int lda = m + 2, ldb = kk + 1, ldc = m + 3;  // strided, as for blocks of a matrix
          const auto a = randomFloats(static_cast<std::size_t>(lda) * kk, rng);
          const auto b = randomFloats(static_cast<std::size_t>(ldb) * n, rng);
          auto c = randomFloats(static_cast<std::size_t>(ldc) * n, rng);
          const auto c0 = c;
          for (bool acc : {false, true}) {
            c = c0;
            k.gemm(m, n, kk, a.data(), lda, b.data(), ldb, c.data(), ldc, acc);
            for (int j = 0; j < n; ++j) {
              for (int i = 0; i < ldc; ++i) {
                const std::size_t at = i + static_cast<std::size_t>(j) * ldc;
                if (i >= m) {  // outside the m rows: untouched
                  EXPECT_EQ(c[at], c0[at]);
                  continue;
                }
                double s = acc ? c0[at] : 0.0, mag = std::abs(s);
                for (int p = 0; p < kk; ++p) {
                  const double t = double(a[i + p * lda]) * double(b[p + j * ldb]);
                  s += t;
                  mag += std::abs(t);
                }
                EXPECT_NEAR(c[at], s, 1e-6 * mag + 1e-30)
                    << "m " << m << " n " << n << " k " << kk << " i " << i << " j " << j;
              }
            }
          }
        }
      }
    }
  }
}

TEST(NnKernels, GemmColumnsDoNotDependOnTheirNeighboursOrTheCall) {
  std::mt19937 rng(6);
  const int m = 37, n = 11, kk = 29;
  const auto a = randomFloats(m * kk, rng), b = randomFloats(kk * n, rng);
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    const NnKernels& k = nnKernels(isa);
    std::vector<float> all(m * n), again(m * n), one(m);
    k.gemm(m, n, kk, a.data(), m, b.data(), kk, all.data(), m, false);
    k.gemm(m, n, kk, a.data(), m, b.data(), kk, again.data(), m, false);
    EXPECT_EQ(0, std::memcmp(all.data(), again.data(), all.size() * sizeof(float)));
    for (int j = 0; j < n; ++j) {  // column j alone: the same bits as inside the block of 4
      k.gemm(m, 1, kk, a.data(), m, b.data() + j * kk, kk, one.data(), m, false);
      EXPECT_EQ(0, std::memcmp(one.data(), all.data() + j * m, m * sizeof(float)))
          << "column " << j;
    }
  }
}

}  // namespace
}  // namespace covnav::prediction::detail
