#include "covnav/collision/batch_risk.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "covnav/collision/disc_cases.h"
#include "covnav/collision/disc_probability.h"
#include "covnav/core/error.h"

namespace covnav::collision {
namespace {

/// The instruction sets this CPU runs (SSE2 always, AVX2 + FMA and AVX-512 where present).
std::vector<core::Isa> isas() { return core::supportedIsas(); }

struct Packed {
  GaussianBatch g;
  DiscBatch d;
};

Packed pack(const std::vector<DiscCase>& cases) {
  Packed p;
  for (const auto& c : cases) {
    p.g.add(c.g);
    p.d.add(c.p, c.radius);
  }
  return p;
}

std::vector<double> exactBatch(const Packed& p, core::Isa isa, BatchInfo* info = nullptr,
                               BatchRiskOptions options = {}) {
  options.isa = isa;
  std::vector<double> out(p.g.size());
  discProbabilityBatch(p.g, p.d, out.data(), options, info);
  return out;
}

/// The exact batch of `cases` on every instruction set: check(isa, answers, info).
template <class Check>
void onEveryIsa(const std::vector<DiscCase>& cases, const Check& check) {
  const Packed p = pack(cases);
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    BatchInfo info;
    const auto out = exactBatch(p, isa, &info);
    check(isa, out, info);
  }
}

TEST(BatchRisk, MatchesTheReferenceOnPedestrianCasesOnEveryPath) {
  const auto cases = typicalDiscCases(1500, 515);
  onEveryIsa(cases, [&](core::Isa isa, const std::vector<double>& out, const BatchInfo& info) {
    EXPECT_EQ(info.isa, isa);
    EXPECT_GT(info.vector, 1400u);  // the vectorised rule answers nearly all of these
    EXPECT_EQ(info.trivial + info.vector + info.scalar + info.screened, cases.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const double ref = discProbabilityReference(cases[i].g, cases[i].p, cases[i].radius);
      worst = std::max(worst, std::abs(out[i] - ref));
      if (ref > 1e-4) {
        EXPECT_LT(std::abs(out[i] - ref) / ref, 1e-7) << "case " << i;
      }
    }
    EXPECT_LT(worst, 1e-9);
  });
}

TEST(BatchRisk, MatchesTheReferenceOnExtremeCasesWithFallbacks) {
  const auto cases = extremeDiscCases(1200, 929);
  onEveryIsa(cases, [&](core::Isa, const std::vector<double>& out, const BatchInfo& info) {
    EXPECT_GT(info.vector, 200u);
    EXPECT_GT(info.scalar + info.trivial, 50u);  // flat limits and huge ratios go elsewhere
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const double ref = discProbabilityReference(cases[i].g, cases[i].p, cases[i].radius);
      ASSERT_TRUE(std::isfinite(out[i]));
      EXPECT_GE(out[i], 0.0);
      EXPECT_LE(out[i], 1.0);
      EXPECT_LT(std::abs(out[i] - ref), 1e-8)
          << "case " << i << " path " << static_cast<int>(info.paths[i]);
    }
  });
}

TEST(BatchRisk, BitIdenticalBetweenCallsAndPositionsInTheBatch) {
  const auto cases = typicalDiscCases(400, 77);
  const Packed p = pack(cases);
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    const auto a = exactBatch(p, isa), b = exactBatch(p, isa);
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
    // Reversed order and one element at a time give the same bits.
    std::vector<DiscCase> reversed(cases.rbegin(), cases.rend());
    const auto r = exactBatch(pack(reversed), isa);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      EXPECT_EQ(a[i], r[cases.size() - 1 - i]) << "case " << i;
      const auto one = exactBatch(pack({cases[i]}), isa);
      EXPECT_EQ(a[i], one[0]) << "case " << i;
    }
  }
}

TEST(BatchRisk, OneDiscForAllEqualsTheSameDiscPerElement) {
  const auto cases = typicalDiscCases(200, 3);
  GaussianBatch g;
  DiscBatch d;
  const Eigen::Vector2d p(4.0, 6.0);
  for (const auto& c : cases) {
    g.add(c.g);
    d.add(p, 0.7);
  }
  for (core::Isa isa : isas()) {
    BatchRiskOptions o;
    o.isa = isa;
    std::vector<double> one(g.size()), many(g.size()), hp1(g.size()), hp2(g.size()), an1(g.size()),
        an2(g.size());
    discProbabilityBatch(g, p, 0.7, one.data(), o);
    discProbabilityBatch(g, d, many.data(), o);
    halfPlaneBoundBatch(g, p, 0.7, hp1.data(), isa);
    halfPlaneBoundBatch(g, d, hp2.data(), isa);
    annulusBoundBatch(g, p, 0.7, an1.data(), isa);
    annulusBoundBatch(g, d, an2.data(), isa);
    EXPECT_EQ(one, many);
    EXPECT_EQ(hp1, hp2);
    EXPECT_EQ(an1, an2);
  }
}

TEST(BatchRisk, BoundsMatchTheScalarBoundsForEverySizeOfTail) {
  auto cases = typicalDiscCases(300, 11);
  const auto extreme = extremeDiscCases(300, 12);
  cases.insert(cases.end(), extreme.begin(), extreme.end());
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    for (std::size_t n : {std::size_t{1}, std::size_t{3}, std::size_t{5}, cases.size()}) {
      const std::vector<DiscCase> part(cases.begin(), cases.begin() + n);
      const Packed p = pack(part);
      std::vector<double> hp(n, -1.0), an(n, -1.0);
      halfPlaneBoundBatch(p.g, p.d, hp.data(), isa);
      annulusBoundBatch(p.g, p.d, an.data(), isa);
      for (std::size_t i = 0; i < n; ++i) {
        const auto& c = part[i];
        const double h = halfPlaneBound(c.g, c.p, c.radius), a = annulusBound(c.g, c.p, c.radius);
        // Pedestrian-like cases to 1e-12 relative; the extreme ones (anisotropy to 1e4:1) to 1e-9:
        // the determinant's rounding differs between the two implementations there.
        const double rel = i < 300 ? 1e-12 : 1e-9;
        EXPECT_NEAR(hp[i], h, rel * h + 1e-300) << "case " << i;
        EXPECT_NEAR(an[i], a, rel * a + 1e-300) << "case " << i;
      }
    }
  }
}

TEST(BatchRisk, ScreeningAnswersWithABoundOnlyBelowTheThreshold) {
  const auto cases = typicalDiscCases(1000, 21);
  const Packed p = pack(cases);
  using Screening = BatchRiskOptions::Screening;
  for (core::Isa isa : isas()) {
    SCOPED_TRACE(core::isaName(isa));
    const auto exact = exactBatch(p, isa);
    for (Screening s : {Screening::kHalfPlane, Screening::kAnnulus, Screening::kBoth}) {
      BatchRiskOptions o;
      o.screening = s;
      o.screen_below = 1e-2;
      BatchInfo info;
      const auto out = exactBatch(p, isa, &info, o);
      EXPECT_GT(info.screened, 20u);
      EXPECT_GT(info.vector, 500u);
      for (std::size_t i = 0; i < cases.size(); ++i) {
        if (info.paths[i] == BatchPath::kScreened) {
          EXPECT_LT(out[i], 1e-2) << "case " << i;
          EXPECT_GE(out[i], exact[i] - 1e-12) << "case " << i;  // an upper bound
        } else {
          EXPECT_EQ(out[i], exact[i]) << "case " << i;
        }
      }
    }
  }
}

TEST(BatchRisk, TrivialCasesAndEmptyBatches) {
  GaussianBatch g;
  g.add(core::Gaussian2(Eigen::Vector2d(0.0, 0.0), Eigen::Matrix2d::Identity() * 0.01));
  g.add(core::Gaussian2(Eigen::Vector2d(100.0, 0.0), Eigen::Matrix2d::Identity() * 0.01));
  double out[2];
  BatchInfo info;
  discProbabilityBatch(g, Eigen::Vector2d(0.0, 0.0), 0.0, out, {}, &info);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(info.trivial, 2u);
  discProbabilityBatch(g, Eigen::Vector2d(0.0, 0.0), 5.0, out, {}, &info);
  EXPECT_NEAR(out[0], 1.0, 1e-12);
  EXPECT_EQ(out[1], 0.0);
  EXPECT_EQ(info.paths[1], BatchPath::kTrivial);
  const GaussianBatch none;
  discProbabilityBatch(none, Eigen::Vector2d(0.0, 0.0), 1.0, nullptr, {}, &info);
  EXPECT_TRUE(info.paths.empty());
}

TEST(BatchRisk, BadInputThrowsNamingWhatIsWrong) {
  GaussianBatch g;
  g.add(core::Gaussian2(Eigen::Vector2d(0.0, 0.0), Eigen::Matrix2d::Identity()));
  double out[1];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(discProbabilityBatch(g, Eigen::Vector2d(nan, 0.0), 1.0, out), Error);
  EXPECT_THROW(discProbabilityBatch(g, Eigen::Vector2d(0.0, 0.0), -1.0, out), Error);
  EXPECT_THROW(halfPlaneBoundBatch(g, Eigen::Vector2d(0.0, 0.0), nan, out), Error);
  DiscBatch two;
  two.add(Eigen::Vector2d(0.0, 0.0), 1.0);
  two.add(Eigen::Vector2d(1.0, 0.0), 1.0);
  EXPECT_THROW(discProbabilityBatch(g, two, out), Error);
  EXPECT_THROW(annulusBoundBatch(g, two, out), Error);
  BatchRiskOptions o;
  o.screening = BatchRiskOptions::Screening::kBoth;
  o.screen_below = 2.0;
  EXPECT_FALSE(o.validate().empty());
  EXPECT_THROW(discProbabilityBatch(g, Eigen::Vector2d(0.0, 0.0), 1.0, out, o), Error);
  try {
    g.add(0.0, 0.0, 1.0, 2.0, 1.0);  // not positive definite
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("element 1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(g.add(nan, 0.0, 1.0, 0.0, 1.0), Error);
  EXPECT_EQ(g.size(), 1u);
  EXPECT_THROW(two.add(Eigen::Vector2d(0.0, 0.0), -0.5), Error);
  EXPECT_EQ(two.size(), 2u);
}

TEST(Isa, FollowsTheEnvironmentVariable) {
  const char* env = std::getenv("COVNAV_ISA");
  const std::string value = env ? env : "";
  if (value == "sse2") {
    EXPECT_EQ(core::activeIsa(), core::Isa::kSse2);
  } else if (value == "avx2") {
    EXPECT_EQ(core::activeIsa(), core::Isa::kAvx2);
  } else if (value == "avx512") {
    EXPECT_EQ(core::activeIsa(), core::Isa::kAvx512);
  } else {  // the widest the CPU has
    const core::Isa widest = core::isaSupported(core::Isa::kAvx512) ? core::Isa::kAvx512
                             : core::isaSupported(core::Isa::kAvx2) ? core::Isa::kAvx2
                                                                    : core::Isa::kSse2;
    EXPECT_EQ(core::activeIsa(), widest);
  }
  // kAuto in the options runs the active set.
  GaussianBatch g;
  g.add(core::Gaussian2(Eigen::Vector2d(0.0, 0.0), Eigen::Matrix2d::Identity()));
  double out[1];
  BatchInfo info;
  discProbabilityBatch(g, Eigen::Vector2d(0.5, 0.0), 1.0, out, {}, &info);
  EXPECT_EQ(info.isa, core::activeIsa());
  EXPECT_STREQ(core::isaName(core::Isa::kSse2), "sse2");
  EXPECT_STREQ(core::isaName(core::Isa::kAvx512), "avx512");
  EXPECT_TRUE(core::isaSupported(core::Isa::kSse2));
}

}  // namespace
}  // namespace covnav::collision
