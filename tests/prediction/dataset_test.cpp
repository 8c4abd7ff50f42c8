#include <gtest/gtest.h>

#include <string>

#include "covnav/core/error.h"
#include "covnav/prediction/dataset.h"

using covnav::prediction::parseTrajectoryText;

namespace {
std::string errorOf(const std::string& text) {
  try {
    parseTrajectoryText(text, "f.txt");
  } catch (const covnav::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Dataset, ParsesTabsSpacesAndFloatIds) {
  const auto rec = parseTrajectoryText(
      "780.0\t1.0\t8.46\t3.59\n790 1 9.57 3.79\n790.0  2.0  1.0  2.0\n\n# "
      "comment\n800\t2\t1.5\t2.5\n",
      "mem");
  ASSERT_EQ(rec.frames.size(), 3u);
  EXPECT_EQ(rec.frames.front(), 780);
  ASSERT_EQ(rec.scene.agents.size(), 2u);
  EXPECT_EQ(rec.scene.agents[0].id, 1);
  EXPECT_NEAR(rec.scene.agents[0].t_s[0], 31.2, 1e-9);  // 780 / 10 * 0.4
  EXPECT_NEAR(rec.scene.agents[0].p_world[1].x(), 9.57, 1e-12);
  EXPECT_EQ(rec.scene.agents[1].size(), 2u);
}

TEST(Dataset, GapsAreNotErrors) {
  const auto rec = parseTrajectoryText("10 1 0 0\n20 1 1 0\n1130 1 2 0\n1140 1 3 0\n", "gap");
  EXPECT_EQ(rec.frames.size(), 4u);
}

TEST(Dataset, ErrorsCarryFileLineAndReason) {
  EXPECT_NE(errorOf("10 1 0 0\n20 1 0\n").find("f.txt:2: expected 4 fields"), std::string::npos);
  EXPECT_NE(errorOf("10 1 0 0\n20 1 abc 0\n").find("f.txt:2: field 'x' is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf("10 1 0 nan\n").find("f.txt:1: field 'y' is not finite"), std::string::npos);
  EXPECT_NE(errorOf("10 1 inf 0\n").find("not finite"), std::string::npos);
  EXPECT_NE(errorOf("10 1 0 0\n20 1 0 0\n10 1 5 5\n").find("f.txt:3: duplicate row"),
            std::string::npos);
  EXPECT_NE(errorOf("10 1 0 0\n25 1 0 0\n").find("f.txt:2: frame id 25 is off the step grid"),
            std::string::npos);
  EXPECT_NE(errorOf("10 1.5 0 0\n20 1 0 0\n").find("not an integer id"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty file"), std::string::npos);
  EXPECT_NE(errorOf("# only a comment\n").find("empty file"), std::string::npos);
  EXPECT_NE(errorOf("10 1 0 0\n10 2 0 0\n").find("only 1 distinct frames"), std::string::npos);
}

// Inputs that strtod and a loose reader accepted, each refused with its line.
TEST(Dataset, StrictNumbersNoSilentRepairs) {
  // A NUL inside a field used to end the number early and be skipped.
  EXPECT_NE(errorOf(std::string("10 1 0 0\n20 1 1\0"
                                "5 0\n",
                                20))
                .find("f.txt:2: a control byte"),
            std::string::npos);
  EXPECT_NE(errorOf("10 1 0x10 0\n20 1 0 0\n").find("f.txt:1: field 'x' is not a number: '0x10'"),
            std::string::npos);
  EXPECT_NE(errorOf("10 1 1e400 0\n").find("out of the range of a double"), std::string::npos);
  // Coordinates whose squares lose precision, frame ids whose times do.
  EXPECT_NE(errorOf("10 1 1e300 0\n20 1 0 0\n").find("f.txt:1: field 'x' '1e300' is beyond"),
            std::string::npos);
  const std::string far = "100000000000000000 1 0 0\n100000000000000010 1 1 0\n";
  EXPECT_NE(errorOf(far).find("f.txt:1: field 'frame'"), std::string::npos);
  EXPECT_NE(errorOf(far).find("lose precision"), std::string::npos);
  // Just inside the time limit still reads.
  const auto near_limit = parseTrajectoryText("24999999990 1 0 0\n25000000000 1 1 0\n", "near");
  EXPECT_EQ(near_limit.frames.size(), 2u);
  EXPECT_NE(errorOf("10 99999999999 0 0\n").find("field 'ped_id' '99999999999' is out of range"),
            std::string::npos);
  const std::string huge_token = "10 1 " + std::string(100000, '7') + "x 0\n";
  EXPECT_LT(errorOf(huge_token).size(), 200u);
}

TEST(Dataset, MissingFileIsAClearError) {
  EXPECT_THROW(covnav::prediction::readTrajectoryFile("/nonexistent/x.txt"), covnav::Error);
}

TEST(Dataset, FormatIsConfigurable) {
  covnav::prediction::DatasetFormat fmt;
  fmt.frame_step = 6;
  fmt.dt_s = 0.4;
  const auto rec = parseTrajectoryText("6 1 0 0\n12 1 1 0\n", "six", fmt);
  EXPECT_NEAR(rec.scene.agents[0].t_s[1], 0.8, 1e-12);
  EXPECT_THROW(parseTrajectoryText("6 1 0 0\n10 1 1 0\n", "six", fmt), covnav::Error);
  fmt.frame_step = 0;
  EXPECT_THROW(parseTrajectoryText("6 1 0 0\n12 1 1 0\n", "six", fmt), covnav::Error);
}
