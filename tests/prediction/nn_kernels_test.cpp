// The run-time dispatched network kernels (prediction/src/networks/nn_kernels.h) against a
// double-precision product, on every instruction set this CPU has.
#include "networks/nn_kernels.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace covnav::prediction::detail {
namespace {

std::vector<core::Isa> isas() { return core::supportedIsas(); }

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

/// Inputs spanning the activations' whole range: a dense grid over [-20, 20], the series/exp
/// switch of tanh at 1/2, tiny, huge and signed-zero values.
std::vector<float> activationInputs() {
  std::vector<float> x;
  for (int i = -40000; i <= 40000; ++i) x.push_back(static_cast<float>(i) * 5e-4f);
  for (float v :
       {0.5f, -0.5f, std::nextafter(0.5f, 0.0f), std::nextafter(0.5f, 1.0f), 1e-30f, -1e-30f, 1e-7f,
        -0.0f, 0.0f, 50.0f, -50.0f, 87.0f, -87.0f, 88.0f, -100.0f, 1e30f, -1e30f})
    x.push_back(v);
  return x;
}

TEST(NnKernels, ActivationsMatchDoublePrecisionAcrossTheirRange) {
  const auto x = activationInputs();
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    const NnKernels& k = nnKernels(isa);
    auto e = x, sg = x, th = x;
    k.exp(static_cast<int>(e.size()), e.data());
    k.sigmoid(static_cast<int>(sg.size()), sg.data());
    k.tanh(static_cast<int>(th.size()), th.data());
    double worst_exp = 0, worst_sig = 0, worst_tanh_abs = 0, worst_tanh_rel = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double xi = x[i];
      if (std::abs(xi) <= 87.0) {
        const double ref = std::exp(xi);
        worst_exp = std::max(worst_exp, std::abs(e[i] - ref) / ref);
      }
      const double s_ref = 1.0 / (1.0 + std::exp(-xi));
      if (s_ref > 1e-37) worst_sig = std::max(worst_sig, std::abs(sg[i] - s_ref) / s_ref);
      const double t_ref = std::tanh(xi);
      worst_tanh_abs = std::max(worst_tanh_abs, std::abs(th[i] - t_ref));
      if (t_ref != 0.0)
        worst_tanh_rel = std::max(worst_tanh_rel, std::abs(th[i] - t_ref) / std::abs(t_ref));
      EXPECT_EQ(std::signbit(th[i]), std::signbit(x[i])) << x[i];
      EXPECT_TRUE(th[i] >= -1.0f && th[i] <= 1.0f && sg[i] >= 0.0f && sg[i] <= 1.0f) << x[i];
    }
    EXPECT_LT(worst_exp, 4 * 6e-8);  // 4 ulp
    EXPECT_LT(worst_sig, 4 * 6e-8);
    EXPECT_LT(worst_tanh_abs, 4e-7);
    EXPECT_LT(worst_tanh_rel, 1e-6);
    // Saturation and NaN: exp's range ends, NaN stays NaN.
    float ends[] = {-200.0f, 200.0f, std::nanf("")};
    k.exp(3, ends);
    EXPECT_LT(ends[0], 1e-37f);
    EXPECT_GT(ends[1], 1e38f);
    EXPECT_TRUE(std::isnan(ends[2]));
    float nan3[] = {std::nanf(""), std::nanf("")};
    k.tanh(1, nan3);
    k.sigmoid(1, nan3 + 1);
    EXPECT_TRUE(std::isnan(nan3[0]) && std::isnan(nan3[1]));
  }
}

TEST(NnKernels, ActivationsOfAnElementDoNotDependOnItsPositionOrTheCount) {
  const auto x = activationInputs();
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    const NnKernels& k = nnKernels(isa);
    auto all = x;
    k.tanh(static_cast<int>(all.size()), all.data());
    for (std::size_t i = 0; i < 200; ++i) {  // one at a time (the zero-padded tail path)
      float one = x[i * 397];
      k.tanh(1, &one);
      EXPECT_EQ(0, std::memcmp(&one, &all[i * 397], sizeof(float))) << x[i * 397];
    }
  }
}

/// The LSTM and GRU cell updates against double-precision cells, for hidden sizes that fill whole
/// vectors and sizes that leave tails.
TEST(NnKernels, LstmAndGruCellUpdatesMatchDoublePrecisionCells) {
  std::mt19937 rng(7);
  auto sig = [](double v) { return 1.0 / (1.0 + std::exp(-v)); };
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    const NnKernels& k = nnKernels(isa);
    for (int H : {1, 3, 8, 13, 64}) {
      const int n = 5;
      auto g = randomFloats(4 * H * n, rng), b = randomFloats(4 * H, rng);
      for (auto& v : g) v *= 4.0f;
      auto c = randomFloats(H * n, rng), h = randomFloats(H * n, rng);
      const auto c0 = c;
      k.lstm(H, n, g.data(), b.data(), h.data(), c.data());
      for (int j = 0; j < n; ++j) {
        for (int r = 0; r < H; ++r) {
          auto pre = [&](int gate) {
            return double(g[j * 4 * H + gate * H + r]) + b[gate * H + r];
          };
          const double cr = sig(pre(1)) * c0[j * H + r] + sig(pre(0)) * std::tanh(pre(2));
          EXPECT_NEAR(c[j * H + r], cr, 1e-6 * (1 + std::abs(cr))) << H << " " << j << " " << r;
          EXPECT_NEAR(h[j * H + r], sig(pre(3)) * std::tanh(cr), 1e-6) << H << " " << j << " " << r;
        }
      }
      auto gi = randomFloats(3 * H * n, rng), gh = randomFloats(3 * H * n, rng);
      auto hg = randomFloats(H * n, rng);
      const auto h0 = hg;
      k.gru(H, n, gi.data(), gh.data(), hg.data());
      for (int j = 0; j < n; ++j) {
        for (int r = 0; r < H; ++r) {
          auto a = [&](int gate) { return double(gi[j * 3 * H + gate * H + r]); };
          auto bb = [&](int gate) { return double(gh[j * 3 * H + gate * H + r]); };
          const double rr = sig(a(0) + bb(0)), z = sig(a(1) + bb(1));
          const double u = std::tanh(a(2) + rr * bb(2));
          EXPECT_NEAR(hg[j * H + r], (1 - z) * u + z * h0[j * H + r], 1e-6) << H << " " << j;
        }
      }
    }
  }
}

// The AVX-512 unit runs every element through the same operations as the AVX2 unit, only on wider
// vectors: products, activations and cell updates are bit-identical, so every golden figure and
// parity tolerance of the AVX2 path holds for it unchanged.
TEST(NnKernels, Avx512IsBitIdenticalToAvx2) {
  if (!core::isaSupported(core::Isa::kAvx512)) GTEST_SKIP() << "this CPU has no AVX-512";
  const NnKernels& k2 = nnKernels(core::Isa::kAvx2);
  const NnKernels& k5 = nnKernels(core::Isa::kAvx512);
  std::mt19937 rng(11);
  auto same = [](const std::vector<float>& x, const std::vector<float>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(float)) == 0;
  };
  for (int m : {1, 7, 8, 15, 16, 17, 31, 32, 33, 48, 64, 100, 256}) {
    for (int n : {1, 3, 4, 12, 13}) {
      for (int kk : {1, 5, 16, 33, 64}) {
        const auto a = randomFloats(static_cast<std::size_t>(m) * kk, rng);
        const auto b = randomFloats(static_cast<std::size_t>(kk) * n, rng);
        const auto c0 = randomFloats(static_cast<std::size_t>(m) * n, rng);
        for (bool acc : {false, true}) {
          auto c2 = c0, c5 = c0;
          k2.gemm(m, n, kk, a.data(), m, b.data(), kk, c2.data(), m, acc);
          k5.gemm(m, n, kk, a.data(), m, b.data(), kk, c5.data(), m, acc);
          EXPECT_TRUE(same(c2, c5)) << "gemm m " << m << " n " << n << " k " << kk;
        }
      }
    }
  }
  for (int count : {1, 7, 16, 17, 40, 1000}) {
    std::vector<float> x(count);
    std::uniform_real_distribution<float> wide(-30.0f, 30.0f);
    for (auto& v : x) v = wide(rng);
    for (auto f : {&NnKernels::exp, &NnKernels::sigmoid, &NnKernels::tanh}) {
      auto x2 = x, x5 = x;
      (k2.*f)(count, x2.data());
      (k5.*f)(count, x5.data());
      EXPECT_TRUE(same(x2, x5)) << "activation of " << count;
    }
  }
  for (int H : {5, 16, 24, 32, 64}) {
    for (int n : {1, 3, 12}) {
      const auto g = randomFloats(static_cast<std::size_t>(4 * H) * n, rng);
      const auto bias = randomFloats(4 * H, rng);
      const auto h0 = randomFloats(static_cast<std::size_t>(H) * n, rng);
      const auto cell0 = randomFloats(static_cast<std::size_t>(H) * n, rng);
      auto h2 = h0, h5 = h0, c2 = cell0, c5 = cell0;
      k2.lstm(H, n, g.data(), bias.data(), h2.data(), c2.data());
      k5.lstm(H, n, g.data(), bias.data(), h5.data(), c5.data());
      EXPECT_TRUE(same(h2, h5) && same(c2, c5)) << "lstm H " << H << " n " << n;
      const auto gi = randomFloats(static_cast<std::size_t>(3 * H) * n, rng);
      const auto gh = randomFloats(static_cast<std::size_t>(3 * H) * n, rng);
      auto u2 = h0, u5 = h0;
      k2.gru(H, n, gi.data(), gh.data(), u2.data());
      k5.gru(H, n, gi.data(), gh.data(), u5.data());
      EXPECT_TRUE(same(u2, u5)) << "gru H " << H << " n " << n;
    }
  }
}

}  // namespace
}  // namespace covnav::prediction::detail
