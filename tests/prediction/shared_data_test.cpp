// Tests on the shared ETH/UCY data: they fail under CI when the data is missing, skip elsewhere.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "common/test_data.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/splits.h"

using namespace covnav::prediction;

TEST(SharedData, EthTestSplitHasTheStandardSampleCount) {
  COVNAV_REQUIRE_SHARED_DATA(root);
  const auto windows = loadSplitWindows(root, "eth", "test");
  std::size_t samples = 0;
  for (const auto& w : windows) samples += w.targets.size();
  // 181 target agents under the 20-frame protocol without gap-straddling windows.
  EXPECT_EQ(samples, 181u);
}

TEST(SharedData, ConstantVelocityMatchesThePublishedEthFigures) {
  COVNAV_REQUIRE_SHARED_DATA(root);
  const auto windows = loadSplitWindows(root, "eth", "test");
  auto cv = makePredictor("cv", COVNAV_TEST_MODELS_DIR, "eth");
  EvaluationOptions o;
  o.progress = false;
  const auto r = computeMetrics(scoreWindows(*cv, windows, o));
  // Published constant velocity under this protocol: ADE 1.00, FDE 2.23 m.
  EXPECT_NEAR(r.ade, 1.00, 0.02);
  EXPECT_NEAR(r.fde, 2.23, 0.03);
}

TEST(SharedData, EverySplitLoads) {
  COVNAV_REQUIRE_SHARED_DATA(root);
  for (const auto& split : splitNames()) {
    for (const char* part : {"train", "val", "test"}) {
      EXPECT_FALSE(loadSplitWindows(root, split, part).empty()) << split << "/" << part;
    }
  }
}

TEST(SharedData, NoTrainOrValFileComesFromTheSplitsTestScene) {
  COVNAV_REQUIRE_SHARED_DATA(root);
  namespace fs = std::filesystem;
  for (const auto& split : splitNames()) {
    std::set<std::string> test_scenes;
    for (const auto& f : splitFiles(root, split, "test")) test_scenes.insert(fs::path(f).stem());
    ASSERT_FALSE(test_scenes.empty()) << split;
    for (const char* part : {"train", "val"}) {
      const std::string suffix = std::string("_") + part;
      for (const auto& f : splitFiles(root, split, part)) {
        std::string scene = fs::path(f).stem();
        // biwi_hotel_train -> biwi_hotel: the recording the part was cut from.
        if (scene.size() > suffix.size() &&
            scene.compare(scene.size() - suffix.size(), suffix.size(), suffix) == 0) {
          scene.resize(scene.size() - suffix.size());
        }
        EXPECT_EQ(test_scenes.count(scene), 0u)
            << split << "/" << part << "/" << fs::path(f).filename().string()
            << " comes from the test scene " << scene;
      }
    }
  }
}

// benchmarkSceneOf (the nested selection's folds): each split's test files are of that scene, its
// val files of the four others (each present) or training-only ones.
TEST(SharedData, EachSplitsValPartHoldsItsFourTrainingScenes) {
  COVNAV_REQUIRE_SHARED_DATA(root);
  namespace fs = std::filesystem;
  for (const auto& split : splitNames()) {
    for (const auto& f : splitFiles(root, split, "test")) {
      EXPECT_EQ(benchmarkSceneOf(fs::path(f).stem()), split) << f;
    }
    std::set<std::string> scenes;
    for (const auto& f : splitFiles(root, split, "val")) {
      const std::string scene = benchmarkSceneOf(fs::path(f).stem());
      EXPECT_NE(scene, split) << f;
      if (!scene.empty()) scenes.insert(scene);
    }
    EXPECT_EQ(scenes.size(), 4u) << split;
    for (const auto& s : scenes) EXPECT_TRUE(isSplitName(s)) << split << ": " << s;
  }
  EXPECT_EQ(benchmarkSceneOf("crowds_zara03_val"), "");
  EXPECT_EQ(benchmarkSceneOf("my_lab_val"), "my_lab_val");
}
