// The floating-point ceiling of one thread of this machine: fused multiply-adds on independent
// registers (no loads), the most a float kernel such as covnav's network GEMM could reach. Prints
// GFLOP/s for AVX2 + FMA (8 floats per instruction) and, where the CPU has it, AVX-512 (16), each
// the best of several timed rounds, so a reader can put `covnav bench predict`'s achieved rate
// beside the machine's (docs/results.md, issue 13). Run: build/bin/bench_fma_peak
#include <immintrin.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace {

constexpr int kChains = 12;  // independent accumulators: enough to cover the FMA latency

template <class Step>
double bestGflops(long iterations, double flops_per_iteration, Step step) {
  double best = 0.0;
  for (int round = 0; round < 7; ++round) {
    const auto t0 = std::chrono::steady_clock::now();
    step(iterations);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, iterations * flops_per_iteration / s * 1e-9);
  }
  return best;
}

__attribute__((target("avx2,fma"))) float runAvx2(long iterations) {
  __m256 a[kChains];
  for (int i = 0; i < kChains; ++i) a[i] = _mm256_set1_ps(1.0f + 1e-7f * static_cast<float>(i));
  const __m256 b = _mm256_set1_ps(0.9999999f), c = _mm256_set1_ps(1e-8f);
  for (long k = 0; k < iterations; ++k) {
#pragma GCC unroll 12
    for (int i = 0; i < kChains; ++i) a[i] = _mm256_fmadd_ps(a[i], b, c);
  }
  float sum = 0.0f;
  for (int i = 0; i < kChains; ++i) sum += _mm256_cvtss_f32(a[i]);
  return sum;
}

__attribute__((target("avx512f"))) float runAvx512(long iterations) {
  __m512 a[kChains];
  for (int i = 0; i < kChains; ++i) a[i] = _mm512_set1_ps(1.0f + 1e-7f * static_cast<float>(i));
  const __m512 b = _mm512_set1_ps(0.9999999f), c = _mm512_set1_ps(1e-8f);
  for (long k = 0; k < iterations; ++k) {
#pragma GCC unroll 12
    for (int i = 0; i < kChains; ++i) a[i] = _mm512_fmadd_ps(a[i], b, c);
  }
  float sum = 0.0f;
  for (int i = 0; i < kChains; ++i) sum += _mm512_cvtss_f32(a[i]);
  return sum;
}

volatile float sink;

}  // namespace

int main() {
  constexpr long kIterations = 20000000;
  if (!__builtin_cpu_supports("avx2") || !__builtin_cpu_supports("fma")) {
    std::printf("bench_fma_peak: this CPU has no AVX2 + FMA\n");
    return 0;
  }
  const double avx2 = bestGflops(kIterations, kChains * 8 * 2.0, [](long n) { sink = runAvx2(n); });
  std::printf("one thread, float FMA peak, AVX2 + FMA: %.1f GFLOP/s\n", avx2);
  if (__builtin_cpu_supports("avx512f")) {
    const double avx512 =
        bestGflops(kIterations, kChains * 16 * 2.0, [](long n) { sink = runAvx512(n); });
    std::printf("one thread, float FMA peak, AVX-512:    %.1f GFLOP/s\n", avx512);
  }
  return 0;
}
