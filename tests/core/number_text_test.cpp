#include "covnav/core/number_text.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "covnav/core/closest_name.h"

namespace covnav::core {
namespace {

std::string numberProblem(const std::string& text) {
  double v = 0.0;
  return parseFiniteNumber(text, &v);
}

std::string integerProblem(const std::string& text, std::int64_t lo, std::int64_t hi,
                           bool allow_point = false) {
  std::int64_t v = 0;
  return parseInteger(text, lo, hi, &v, allow_point);
}

TEST(NumberText, AcceptsDecimalNumbers) {
  for (const auto& [text, want] : std::vector<std::pair<std::string, double>>{{"0", 0.0},
                                                                              {"-1.5", -1.5},
                                                                              {"+2", 2.0},
                                                                              {"780.0", 780.0},
                                                                              {".5", 0.5},
                                                                              {"5.", 5.0},
                                                                              {"1e-3", 1e-3},
                                                                              {"-2.5E+2", -250.0},
                                                                              {"1e-400", 0.0}}) {
    double v = -99.0;
    EXPECT_EQ(parseFiniteNumber(text, &v), "") << text;
    EXPECT_DOUBLE_EQ(v, want) << text;
  }
}

TEST(NumberText, RejectsWhatStrtodWouldAccept) {
  // Each of these strtod/stod parses at least partly; the strict parser refuses them all.
  for (const std::string text : {"", " 1", "1 ", "0x10", "nan", "inf", "-inf", "1e", "1e+", ".",
                                 "-", "1,5", "1..2", "infinity", "1e400", "-1e400", "12abc", "١"}) {
    EXPECT_NE(numberProblem(text), "") << "'" << text << "'";
  }
  EXPECT_NE(numberProblem(std::string("1\0"
                                      "5",
                                      3)),
            "");  // NUL inside a field
  EXPECT_NE(numberProblem("1e400").find("out of the range"), std::string::npos);
  EXPECT_NE(numberProblem("").find("empty"), std::string::npos);
}

TEST(NumberText, IntegersAreDecimalAndRangeChecked) {
  std::int64_t v = 0;
  EXPECT_EQ(parseInteger("42", 0, 100, &v), "");
  EXPECT_EQ(v, 42);
  EXPECT_EQ(parseInteger("-3", -5, 5, &v), "");
  EXPECT_EQ(v, -3);
  EXPECT_EQ(parseInteger("780.000", 0, 1000, &v, true), "");
  EXPECT_EQ(v, 780);
  EXPECT_EQ(parseInteger("9223372036854775807", 0, std::numeric_limits<std::int64_t>::max(), &v),
            "");
  EXPECT_EQ(v, std::numeric_limits<std::int64_t>::max());
  // A negative count is refused, never wrapped; so are octal/hex/float spellings.
  EXPECT_NE(integerProblem("-1", 0, 100).find("out of range [0, 100]"), std::string::npos);
  EXPECT_NE(integerProblem("18446744073709551615", 0, 100).find("out of range"), std::string::npos);
  EXPECT_NE(integerProblem("99999999999999999999999", 0, 100).find("out of range"),
            std::string::npos);
  for (const std::string text : {"", "0x10", "1e3", "1.5", "780.0", " 1", "+", "1-"}) {
    EXPECT_NE(integerProblem(text, 0, 10000), "") << "'" << text << "'";
  }
  EXPECT_NE(integerProblem("1.5", 0, 10, true), "");
  EXPECT_NE(integerProblem(std::string("1\0", 2), 0, 10, true), "");
}

TEST(NumberText, ListsRejectEmptyItemsWherever) {
  std::vector<double> v;
  EXPECT_EQ(parseNumberList("1, 2.5,-3", &v), "");
  EXPECT_EQ(v, (std::vector<double>{1.0, 2.5, -3.0}));
  for (const std::string text : {"1,2,", ",1,2", "1,,2", "", ",", "1,nan", "1;2"}) {
    EXPECT_NE(parseNumberList(text, &v), "") << "'" << text << "'";
  }
  EXPECT_NE(parseNumberList("1,2,", &v).find("trailing"), std::string::npos);
}

TEST(NumberText, MessagesStayShort) {
  const std::string huge(1000000, '7');
  const std::string problem = numberProblem(huge + "x");
  EXPECT_LT(problem.size(), 120u);
  EXPECT_NE(problem.find("(1000001 characters)"), std::string::npos);
  EXPECT_EQ(quoteToken(std::string("a\0b", 3)), "'a\\x00b'");
  EXPECT_EQ(formatBound(4294967295.0), "4294967295");
  EXPECT_EQ(formatBound(1e308), "1e+308");
  EXPECT_EQ(formatBound(0.5), "0.5");
}

TEST(ClosestName, SuggestsTheNearestKnownName) {
  const std::vector<std::string> names = {"evaluate", "train", "predict", "predictors", "plan"};
  EXPECT_EQ(closestName("evalute", names), "evaluate");
  EXPECT_EQ(closestName("trian", names), "train");
  EXPECT_EQ(closestName("predictor", names), "predictors");
  EXPECT_EQ(closestName("zzzzzzzz", names), "");
}

}  // namespace
}  // namespace covnav::core
