// Tests of `covnav demo`'s library side (scenarios::runDemo): what it writes for a synthetic
// scene, and that a recorded scene is never predicted with the all5 models.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/test_data.h"
#include "covnav/core/error.h"
#include "covnav/scenarios/closed_loop/demo.h"
#include "covnav/scenarios/closed_loop/results.h"

#ifndef COVNAV_TEST_SOURCE_ROOT
#define COVNAV_TEST_SOURCE_ROOT "."
#endif

namespace covnav::scenarios {
namespace {

namespace fs = std::filesystem;

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

DemoOptions quickOptions(const std::string& out) {
  DemoOptions o;
  o.scenarios_dir = std::string(COVNAV_TEST_SOURCE_ROOT) + "/scenarios/data";
  o.models_dir = std::string(COVNAV_TEST_SOURCE_ROOT) + "/models";
  o.predictor = "cv";  // fast; the default (recommended) is run by cli_test.sh
  o.episodes = 1;
  o.planner.iterations = 100;
  o.out_dir = out;
  return o;
}

std::string freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("covnav_demo_test_" + name);
  fs::remove_all(dir);
  return dir.string();
}

TEST(Demo, SyntheticSceneWritesPictureReplayAndSummary) {
  const std::string out = freshDir("synthetic");
  const DemoReport r = runDemo(quickOptions(out));
  EXPECT_EQ(r.scenario, "crossing_streams");  // the name inside crossing.yaml
  EXPECT_FALSE(r.recorded);
  EXPECT_EQ(r.model_set, "all5");
  EXPECT_GT(r.max_observed, 0);
  ASSERT_EQ(r.episodes.size(), 1u);
  EXPECT_EQ(r.summary.episodes, 1u);
  EXPECT_EQ(r.summary.successes, r.episodes[0].success ? 1u : 0u);
  EXPECT_GT(r.episodes[0].cycles, 0);
  EXPECT_TRUE(r.episodes[0].has_promise);
  EXPECT_GE(r.summary.latency_cycle.max_ms, r.summary.latency_cycle.p50_ms);
  ASSERT_EQ(r.svg_files.size(), 1u);
  ASSERT_EQ(r.html_files.size(), 1u);
  EXPECT_EQ(r.svg_files[0], (fs::path(out) / "crossing_streams_ep0.svg").string());
  EXPECT_NE(readAll(r.svg_files[0]).find("<svg"), std::string::npos);
  EXPECT_NE(readAll(r.html_files[0]).find("<script"), std::string::npos);
  // The episodes file reads back as the run's episode; the summary is the results JSON.
  std::istringstream lines(readAll(r.episodes_file));
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  const EpisodeResult back = episodeFromJson(line, r.episodes_file + ":1");
  EXPECT_EQ(back.status, r.episodes[0].status);
  EXPECT_EQ(back.cycles, r.episodes[0].cycles);
  EXPECT_FALSE(std::getline(lines, line) && !line.empty());
  EXPECT_NE(readAll(r.summary_file).find("\"success_rate\""), std::string::npos);
  const std::string text = demoSummaryText(r);
  for (const char* what : {"success", "realized risk", "promised risk", "clearance", "latency",
                           "crossing_streams_ep0.html"})
    EXPECT_NE(text.find(what), std::string::npos) << what << " missing from:\n" << text;
  fs::remove_all(out);
}

TEST(Demo, RecordedSceneIsNeverPredictedWithAll5) {
  const std::string dir = freshDir("all5");
  fs::create_directories(fs::path(dir) / "closed_loop");
  const std::string shipped =
      readAll(std::string(COVNAV_TEST_SOURCE_ROOT) + "/scenarios/data/closed_loop/eth.yaml");
  ASSERT_NE(shipped.find("model_set: eth"), std::string::npos);
  // The scenario file asks for all5 on the recorded ETH scene: refused before anything runs.
  std::ofstream(fs::path(dir) / "closed_loop" / "eth.yaml")
      << std::regex_replace(shipped, std::regex("model_set: eth"), "model_set: all5");
  DemoOptions o = quickOptions(dir + "/out");
  o.scenarios_dir = dir;
  o.scene = "eth";
  try {
    runDemo(o);
    FAIL() << "all5 on a recorded scene was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("never all5"), std::string::npos) << e.what();
  }
  // The shipped file passes that check (its split's models) and then needs the data folder.
  o.scenarios_dir = std::string(COVNAV_TEST_SOURCE_ROOT) + "/scenarios/data";
  o.data_root = dir + "/no_data_here";
  try {
    runDemo(o);
    FAIL() << "a recorded scene ran without its data";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("data folder"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

TEST(Demo, EthRunsThroughTheRecordedCrowdWithTheEthModels) {
  COVNAV_REQUIRE_SHARED_DATA(data);
  const std::string out = freshDir("eth");
  DemoOptions o = quickOptions(out);
  o.scene = "eth";
  o.data_root = data;
  const DemoReport r = runDemo(o);
  EXPECT_TRUE(r.recorded);
  EXPECT_EQ(r.scenario, "eth_crossing");
  EXPECT_EQ(r.model_set, "eth");  // the models trained without the eth scene
  ASSERT_EQ(r.episodes.size(), 1u);
  EXPECT_TRUE(r.episodes[0].recorded);
  EXPECT_GT(r.max_observed, 0);
  EXPECT_NE(demoSummaryText(r).find("models eth ("), std::string::npos);
  ASSERT_EQ(r.html_files.size(), 1u);
  EXPECT_TRUE(fs::exists(r.html_files[0]));
  fs::remove_all(out);
}

TEST(Demo, InvalidOptionsAreRejected) {
  DemoOptions o = quickOptions(freshDir("invalid"));
  EXPECT_TRUE(o.validate().empty()) << o.validate();
  o.scene = "mars";
  EXPECT_NE(o.validate().find("unknown demo scene 'mars'"), std::string::npos);
  o = quickOptions(o.out_dir);
  o.episodes = 0;
  EXPECT_FALSE(o.validate().empty());
  o = quickOptions(o.out_dir);
  o.predictor = "nope";
  EXPECT_NE(o.validate().find("unknown predictor 'nope'"), std::string::npos);
  o = quickOptions(o.out_dir);
  o.planner.delta = 1.0;
  EXPECT_FALSE(o.validate().empty());
  o = quickOptions(o.out_dir);
  o.first_episode = 119;
  o.episodes = 3;  // the shipped set has 120
  EXPECT_THROW(runDemo(o), Error);
  o = quickOptions(o.out_dir);
  o.scenarios_dir = o.out_dir + "/nowhere";
  try {
    runDemo(o);
    FAIL() << "a missing episode set was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("closed_loop/crossing.yaml does not exist"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace covnav::scenarios
