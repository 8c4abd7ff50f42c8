// The horizon groups of `covnav evaluate --risk-calibration` (issue 28): steps 1-3, 4-6 and 7-12
// partition the steps, so the probes of the groups add up to the all-steps table, bin by bin.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/test_data.h"
#include "covnav/scenarios/predictor_evaluation.h"

namespace {

using covnav::scenarios::horizonGroupOf;
using covnav::scenarios::horizonGroups;

TEST(HorizonGroups, PartitionTheSteps) {
  const auto& g = horizonGroups();
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].first_step, 1);
  EXPECT_EQ(g[0].last_step, 3);
  EXPECT_EQ(g[1].first_step, 4);
  EXPECT_EQ(g[2].last_step, 12);
  for (std::size_t i = 1; i < g.size(); ++i) EXPECT_EQ(g[i].first_step, g[i - 1].last_step + 1);
  for (int step = 1; step <= 20; ++step) {
    const std::size_t i = horizonGroupOf(step);
    ASSERT_LT(i, g.size());
    EXPECT_GE(step, g[i].first_step) << step;
    if (i + 1 < g.size()) EXPECT_LE(step, g[i].last_step) << step;
  }
  EXPECT_EQ(horizonGroupOf(13), 2u);  // the last group takes any step beyond 12
  EXPECT_EQ(covnav::test::errorOf([] { horizonGroupOf(0); }), "horizonGroupOf: steps count from 1");
}

TEST(PredictorEvaluation, HorizonGroupsPartitionTheRiskCalibrationProbes) {
  // cv on hotel's test scene: per probability bin the groups' probes, hits and expected hits add
  // up to the all-steps bin, and the JSON carries each group's table and HDR figures.
  COVNAV_REQUIRE_SHARED_DATA(data);
  covnav::scenarios::PredictorEvaluationOptions o;
  o.predictors = {"cv"};
  o.split = "hotel";
  o.data_root = data;
  o.models_dir = std::string(COVNAV_TEST_SOURCE_ROOT) + "/models";
  o.bootstrap = 10;
  o.progress = false;
  o.risk_calibration = true;
  const auto ev = covnav::scenarios::evaluatePredictors(o);
  int checked = 0;
  for (const auto& row : ev.rows) {
    if (row.agents != covnav::prediction::AgentMotion::kAll) continue;
    ASSERT_EQ(row.risk_calibration_by_horizon.size(), horizonGroups().size());
    std::size_t group_probes = 0, near_probes = 0;
    for (std::size_t b = 0; b < row.risk_calibration.size(); ++b) {
      std::size_t probes = 0, hits = 0;
      double expected = 0.0;
      for (const auto& g : row.risk_calibration_by_horizon) {
        ASSERT_EQ(g.size(), row.risk_calibration.size());
        probes += g[b].probes;
        hits += g[b].hits;
        expected += g[b].expected_hits;
      }
      EXPECT_EQ(probes, row.risk_calibration[b].probes) << "bin " << b;
      EXPECT_EQ(hits, row.risk_calibration[b].hits) << "bin " << b;
      EXPECT_NEAR(expected, row.risk_calibration[b].expected_hits,
                  1e-9 * (1.0 + row.risk_calibration[b].expected_hits))
          << "bin " << b;
      group_probes += probes;
      near_probes += row.risk_calibration_by_horizon[0][b].probes;
    }
    // 4 probes per step: steps 1-3 hold a quarter of the 12 steps' probes.
    EXPECT_EQ(4 * near_probes, group_probes);
    ++checked;
  }
  EXPECT_EQ(checked, 1);
  const auto j = nlohmann::json::parse(covnav::scenarios::evaluationJson(ev));
  for (const auto& row : j["rows"]) {
    ASSERT_TRUE(row.contains("by_horizon"));
    for (const auto& g : horizonGroups()) {
      const auto& e = row["by_horizon"][g.name];
      EXPECT_TRUE(std::isfinite(e["hdr3"].get<double>())) << g.name;
      if (row["agents"] == "all") EXPECT_TRUE(e.contains("risk_calibration")) << g.name;
    }
  }
}

TEST(PredictorEvaluation, NestedRowsWriteTheirFoldsAndTheOnlineParametersChosenInEach) {
  // A nested row's JSON names each held-out scene with its scored windows; an online row also
  // the prior strength and forgetting its fold chose; a row of another part has no folds.
  covnav::scenarios::PredictorEvaluation ev;
  ev.part = "nested";
  covnav::scenarios::PredictorEvaluationRow online{"covnet_igsm", "hotel"};
  online.online = true;
  online.nested_folds = {{"eth", 120, 30.0, 0.98}, {"univ", 800, 100.0, 0.995}};
  covnav::scenarios::PredictorEvaluationRow offline{"covnet_gsm", "hotel"};
  offline.nested_folds = {{"eth", 120}, {"univ", 800}};
  covnav::scenarios::PredictorEvaluationRow plain{"covnet", "average"};
  ev.rows = {online, offline, plain};
  const auto j = nlohmann::json::parse(covnav::scenarios::evaluationJson(ev));
  ASSERT_EQ(j["rows"].size(), 3u);
  const auto& f = j["rows"][0]["nested_folds"];
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0]["held_out"], "eth");
  EXPECT_EQ(f[0]["windows"], 120);
  EXPECT_EQ(f[0]["prior_strength"], 30.0);
  EXPECT_EQ(f[1]["forgetting"], 0.995);
  const auto& g = j["rows"][1]["nested_folds"];
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[1]["held_out"], "univ");
  EXPECT_FALSE(g[1].contains("prior_strength"));
  EXPECT_FALSE(g[1].contains("forgetting"));
  EXPECT_FALSE(j["rows"][2].contains("nested_folds"));
}

TEST(PredictorEvaluation, ANestedGridOfOnePairScoresThatPairInEveryFold) {
  // `covnav evaluate --part nested --prior-strengths L --forgettings R`: every fold's online row
  // uses the one pair given (so pairs can be compared held out on the training scenes); a grid
  // outside the nested part, or a forgetting outside (0, 1], is refused before any work.
  covnav::scenarios::PredictorEvaluationOptions bad;
  bad.predictors = {"cv_igsm"};
  bad.split = "eth";
  bad.prior_strengths = {30};
  EXPECT_NE(bad.validate().find("only in the nested part"), std::string::npos) << bad.validate();
  bad.part = "nested";
  EXPECT_EQ(bad.validate(), "");
  bad.forgettings = {1.5};
  EXPECT_NE(bad.validate().find("(0, 1]"), std::string::npos) << bad.validate();
  COVNAV_REQUIRE_SHARED_DATA(data);
  covnav::scenarios::PredictorEvaluationOptions o;
  o.predictors = {"cv_igsm"};
  o.split = "zara1";
  o.part = "nested";
  o.data_root = data;
  o.models_dir = std::string(COVNAV_TEST_SOURCE_ROOT) + "/models";
  o.bootstrap = 10;
  o.progress = false;
  o.prior_strengths = {30};
  o.forgettings = {0.995};
  const auto ev = covnav::scenarios::evaluatePredictors(o);
  int folds = 0;
  for (const auto& row : ev.rows) {
    for (const auto& f : row.nested_folds) {
      EXPECT_EQ(f.prior_strength, 30.0) << f.held_out;
      EXPECT_EQ(f.forgetting, 0.995) << f.held_out;
      ++folds;
    }
  }
  EXPECT_GE(folds, 4);  // zara1's four training scenes, in every agent set's row
}

}  // namespace
