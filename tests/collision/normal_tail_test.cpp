#include "covnav/collision/normal_tail.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace covnav::collision;

TEST(NormalTail, MatchesLongDoubleErfcInBothTails) {
  double worst = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double x = -8.0 + 45.0 * i / 200000.0;
    const long double ref = 0.5L * std::erfc(static_cast<long double>(x) / std::sqrt(2.0L));
    if (ref < 1e-300L) continue;
    worst = std::max(worst, static_cast<double>(std::fabs((normalUpperTail(x) - ref) / ref)));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(NormalTail, MillsRatioKnownValuesAndLimits) {
  EXPECT_NEAR(millsRatio(0.0), std::sqrt(M_PI / 2.0), 1e-15);
  EXPECT_NEAR(millsRatio(-3.0), std::sqrt(M_PI / 2.0), 1e-15);  // clamped
  // M(x) ~ 1/x for large x, and the table meets the series at x = 20.
  EXPECT_NEAR(millsRatio(1e6) * 1e6, 1.0, 1e-11);
  EXPECT_NEAR(millsRatio(20.0 - 1e-12), millsRatio(20.0), 1e-14);
  EXPECT_TRUE(std::isnan(normalUpperTail(NAN)));
  EXPECT_EQ(normalUpperTail(40.0), 0.0);
  EXPECT_EQ(normalUpperTail(-40.0), 1.0);
  EXPECT_NEAR(normalCdf(1.0), 0.84134474606854293, 1e-15);
}
