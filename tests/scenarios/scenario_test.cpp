// Tests of the scenario format v1 and occupancy grids (covnav::scenario_format, libtorch-free:
// also run by the sanitizer build).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "covnav/core/error.h"
#include "covnav/scenarios/scenario.h"

#ifndef COVNAV_TEST_SOURCE_ROOT
#define COVNAV_TEST_SOURCE_ROOT "."
#endif

namespace covnav::scenarios {
namespace {

namespace fs = std::filesystem;

const char* kValid = R"(covnav_scenario: 1
name: test
map:
  bounds: {min: [-5, -5], max: [5, 5]}
  obstacles:
    - circle: {center: [0, 0], radius: 1.0}
start: {position: [-4, 0]}
goal: {position: [4, 0], tolerance: 0.3}
delta: 0.05
crowd: {source: synthetic, pattern: plaza, pedestrians: 5, seed: 2, duration: 20}
)";

std::string replaceOnce(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

/// The message of the covnav::Error thrown by parsing `text`, or "" when it parses.
std::string errorOf(const std::string& text, const std::vector<std::string>& predictors = {}) {
  try {
    parseScenario(text, "s.yaml", ".", predictors);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, ParsesAValidFile) {
  const Scenario s = parseScenario(kValid, "s.yaml", ".");
  EXPECT_EQ(s.name, "test");
  ASSERT_EQ(s.episodes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.episodes[0].goal_m.x(), 4.0);
  EXPECT_DOUBLE_EQ(s.planner.delta, 0.05);
  EXPECT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.crowd.kind, CrowdSource::Kind::kSynthetic);
  EXPECT_EQ(s.crowd.pedestrians, 5);
}

TEST(Scenario, PlannerRiskWeightParsesAndRoundTrips) {
  const Scenario d = parseScenario(kValid, "s.yaml", ".");
  EXPECT_DOUBLE_EQ(d.planner.risk_weight, planner::PlannerOptions().risk_weight);
  // Written always, so that a file keeps its meaning when the default changes (it did: 100 -> 10).
  EXPECT_NE(scenarioToYaml(d).find("risk_weight: 10"), std::string::npos);
  const Scenario s =
      parseScenario(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nplanner: {risk_weight: 12.5}"),
                    "s.yaml", ".");
  EXPECT_DOUBLE_EQ(s.planner.risk_weight, 12.5);
  const Scenario again = parseScenario(scenarioToYaml(s), "again.yaml", ".");
  EXPECT_DOUBLE_EQ(again.planner.risk_weight, 12.5);
  EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nplanner: {risk_weight: -1}"))
                .find("risk weight"),
            std::string::npos);
}

TEST(Scenario, PlannerAppearanceWeightParsesAndRoundTrips) {
  const Scenario d = parseScenario(kValid, "s.yaml", ".");
  EXPECT_EQ(d.planner.appearance.weight_s, 0.0);
  EXPECT_EQ(scenarioToYaml(d).find("appearance_weight"), std::string::npos);  // off: not written
  const Scenario s = parseScenario(
      replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nplanner: {appearance_weight: 3}"), "s.yaml",
      ".");
  EXPECT_DOUBLE_EQ(s.planner.appearance.weight_s, 3.0);
  EXPECT_DOUBLE_EQ(parseScenario(scenarioToYaml(s), "again.yaml", ".").planner.appearance.weight_s,
                   3.0);
  EXPECT_NE(
      errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nplanner: {appearance_weight: -2}"))
          .find("appearance weight"),
      std::string::npos);
}

TEST(Scenario, RiskBudgetPerDriveParsesAndRoundTrips) {
  const Scenario d = parseScenario(kValid, "s.yaml", ".");
  EXPECT_EQ(d.risk_budget, 0.0);
  EXPECT_EQ(scenarioToYaml(d).find("risk_budget"), std::string::npos);  // off: not written
  const Scenario s = parseScenario(
      replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nrisk_budget: 0.02"), "s.yaml", ".");
  EXPECT_DOUBLE_EQ(s.risk_budget, 0.02);
  EXPECT_DOUBLE_EQ(parseScenario(scenarioToYaml(s), "again.yaml", ".").risk_budget, 0.02);
  for (const char* bad : {"0", "1", "-0.1", "x"})
    EXPECT_NE(
        errorOf(replaceOnce(kValid, "delta: 0.05", std::string("delta: 0.05\nrisk_budget: ") + bad))
            .find("risk_budget"),
        std::string::npos)
        << bad;
}

TEST(Scenario, ControllerParsesAndRoundTrips) {
  const Scenario d = parseScenario(kValid, "s.yaml", ".");
  EXPECT_EQ(d.controller.name, "planner");
  EXPECT_EQ(scenarioToYaml(d).find("controller"), std::string::npos);  // the planner: not written
  const Scenario s =
      parseScenario(replaceOnce(kValid, "delta: 0.05",
                                "delta: 0.05\ncontroller: {name: orca, time_horizon_s: 3}"),
                    "s.yaml", ".");
  EXPECT_EQ(s.controller.name, "orca");
  EXPECT_DOUBLE_EQ(s.controller.params.at("time_horizon_s"), 3.0);
  const Scenario again = parseScenario(scenarioToYaml(s), "again.yaml", ".");
  EXPECT_EQ(again.controller.name, "orca");
  EXPECT_DOUBLE_EQ(again.controller.params.at("time_horizon_s"), 3.0);
  EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\ncontroller: {name: pid}"))
                .find("unknown controller 'pid'"),
            std::string::npos);
  EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05",
                                "delta: 0.05\ncontroller: {name: orca, horizon: 3}"))
                .find("unknown parameter 'horizon'"),
            std::string::npos);
}

TEST(Scenario, PlannerProximityCostParsesAndRoundTrips) {
  const Scenario d = parseScenario(kValid, "s.yaml", ".");
  EXPECT_EQ(d.planner.proximity.weight_s, 0.0);
  EXPECT_EQ(scenarioToYaml(d).find("proximity_weight"), std::string::npos);  // off: not written
  const Scenario s = parseScenario(
      replaceOnce(kValid, "delta: 0.05",
                  "delta: 0.05\nplanner: {proximity_weight: 10, proximity_range: 0.4}"),
      "s.yaml", ".");
  EXPECT_DOUBLE_EQ(s.planner.proximity.weight_s, 10.0);
  EXPECT_DOUBLE_EQ(s.planner.proximity.range_m, 0.4);
  const Scenario again = parseScenario(scenarioToYaml(s), "again.yaml", ".");
  EXPECT_DOUBLE_EQ(again.planner.proximity.weight_s, 10.0);
  EXPECT_DOUBLE_EQ(again.planner.proximity.range_m, 0.4);
  EXPECT_NE(
      errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nplanner: {proximity_weight: -1}"))
          .find("proximity weight"),
      std::string::npos);
}

TEST(Scenario, ErrorsNameFileLineAndKey) {
  // Unknown key at the top level, on line 2.
  EXPECT_NE(errorOf(replaceOnce(kValid, "name: test", "nmae: test")).find("s.yaml:2: 'nmae'"),
            std::string::npos);
  // Missing delta.
  EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05\n", "")).find("'delta': missing required key"),
            std::string::npos);
  // delta outside (0, 1), on line 9.
  EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 1.5")).find("s.yaml:9: 'delta'"),
            std::string::npos);
  // Start inside the obstacle.
  EXPECT_NE(errorOf(replaceOnce(kValid, "position: [-4, 0]", "position: [0.2, 0]"))
                .find("inside a static obstacle"),
            std::string::npos);
  // Goal outside the map.
  EXPECT_NE(errorOf(replaceOnce(kValid, "position: [4, 0]", "position: [9, 0]"))
                .find("'goal.position': the goal lies outside the map bounds"),
            std::string::npos);
  // Unknown predictor.
  const std::string with_pred =
      replaceOnce(kValid, "delta: 0.05", "delta: 0.05\npredictor: {name: cvv}");
  EXPECT_NE(errorOf(with_pred, {"cv", "linear"}).find("unknown predictor 'cvv'"),
            std::string::npos);
  // Unsupported version, non-finite number, unknown obstacle key, not YAML at all.
  EXPECT_NE(
      errorOf(replaceOnce(kValid, "covnav_scenario: 1", "covnav_scenario: 2")).find("version"),
      std::string::npos);
  EXPECT_NE(errorOf(replaceOnce(kValid, "radius: 1.0", "radius: .nan")).find("finite number"),
            std::string::npos);
  EXPECT_NE(errorOf(replaceOnce(kValid, "radius: 1.0", "radius: 1.0, colour: red"))
                .find("circle.colour': unknown key (known here: center, radius)"),
            std::string::npos);
  EXPECT_NE(errorOf("a: [1, 2").find("s.yaml:"), std::string::npos);
  // Unknown crowd source and a data path that escapes the data folder.
  EXPECT_NE(
      errorOf(replaceOnce(kValid, "source: synthetic", "source: webcam")).find("crowd.source"),
      std::string::npos);
  const std::string escape = replaceOnce(
      kValid, "{source: synthetic, pattern: plaza, pedestrians: 5, seed: 2, duration: 20}",
      "{source: eth_ucy, file: ../../etc/passwd}");
  EXPECT_NE(errorOf(escape).find("inside the data folder"), std::string::npos);
  // A risk model mistake inside the planner block.
  EXPECT_NE(
      errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nplanner: {risk_model: margin:x}"))
          .find("planner.risk_model"),
      std::string::npos);
  EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05",
                                "delta: 0.05\nplanner: {risk_temporal: sometimes}"))
                .find("planner.risk_temporal"),
            std::string::npos);
}

TEST(Scenario, EpisodesListAndRecordedStep) {
  const std::string text = replaceOnce(
      replaceOnce(kValid, "start: {position: [-4, 0]}\ngoal: {position: [4, 0], tolerance: 0.3}\n",
                  "episodes:\n  - {start: [-4, 2], goal: [4, 2], time: 3}\n  - {start: [-4, -2], "
                  "goal: [4, -2]}\n"),
      "{source: synthetic, pattern: plaza, pedestrians: 5, seed: 2, duration: 20}",
      "{source: eth_ucy, file: eth/test/biwi_eth.txt}");
  const Scenario s = parseScenario(text, "s.yaml", ".");
  ASSERT_EQ(s.episodes.size(), 2u);
  EXPECT_DOUBLE_EQ(s.episodes[0].start_time_s, 3.0);
  EXPECT_NEAR(s.crowd.step_s, 0.4 * 10.0 / 6.0, 1e-12);  // biwi_eth's real step
  EXPECT_DOUBLE_EQ(recordedStepSeconds("zara1/test/crowds_zara01.txt"), 0.4);
  EXPECT_EQ(defaultModelSet(s), "eth");
}

TEST(Scenario, LoadsOccupancyGrid) {
  const fs::path dir = fs::temp_directory_path() / "covnav_grid_test";
  fs::create_directories(dir);
  {
    // 4 x 3 cells of 0.5 m, origin (-1, -1): the top row's two middle cells are occupied.
    std::ofstream pgm(dir / "map.pgm", std::ios::binary);
    pgm << "P5\n# test\n4 3\n255\n";
    const unsigned char rows[12] = {254, 0, 0, 254, 254, 254, 254, 254, 254, 254, 254, 254};
    pgm.write(reinterpret_cast<const char*>(rows), 12);
    std::ofstream yaml(dir / "map.yaml");
    yaml << "image: map.pgm\nresolution: 0.5\norigin: [-1.0, -1.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
  }
  const auto obs = loadOccupancyGrid((dir / "map.yaml").string());
  ASSERT_EQ(obs.size(), 1u);  // one merged run
  const auto& box = std::get<core::BoxObstacle>(obs[0]);
  EXPECT_NEAR(box.center_m.x(), -1.0 + 1.0, 1e-12);        // cells 1..2 -> x in [-0.5, 0.5]
  EXPECT_NEAR(box.center_m.y(), -1.0 + 2.5 * 0.5, 1e-12);  // top row of 3
  EXPECT_NEAR(box.half_extents_m.x(), 0.5, 1e-12);
  // In a scenario: a start inside the occupied cells is rejected.
  std::ofstream(dir / "s.yaml") << replaceOnce(
      replaceOnce(kValid, "  obstacles:\n    - circle: {center: [0, 0], radius: 1.0}\n",
                  "  occupancy_grid: map.yaml\n"),
      "position: [-4, 0]", "position: [0, 0.3]");
  try {
    loadScenario((dir / "s.yaml").string());
    FAIL() << "accepted a start inside the grid's obstacle";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("inside a static obstacle"), std::string::npos);
  }
  // A truncated image names the image file.
  std::ofstream(dir / "map.pgm", std::ios::binary) << "P5\n4 3\n255\n\x01";
  EXPECT_THROW(loadOccupancyGrid((dir / "map.yaml").string()), Error);
  fs::remove_all(dir);
}

TEST(Scenario, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& entry :
       fs::directory_iterator(fs::path(COVNAV_TEST_SOURCE_ROOT) / "scenarios" / "data")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(entry.path().string());
    EXPECT_FALSE(s.episodes.empty()) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 7);  // five ETH/UCY test scenes and two synthetic ones
}

}  // namespace
}  // namespace covnav::scenarios
