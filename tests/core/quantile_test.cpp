#include "covnav/core/quantile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "covnav/core/error.h"

namespace covnav::core {
namespace {

TEST(Quantile, LinearInterpolatesBetweenOrderStatisticsAsNumPyDoes) {
  const std::vector<double> v = {4.0, 1.0, 3.0, 2.0};  // unsorted on purpose
  EXPECT_DOUBLE_EQ(quantile(v, 0.0, QuantileRule::kLinear), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5, QuantileRule::kLinear), 2.5);    // numpy.quantile: 2.5
  EXPECT_DOUBLE_EQ(quantile(v, 0.25, QuantileRule::kLinear), 1.75);  // 1.75
  EXPECT_DOUBLE_EQ(quantile(v, 0.95, QuantileRule::kLinear), 3.85);  // 3.85
  EXPECT_DOUBLE_EQ(quantile(v, 1.0, QuantileRule::kLinear), 4.0);
}

TEST(Quantile, NearestRankIsAMeasuredValue) {
  std::vector<double> v;
  for (int i = 1; i <= 20; ++i) v.push_back(i);
  EXPECT_EQ(quantile(v, 0.95, QuantileRule::kNearestRank), 19.0);  // ceil(19) = 19th
  EXPECT_EQ(quantile(v, 0.951, QuantileRule::kNearestRank), 20.0);
  EXPECT_EQ(quantile(v, 0.5, QuantileRule::kNearestRank), 10.0);
  EXPECT_EQ(quantile(v, 0.0, QuantileRule::kNearestRank), 1.0);
  EXPECT_EQ(quantile({7.0}, 0.99, QuantileRule::kNearestRank), 7.0);
}

TEST(Quantile, InfiniteValuesTakeTheirPlace) {
  const double inf = std::numeric_limits<double>::infinity();
  // 2 of 20 runs never finished: the p95 is infinite, the median finite.
  std::vector<double> v(18, 1.0);
  v.push_back(inf);
  v.push_back(inf);
  EXPECT_TRUE(std::isinf(quantile(v, 0.95, QuantileRule::kNearestRank)));
  EXPECT_EQ(quantile(v, 0.5, QuantileRule::kNearestRank), 1.0);
  EXPECT_EQ(quantile({1.0, inf}, 0.0, QuantileRule::kLinear), 1.0);  // no inf * 0
  EXPECT_TRUE(std::isinf(quantile({1.0, inf}, 1.0, QuantileRule::kLinear)));
}

TEST(Quantile, AnEmptySetABadLevelOrANaNIsAnError) {
  EXPECT_THROW(quantile({}, 0.5, QuantileRule::kLinear), Error);
  EXPECT_THROW(quantile({}, 0.5, QuantileRule::kNearestRank), Error);
  EXPECT_THROW(quantile({1.0}, 1.5, QuantileRule::kLinear), Error);
  EXPECT_THROW(quantile({1.0}, std::nan(""), QuantileRule::kLinear), Error);
  EXPECT_THROW(quantile({1.0, std::nan("")}, 0.5, QuantileRule::kNearestRank), Error);
}

}  // namespace
}  // namespace covnav::core
