// Golden figures of every committed model: each model file is scored by the predictors that use
// it on a fixed small subset of ETH/UCY windows, and the figures must match those recorded in
// tests/golden/model_figures.json to 1e-4 (relative, absolute below 1). A retrained model, a
// changed preprocessing step or a changed inference path shows up here.
//
// Regenerate after an intended change (and say why in the commit):
//   COVNAV_UPDATE_GOLDEN=1 build/bin/covnav_prediction_tests --gtest_filter='GoldenModels.*'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "common/test_data.h"
#include "covnav/core/atomic_file.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"

using namespace covnav::prediction;
namespace fs = std::filesystem;

namespace {

const std::string kGoldenPath = std::string(COVNAV_TEST_SOURCE_DIR) + "/golden/model_figures.json";
constexpr int kWindowsPerSplit = 6;
constexpr double kTolerance = 1e-4;

/// Which predictors score each kind of model file (models/<prefix>_<split>.<ext>).
const std::map<std::string, std::vector<std::string>>& predictorsByModel() {
  static const std::map<std::string, std::vector<std::string>> m = {
      {"goal", {"goal"}},  // the goal network alone (goal error), and through sfm_goal below
      {"sfm_gt", {"sfm_gtgoal", "sfm_fp_gtgoal"}},
      {"sfm_cv", {"sfm_cvgoal", "sfm_fp_cvgoal", "sfm_fp_q_cvgoal"}},
      {"sfm_transformer", {"sfm_goal", "sfm_fp", "sfm_fp_q"}},
      {"covnet", {"covnet", "covnet_k", "covnet_cal"}},
      {"covnet_cv", {"covnet_cv"}},
      {"covnet_mix", {"covnet_mix"}},
      {"cv", {"cv"}},
      {"linear", {"linear"}},
      // Post-hoc calibration files (covnav calibrate): aci and ogsm are scored under the online
      // protocol.
      {"covnet_gsm", {"covnet_gsm"}},
      {"covnet_conf", {"covnet_conf"}},
      {"covnet_aci", {"covnet_aci"}},
      {"cv_gsm", {"cv_gsm"}},
      {"cv_conf", {"cv_conf"}},
      {"cv_aci", {"cv_aci"}},
      {"covnet_ogsm", {"covnet_ogsm"}},
      {"cv_ogsm", {"cv_ogsm"}},
      {"social_lstm", {"social_lstm", "social_lstm_sampled"}},
      {"trajectron", {"trajectron", "trajectron_top"}},
  };
  return m;
}

std::vector<std::string> modelSplits() {
  auto s = splitNames();
  s.push_back("all5");
  return s;
}

/// The fixed subset: kWindowsPerSplit windows evenly spaced over the test part of the split (for
/// all5, which has no test part of its own, over eth's).
std::vector<Window> subset(const std::string& root, const std::string& split) {
  const auto all = loadSplitWindows(root, split == "all5" ? "eth" : split, "test");
  std::vector<Window> out;
  for (int i = 0; i < kWindowsPerSplit && !all.empty(); ++i) {
    out.push_back(all[i * all.size() / kWindowsPerSplit]);
  }
  return out;
}

/// Means over every target step of the subset.
nlohmann::json figures(const std::string& predictor, const PredictorConfig& ctx,
                       const std::vector<Window>& windows) {
  if (predictor == "goal") {
    const auto goal = createGoalPredictor("transformer", ctx);
    double err = 0.0, sum = 0.0;
    int n = 0;
    for (const auto& w : windows) {
      const auto goals = goal->predictGoals(w.observation);
      for (std::size_t idx : w.targets) {
        err += (goals[idx] - w.future[idx].p_world.back()).norm();
        sum += goals[idx].x() + goals[idx].y();
        ++n;
      }
    }
    return {{"goal_error_m", err / n}, {"goal_coordinate_sum_m", sum / n}, {"targets", n}};
  }
  const auto p = PredictorRegistry::instance().create(predictor, ctx);
  EvaluationOptions eo;
  eo.progress = false;
  eo.hdr_levels = false;  // not among the figures, and most of the time of mixtures
  const auto scores = scoreWindows(*p, windows, eo);
  double disp = 0, maha = 0, nll = 0, sd = 0, fde = 0;
  int n = 0;
  for (const auto& s : scores) {
    for (std::size_t k = 0; k < s.displacement_m.size(); ++k) {
      disp += s.displacement_m[k];
      maha += s.mahalanobis[k];
      nll += s.nll[k];
      sd += s.sqrt_det_m2[k];
      ++n;
    }
    fde += s.displacement_m.back();
  }
  return {{"ade_m", disp / n},   {"fde_m", fde / scores.size()}, {"mean_mahalanobis", maha / n},
          {"mean_nll", nll / n}, {"mean_sqrt_det_m2", sd / n},   {"targets", scores.size()}};
}

bool close(double a, double b) {
  return std::abs(a - b) <= kTolerance * std::max(1.0, std::abs(b));
}

}  // namespace

// Every file under models/ is one of the kinds above, so a new model cannot skip the check.
TEST(GoldenModels, EveryCommittedModelFileIsCovered) {
  const std::regex name(
      R"(^(goal|sfm_gt|sfm_cv|sfm_transformer|covnet|covnet_cv|covnet_mix|cv|linear|social_lstm|trajectron|)"
      R"((covnet|cv)_(gsm|conf|aci|ogsm))_([a-z0-9]+)\.(pt|json)$)");
  int files = 0;
  for (const auto& e : fs::directory_iterator(COVNAV_TEST_MODELS_DIR)) {
    const std::string f = e.path().filename().string();
    if (!e.is_regular_file() || f == "README.md") continue;
    std::smatch m;
    EXPECT_TRUE(std::regex_match(f, m, name))
        << "models/" << f << " is not covered by the golden test";
    if (!m.empty()) {
      EXPECT_EQ(predictorsByModel().count(m[1].str()), 1u)
          << "models/" << f << ": no predictor scores " << m[1].str() << " files";
      const auto splits = modelSplits();
      EXPECT_NE(std::find(splits.begin(), splits.end(), m[4].str()), splits.end()) << f;
    }
    ++files;
  }
  EXPECT_GT(files, 0);
}

TEST(GoldenModels, FiguresMatchTheRecordedOnes) {
  COVNAV_REQUIRE_SHARED_DATA(root);
  const bool update = std::getenv("COVNAV_UPDATE_GOLDEN") != nullptr;
  // CI checks the recorded figures; it never rewrites them.
  ASSERT_FALSE(update && covnav::test::runningInCi())
      << "COVNAV_UPDATE_GOLDEN is set under CI: regenerate the golden figures locally";
  nlohmann::json golden;
  if (!update) {
    std::ifstream in(kGoldenPath);
    ASSERT_TRUE(in.good()) << kGoldenPath << " is missing; run with COVNAV_UPDATE_GOLDEN=1";
    golden = nlohmann::json::parse(in);
  }
  nlohmann::json now;
  now["windows_per_split"] = kWindowsPerSplit;
  int checked = 0;
  for (const auto& split : modelSplits()) {
    const auto windows = subset(root, split);
    ASSERT_EQ(static_cast<int>(windows.size()), kWindowsPerSplit) << split;
    const PredictorConfig ctx{COVNAV_TEST_MODELS_DIR, split, {}};
    for (const auto& [model, predictors] : predictorsByModel()) {
      // A model trained for some splits only (the learned baselines land split by split) is
      // scored where its file is; a split with recorded figures whose file is gone fails.
      const fs::path stem = fs::path(COVNAV_TEST_MODELS_DIR) / (model + "_" + split);
      if (!fs::exists(stem.string() + ".pt") && !fs::exists(stem.string() + ".json")) {
        for (const auto& pred : predictors) {
          EXPECT_FALSE(!update && golden["figures"].contains(split) &&
                       golden["figures"][split].contains(pred))
              << "figures recorded for " << pred << " on " << split << " but models/" << model
              << "_" << split << " is missing";
        }
        continue;
      }
      for (const auto& pred : predictors) {
        if (pred != "goal") {
          ASSERT_TRUE(PredictorRegistry::instance().contains(pred))
              << pred << " (uses models/" << model << "_" << split << ") is not registered";
        }
        const auto f = figures(pred, ctx, windows);
        now["figures"][split][pred] = f;
        if (update) continue;
        ASSERT_TRUE(golden["figures"].contains(split) && golden["figures"][split].contains(pred))
            << "no golden figures for " << pred << " on " << split
            << "; run with COVNAV_UPDATE_GOLDEN=1";
        for (const auto& [key, value] : f.items()) {
          const double want = golden["figures"][split][pred].at(key).get<double>();
          EXPECT_TRUE(close(value.get<double>(), want))
              << pred << " " << split << " " << key << ": " << value.get<double>()
              << " against the recorded " << want;
          ++checked;
        }
      }
    }
  }
  if (update) {
    covnav::core::writeFileAtomic(kGoldenPath, now.dump(2) + "\n");
    std::cout << "wrote " << kGoldenPath << "\n";
  } else {
    EXPECT_GT(checked, 0);
  }
}
