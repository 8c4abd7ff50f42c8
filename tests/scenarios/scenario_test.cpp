// Tests of the scenario format v1 and occupancy grids (covnav::scenario_format, libtorch-free:
// also run by the sanitizer build).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "common/standing_predictor.h"
#include "covnav/core/error.h"
#include "covnav/navigation/navigation_loop.h"
#include "covnav/planner/planning_world.h"
#include "covnav/planner/risk_aware_planner.h"
#include "covnav/prediction/predictor.h"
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

TEST(Scenario, SyntheticCrowdEntryParsesAndRoundTrips) {
  // entry: edge (the default, not written, so the sets made before it keep their bytes) or
  // outside (written).
  const Scenario d = parseScenario(kValid, "s.yaml", ".");
  EXPECT_EQ(d.crowd.entry, "edge");
  EXPECT_EQ(scenarioToYaml(d).find("entry"), std::string::npos);
  const std::string crowd = "pedestrians: 5, seed: 2, duration: 20";
  const Scenario s =
      parseScenario(replaceOnce(kValid, crowd, crowd + ", entry: outside"), "s.yaml", ".");
  EXPECT_EQ(s.crowd.entry, "outside");
  EXPECT_NE(scenarioToYaml(s).find("duration: 20, entry: outside}"), std::string::npos);
  EXPECT_EQ(parseScenario(scenarioToYaml(s), "again.yaml", ".").crowd.entry, "outside");
  EXPECT_NE(errorOf(replaceOnce(kValid, crowd, crowd + ", entry: door"))
                .find("'crowd.entry': unknown entry (known: edge, outside)"),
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
  // The allocation's pace: the default (all that is left) is not written; another one is.
  EXPECT_DOUBLE_EQ(d.budget_pace, 100.0);
  EXPECT_EQ(scenarioToYaml(d).find("budget_pace"), std::string::npos);
  const Scenario p = parseScenario(
      replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nrisk_budget: 0.02\nbudget_pace: 1"),
      "s.yaml", ".");
  EXPECT_DOUBLE_EQ(p.budget_pace, 1.0);
  EXPECT_DOUBLE_EQ(parseScenario(scenarioToYaml(p), "again.yaml", ".").budget_pace, 1.0);
  for (const char* bad : {"0", "101", "x"})
    EXPECT_NE(
        errorOf(replaceOnce(kValid, "delta: 0.05", std::string("delta: 0.05\nbudget_pace: ") + bad))
            .find("budget_pace"),
        std::string::npos)
        << bad;
  // The budget's plan delta: the default is not written; another one is, and reads back.
  EXPECT_DOUBLE_EQ(d.budget_plan_delta, navigation::RiskBudget::kDefaultPlanDelta);
  EXPECT_EQ(scenarioToYaml(d).find("budget_plan_delta"), std::string::npos);
  const double other = navigation::RiskBudget::kDefaultPlanDelta == 0.25 ? 0.5 : 0.25;
  const Scenario f = parseScenario(
      replaceOnce(kValid, "delta: 0.05",
                  "delta: 0.05\nrisk_budget: 0.02\nbudget_plan_delta: " + std::to_string(other)),
      "s.yaml", ".");
  EXPECT_DOUBLE_EQ(f.budget_plan_delta, other);
  EXPECT_DOUBLE_EQ(parseScenario(scenarioToYaml(f), "again.yaml", ".").budget_plan_delta, other);
  for (const char* bad : {"-0.1", "1", "x"})
    EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05",
                                  std::string("delta: 0.05\nbudget_plan_delta: ") + bad))
                  .find("budget_plan_delta"),
              std::string::npos)
        << bad;
}

TEST(Scenario, TrackerParsesAndRoundTrips) {
  const Scenario d = parseScenario(kValid, "s.yaml", ".");
  EXPECT_FALSE(d.tracker.active());
  EXPECT_EQ(scenarioToYaml(d).find("tracker"), std::string::npos);  // off: not written
  const Scenario s = parseScenario(
      replaceOnce(kValid, "delta: 0.05",
                  "delta: 0.05\ntracker: {noise: 0.1, dropout: 0.3, latency_ms: 300, range: 6, "
                  "ghosts: 0.5}"),
      "s.yaml", ".");
  EXPECT_DOUBLE_EQ(s.tracker.noise_m, 0.1);
  EXPECT_DOUBLE_EQ(s.tracker.dropout, 0.3);
  EXPECT_DOUBLE_EQ(s.tracker.latency_ms, 300.0);
  EXPECT_DOUBLE_EQ(s.tracker.range_m, 6.0);
  EXPECT_DOUBLE_EQ(s.tracker.ghosts_per_s, 0.5);
  const Scenario again = parseScenario(scenarioToYaml(s), "again.yaml", ".");
  EXPECT_EQ(again.tracker.describe(), s.tracker.describe());
  EXPECT_EQ(s.tracker.describe(),
            "noise 0.1 m, dropout 0.3, latency 300 ms, range 6 m, ghosts 0.5/s");
  // Each key's own rule, with file, line and key.
  for (const auto& [bad, key] : std::vector<std::pair<std::string, std::string>>{
           {"{noise: -1}", "'tracker.noise'"},
           {"{dropout: 1}", "'tracker.dropout'"},
           {"{latency_ms: 1e9}", "'tracker.latency_ms'"},
           {"{range: -6}", "'tracker.range'"},
           {"{ghosts: .inf}", "'tracker.ghosts'"},
           {"{blur: 1}", "'tracker.blur'"},
           {"3", "'tracker'"}}) {
    const std::string e =
        errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\ntracker: " + bad));
    EXPECT_NE(e.find("s.yaml:"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find(key), std::string::npos) << bad << ": " << e;
  }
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

// Issue 31, class 1: every cost that grows with the input is bounded before the work, and the
// error names file, line and key.
TEST(ScenarioLimits, HugeObstaclesFarFromTheMapAreRefused) {
  // Finite extents of 1e154 crashed FCL's tree build; an obstacle this far out cannot be met.
  const std::string far =
      errorOf(replaceOnce(kValid, "circle: {center: [0, 0], radius: 1.0}",
                          "box: {center: [1e154, 0], half_extents: [1e154, 1]}"));
  EXPECT_NE(far.find("s.yaml:6: 'map.obstacles.[0].box': the obstacle spans"), std::string::npos)
      << far;
  EXPECT_NE(far.find("clip it to the map"), std::string::npos) << far;
  for (const char* o : {"circle: {center: [0, 0], radius: 1e9}",
                        "segment: {a: [-1e7, 0], b: [1e7, 0], thickness: 0.1}",
                        "polygon: {vertices: [[0, 0], [1e6, 0], [0, 1]]}"})
    EXPECT_NE(errorOf(replaceOnce(kValid, "circle: {center: [0, 0], radius: 1.0}", o))
                  .find("beyond the map bounds"),
              std::string::npos)
        << o;
  // An obstacle reaching a little past the map (a wall along its edge) still loads.
  EXPECT_EQ(errorOf(replaceOnce(kValid, "circle: {center: [0, 0], radius: 1.0}",
                                "segment: {a: [-12, 4.8], b: [12, 4.8], thickness: 0.2}")),
            "");
}

TEST(ScenarioLimits, PolygonVerticesAreBounded) {
  auto polygon = [](int n) {
    std::string v;
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * i / n;
      v += (i ? ", [" : "[") + std::to_string(1.0 * std::cos(a)) + ", " +
           std::to_string(1.0 * std::sin(a)) + "]";
    }
    return "polygon: {vertices: [" + v + "]}";
  };
  EXPECT_EQ(errorOf(replaceOnce(kValid, "circle: {center: [0, 0], radius: 1.0}", polygon(1000))),
            "");
  const std::string e =
      errorOf(replaceOnce(kValid, "circle: {center: [0, 0], radius: 1.0}", polygon(1001)));
  EXPECT_NE(
      e.find("'map.obstacles.[0].polygon.vertices': a polygon of 1001 vertices (at most 1000)"),
      std::string::npos)
      << e;
  // The distance field's cost grows with the map's nodes times the vertices squared: the same
  // 1,000-vertex outline on a 200 m map is refused before the field is built.
  const std::string big = errorOf(replaceOnce(
      replaceOnce(kValid, "circle: {center: [0, 0], radius: 1.0}", polygon(1000)),
      "bounds: {min: [-5, -5], max: [5, 5]}", "bounds: {min: [-5, -5], max: [195, 195]}"));
  EXPECT_NE(big.find("'map.obstacles.[0].polygon': the polygons' outlines cost too much on this "
                     "map"),
            std::string::npos)
      << big;
}

TEST(ScenarioLimits, MapGridAndCrowdCostsAreBounded) {
  // A 1 km x 1 km map failed deep inside the distance field without naming the file.
  const std::string big = errorOf(replaceOnce(kValid, "bounds: {min: [-5, -5], max: [5, 5]}",
                                              "bounds: {min: [0, 0], max: [1000, 1000]}"));
  EXPECT_NE(big.find("s.yaml:4: 'map.bounds': the map's distance field"), std::string::npos) << big;
  EXPECT_NE(big.find("grid nodes"), std::string::npos) << big;
  EXPECT_NE(errorOf(replaceOnce(kValid, "bounds: {min: [-5, -5], max: [5, 5]}",
                                "bounds: {min: [1e7, -5], max: [1.00001e7, 5]}"))
                .find("more than 1e6 m from the origin"),
            std::string::npos);
  // A synthetic crowd is simulated whole before the first episode.
  EXPECT_NE(errorOf(replaceOnce(kValid, "pedestrians: 5", "pedestrians: 1000"))
                .find("'crowd.pedestrians': expected an integer: '1000' is out of range [0, 200]"),
            std::string::npos);
  const std::string long_crowd = errorOf(replaceOnce(
      replaceOnce(kValid, "pedestrians: 5", "pedestrians: 200"), "duration: 20", "duration: 3600"));
  EXPECT_NE(long_crowd.find("'crowd.duration': 200 pedestrians for 3600 s are more than"),
            std::string::npos)
      << long_crowd;
}

// Class 2: YAML is read strictly.
TEST(ScenarioYaml, DuplicatedKeysAreErrors) {
  const std::string top = errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\ndelta: 0.5"));
  EXPECT_NE(top.find("s.yaml:10: 'delta': duplicated key (first given on line 9)"),
            std::string::npos)
      << top;
  const std::string nested =
      errorOf(replaceOnce(kValid, "radius: 1.0}", "radius: 1.0, radius: 2.0}"));
  EXPECT_NE(nested.find("'map.obstacles.[0].circle.radius': duplicated key"), std::string::npos)
      << nested;
  const std::string flow = errorOf(replaceOnce(kValid, "seed: 2,", "seed: 2, seed: 3,"));
  EXPECT_NE(flow.find("'crowd.seed': duplicated key"), std::string::npos) << flow;
  EXPECT_EQ(errorOf(replaceOnce(kValid, "tolerance: 0.3}", "tolerance: 0.3, position: [4, 0]}")),
            "s.yaml:8: 'goal.position': duplicated key (first given on line 8); give each key "
            "once");
  // An alias is checked once, and the same key in two mappings is no duplicate.
  const Scenario aliased = parseScenario(
      replaceOnce(kValid, "    - circle: {center: [0, 0], radius: 1.0}\n",
                  "    - &pillar {circle: {center: [0, 0], radius: 1.0}}\n    - *pillar\n"),
      "s.yaml", ".");
  EXPECT_EQ(aliased.obstacles.size(), 2u);
}

/// Writes a 4 x 3 grid (the cells of `pixels`, row by row from the top) and its YAML with
/// `extra` lines; returns the YAML's path.
fs::path writeGrid(const fs::path& dir, const unsigned char (&pixels)[12],
                   const std::string& extra) {
  fs::create_directories(dir);
  std::ofstream pgm(dir / "map.pgm", std::ios::binary);
  pgm << "P5\n4 3\n255\n";
  pgm.write(reinterpret_cast<const char*>(pixels), 12);
  std::ofstream yaml(dir / "map.yaml");
  yaml << "image: map.pgm\nresolution: 0.5\norigin: [-1.0, -1.0, 0.0]\nnegate: 0\n"
          "occupied_thresh: 0.65\n"
       << extra;
  return dir / "map.yaml";
}

TEST(ScenarioYaml, OccupancyGridModeAndFreeThreshHaveMapServersMeaning) {
  const fs::path dir = fs::temp_directory_path() / "covnav_grid_mode_test";
  // Occupied (0), unknown (205: occupancy 0.196) and free (254) cells in the top row.
  const unsigned char px[12] = {0, 205, 254, 254, 254, 254, 254, 254, 254, 254, 254, 254};
  auto cells = [&](const std::string& extra) {
    std::size_t n = 0;
    for (const auto& o : loadOccupancyGrid(writeGrid(dir, px, extra).string()))
      n += static_cast<std::size_t>(
          std::lround(2.0 * std::get<core::BoxObstacle>(o).half_extents_m.x() / 0.5));
    return n;
  };
  auto error = [&](const std::string& extra) -> std::string {
    try {
      loadOccupancyGrid(writeGrid(dir, px, extra).string());
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(cells(""), 1u);                     // no free_thresh: not occupied is free
  EXPECT_EQ(cells("free_thresh: 0.25\n"), 1u);  // 0.196 < free_thresh: free
  EXPECT_EQ(cells("free_thresh: 0.196\nmode: trinary\n"), 2u);  // unknown: not free
  EXPECT_EQ(cells("free_thresh: 0.1\n"), 2u);
  EXPECT_NE(error("mode: scale\n").find("map.yaml:6: 'mode': mode 'scale' is not supported"),
            std::string::npos);
  EXPECT_NE(error("mode: raw\n").find("is not supported"), std::string::npos);
  EXPECT_NE(error("mode: fancy\n").find("unknown mode 'fancy'"), std::string::npos);
  EXPECT_NE(error("free_thresh: 0.9\n").find("'free_thresh': must be in [0, occupied_thresh]"),
            std::string::npos);
  EXPECT_NE(error("resolution: 0.25\n").find("map.yaml:6: 'resolution': duplicated key"),
            std::string::npos);
  fs::remove_all(dir);
}

// Class 3: values that mean nothing physically are refused when the file is read.
TEST(ScenarioValues, PhysicallyMeaninglessValuesAreRefused) {
  const std::string robot = "delta: 0.05\nrobot: {max_speed: 1e9}";
  EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05", robot))
                .find("'robot': max speed (m/s) must be in (0, 10], got 1e+09"),
            std::string::npos);
  for (const char* r : {"radius: 6", "max_accel: 100", "max_yaw_rate: 50"})
    EXPECT_NE(
        errorOf(replaceOnce(kValid, "delta: 0.05", std::string("delta: 0.05\nrobot: {") + r + "}"))
            .find("must be in (0, "),
        std::string::npos)
        << r;
  EXPECT_NE(errorOf(replaceOnce(kValid, "delta: 0.05",
                                "delta: 0.05\nplanner: {max_pedestrian_speed: 1e6}"))
                .find("max pedestrian speed must be in [0, 10] m/s"),
            std::string::npos);
  EXPECT_NE(
      errorOf(replaceOnce(kValid, "delta: 0.05", "delta: 0.05\nplanner: {pedestrian_radius: 50}"))
          .find("pedestrian radius must be in [0, 2] m"),
      std::string::npos);
  // Start times: negative, huge, past a synthetic crowd's duration.
  for (const char* t : {"-1", "1e17"})
    EXPECT_NE(errorOf(replaceOnce(kValid, "position: [-4, 0]}",
                                  std::string("position: [-4, 0], time: ") + t + "}"))
                  .find("s.yaml:7: 'start.time': a start time must be in [0, 1e9] s"),
              std::string::npos)
        << t;
  EXPECT_NE(errorOf(replaceOnce(kValid, "position: [-4, 0]}", "position: [-4, 0], time: 25}"))
                .find("'start.time': the start time 25 s is not inside the synthetic crowd's "
                      "duration (20 s)"),
            std::string::npos);
  // A frame window bounds the times too.
  const std::string recorded =
      replaceOnce(replaceOnce(kValid, "position: [-4, 0]}", "position: [-4, 0], time: 500}"),
                  "{source: synthetic, pattern: plaza, pedestrians: 5, seed: 2, duration: 20}",
                  "{source: eth_ucy, file: hotel/test/biwi_hotel.txt, frames: [0, 1000]}");
  EXPECT_NE(errorOf(recorded).find("outside the frame window's [0, 40] s"), std::string::npos)
      << errorOf(recorded);
  // Start equal to the goal, or within its tolerance.
  EXPECT_NE(
      errorOf(replaceOnce(kValid, "position: [4, 0], tolerance", "position: [-4, 0.2], tolerance"))
          .find("s.yaml:8: 'goal.position': the goal lies within the goal tolerance (0.3 m) "
                "of the start"),
      std::string::npos);
  EXPECT_NE(
      errorOf(replaceOnce(kValid,
                          "start: {position: [-4, 0]}\ngoal: {position: [4, 0], tolerance: 0.3}\n",
                          "episodes:\n  - {start: [-4, 2], goal: [4, 2]}\n  - {start: [-4, -2], "
                          "goal: [-4, -2]}\n"))
          .find("s.yaml:9: 'episodes.[1].goal': the goal lies within the goal tolerance"),
      std::string::npos);
}

TEST(Scenario, ShippedScenariosLoad) {
  int n = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(COVNAV_TEST_SOURCE_ROOT) / "scenarios" / "data")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(entry.path().string());
    EXPECT_FALSE(s.episodes.empty()) << entry.path();
    for (const auto& e : s.episodes) EXPECT_GT(e.line, 0) << entry.path();
    ++n;
  }
  // Five ETH/UCY test scenes and two synthetic ones, and the closed-loop sets made from them.
  EXPECT_GE(n, 29);
}

// The scenario half of the bad-input corpus (tests/data/bad/s_*.yaml) read by the library alone:
// each is refused with a covnav::Error naming its file, none crashes (this test also runs in the
// sanitizer build, scripts/sanitize.sh), except the two whose fault shows only where a run is
// set up (the recording's span, the model set). And every shipped scenario plans once, without
// a crowd, through the planner.
TEST(Scenario, TheBadInputCorpusIsRefusedAndShippedScenariosPlan) {
  const fs::path bad = fs::path(COVNAV_TEST_SOURCE_ROOT) / "tests" / "data" / "bad";
  const std::set<std::string> refused_later = {"s_time_outside_recording.yaml",
                                               "s_recorded_all5.yaml"};
  int refused = 0;
  for (const auto& entry : fs::directory_iterator(bad)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("s_", 0) != 0 || entry.path().extension() != ".yaml") continue;
    std::string error;
    try {
      loadScenario(entry.path().string(), {"cv", "covnet"});
    } catch (const Error& e) {
      error = e.what();
    }
    if (refused_later.count(name)) {
      EXPECT_EQ(error, "") << name;
      continue;
    }
    EXPECT_NE(error, "") << name << " was accepted";
    EXPECT_TRUE(error.find(name) != std::string::npos || error.find("grids/") != std::string::npos)
        << name << ": " << error;
    ++refused;
  }
  EXPECT_GE(refused, 35);
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(COVNAV_TEST_SOURCE_ROOT) / "scenarios" / "data")) {
    if (entry.path().extension() != ".yaml") continue;
    Scenario s = loadScenario(entry.path().string());
    s.planner.iterations = 30;
    s.planner.refine_iterations = 3;
    const planner::PlanningWorld world(s.lo_m, s.hi_m, s.obstacles);
    planner::RobotState start;
    start.x_m = s.episodes[0].start_m.x();
    start.y_m = s.episodes[0].start_m.y();
    start.theta_rad = s.episodes[0].heading_rad;
    start.t_s = s.episodes[0].start_time_s;
    const planner::PlanResult r = planner::RiskAwarePlanner().plan(
        start, {s.episodes[0].goal_m, s.goal_tolerance_m}, {}, world, s.planner);
    EXPECT_FALSE(r.trajectory.empty()) << entry.path();
  }
}

TEST(Scenario, AnEpisodeStartsWithItsOwnSpeedElseTheScenarios) {
  // One start state for the closed loop and plan-once (episodeStartState): the episode's initial
  // speed along its heading when it sets one (the replace sets), else the scenario's (0 for an
  // episodes list; `start: {speed: ...}` sets it for a single drive).
  const Scenario sc = parseScenario(
      "covnav_scenario: 1\nname: starts\ndelta: 0.05\ncrowd: {source: synthetic, pattern: plaza, "
      "pedestrians: 5, seed: 2, duration: 20}\nmap: {bounds: {min: [0, 0], max: [10, 10]}}\n"
      "episodes:\n  - {start: [1, 1], goal: [9, 1], heading: 0.5, speed: 1.1}\n"
      "  - {start: [2, 2], goal: [2, 9]}\n",
      "starts.yaml", ".");
  const planner::RobotState a = episodeStartState(sc, 0, 3.0);
  EXPECT_DOUBLE_EQ(a.x_m, 1.0);
  EXPECT_DOUBLE_EQ(a.theta_rad, 0.5);
  EXPECT_DOUBLE_EQ(a.v_mps, 1.1);
  EXPECT_NEAR(a.vx_mps, 1.1 * std::cos(0.5), 1e-15);
  EXPECT_NEAR(a.vy_mps, 1.1 * std::sin(0.5), 1e-15);
  EXPECT_DOUBLE_EQ(a.t_s, 3.0);
  const planner::RobotState b = episodeStartState(sc, 1, 0.0);
  EXPECT_DOUBLE_EQ(b.v_mps, 0.0);
  EXPECT_DOUBLE_EQ(b.y_m, 2.0);
  EXPECT_NEAR(b.theta_rad, 0.5 * M_PI, 1e-12);  // towards the goal
  EXPECT_THROW(episodeStartState(sc, 2, 0.0), Error);
  const Scenario single = parseScenario(
      "covnav_scenario: 1\nname: one\ndelta: 0.05\ncrowd: {source: synthetic, pattern: plaza, "
      "pedestrians: 5, seed: 2, duration: 20}\nmap: {bounds: {min: [0, 0], max: [10, 10]}}\n"
      "start: {position: [1, 1], speed: 0.7}\ngoal: {position: [9, 1]}\n",
      "one.yaml", ".");
  EXPECT_DOUBLE_EQ(episodeStartState(single, 0, 0.0).v_mps, 0.7);
}

/// Constant velocity from the last two samples as a Gaussian scale mixture (three members, the
/// recommended predictor's form), sigma growing with the horizon: a libtorch-free predictor for
/// the loop below (the sanitizer build has no registered predictors).
class ScaleMixtureCv final : public prediction::Predictor {
 public:
  std::string name() const override { return "test_gsm_cv"; }
  std::vector<core::PredictedTrajectory> predict(const prediction::Observation& o) const override {
    return test::predictEachAgent(o, [&o](const core::AgentTrack& a, int k) {
      const std::size_t n = a.size();
      const Eigen::Vector2d last = a.p_world[n - 1];
      const Eigen::Vector2d v =
          n >= 2 ? Eigen::Vector2d((last - a.p_world[n - 2]) / (a.t_s[n - 1] - a.t_s[n - 2]))
                 : Eigen::Vector2d::Zero();
      const double t = k * o.dt_s, sigma = 0.1 + 0.25 * t;
      const Eigen::Matrix2d c = sigma * sigma * Eigen::Matrix2d::Identity();
      return std::vector<core::GaussianMixture2::Component>{
          {0.5, core::Gaussian2(last + t * v, 0.25 * c)},
          {0.4, core::Gaussian2(last + t * v, c)},
          {0.1, core::Gaussian2(last + t * v, 16.0 * c)}};
    });
  }
};

TEST(Scenario, TheNavigationLoopDrivesEveryShippedScenario) {
  // The loop a robot runs (navigation::NavigationLoop: resampling, prediction, the chance-
  // constrained plan, the promise's accounting), on every shipped scenario's map, robot and
  // first episode, through six walkers converging on the start: 3 cycles of 0.4 s, every plan a
  // finite trajectory inside the map (in the sanitizer build, scripts/sanitize.sh, under ASan and
  // UBSan: issue 31's "the planner and the loop under the sanitizers").
  const ScaleMixtureCv predictor;
  int scenarios = 0;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(COVNAV_TEST_SOURCE_ROOT) / "scenarios" / "data")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = loadScenario(entry.path().string());
    const planner::PlanningWorld world(s.lo_m, s.hi_m, s.obstacles);
    navigation::NavigationLoopOptions o;
    o.planner = s.planner;
    o.planner.iterations = 25;
    o.planner.refine_iterations = 2;
    navigation::NavigationLoop loop(world, &predictor, o);
    const Episode& e = s.episodes[0];
    planner::RobotState robot;
    robot.x_m = e.start_m.x();
    robot.y_m = e.start_m.y();
    robot.theta_rad = e.heading_rad;
    robot.t_s = e.start_time_s;
    const planner::PlanGoal goal{e.goal_m, s.goal_tolerance_m};
    std::vector<core::AgentTrack> tracks;
    for (int i = 0; i < 6; ++i) {
      core::AgentTrack a;
      a.id = i + 1;
      const double angle = 1.0472 * i;
      const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
      for (double t = robot.t_s - 3.2; t <= robot.t_s + 2.0 + 1e-9; t += 0.4)
        a.append(t, e.start_m + (3.0 - 1.2 * (t - robot.t_s + 3.2) + 3.84) * dir);
      tracks.push_back(std::move(a));
    }
    for (int cycle = 0; cycle < 3; ++cycle) {
      std::vector<core::AgentTrack> seen;
      for (const auto& a : tracks) seen.push_back(a.until(robot.t_s));
      const navigation::NavigationCycle c = loop.cycle(seen, robot, goal);
      ASSERT_FALSE(c.plan.trajectory.empty()) << entry.path() << " cycle " << cycle;
      for (const auto& x : c.plan.trajectory) ASSERT_TRUE(x.finite()) << entry.path();
      if (c.plan.status == planner::PlanStatus::kInvalidStart) break;
      const std::size_t k = std::min<std::size_t>(2, c.plan.trajectory.size() - 1);
      if (k == 0) break;
      robot = c.plan.trajectory[k];
      if ((robot.position() - goal.position_m).norm() <= goal.tolerance_m) break;
      if (!world.inBounds(robot.position())) break;
    }
    ++scenarios;
  }
  EXPECT_GE(scenarios, 25);
}

}  // namespace
}  // namespace covnav::scenarios
