// The nested leave-one-scene-out selection (issue 28) never reads the split's test scene: a data
// root whose test file would make the reader throw, and the folds built from it all the same.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <unistd.h>

#include "common/test_data.h"
#include "covnav/core/error.h"
#include "covnav/prediction/calibration.h"
#include "covnav/prediction/splits.h"

namespace fs = std::filesystem;
using namespace covnav::prediction;

TEST(NestedSelection, NeverReadsTheTestSceneAndHoldsEachTrainingSceneOut) {
  COVNAV_REQUIRE_SHARED_DATA(data);
  COVNAV_REQUIRE_FILE(std::string(COVNAV_TEST_MODELS_DIR) + "/cv_ogsm_eth.json");
  // eth's val files linked into a fresh root; its test file replaced by a poisoned one.
  const fs::path root = fs::temp_directory_path() / ("covnav_nested_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "eth" / "val");
  fs::create_directories(root / "eth" / "test");
  std::set<std::string> val_scenes;
  for (const auto& e : fs::directory_iterator(fs::path(data) / "eth" / "val")) {
    fs::create_symlink(fs::absolute(e.path()), root / "eth" / "val" / e.path().filename());
    val_scenes.insert(e.path().stem().string());
  }
  std::ofstream(root / "eth" / "test" / "biwi_eth.txt") << "poisoned: not a number\n";
  // The poison works: reading the test part throws.
  EXPECT_THROW(loadSplitWindows(root.string(), "eth", "test"), covnav::Error);
  NestedSelectionOptions o;
  o.data_root = root.string();
  o.models_dir = COVNAV_TEST_MODELS_DIR;
  o.split = "eth";
  o.base = "cv";
  o.predictors = {"cv", "cv_gsm", "cv_igsm"};
  const auto folds = nestedSelectionFolds(o);
  ASSERT_GE(folds.size(), 2u);
  std::set<std::string> held;
  for (const auto& f : folds) {
    EXPECT_TRUE(held.insert(f.held_out).second) << f.held_out << " held out twice";
    EXPECT_EQ(val_scenes.count(f.held_out), 1u) << f.held_out;
    ASSERT_EQ(f.predictors.size(), 3u);
    ASSERT_FALSE(f.windows.empty());
    for (const auto& w : f.windows) EXPECT_EQ(w.scene, f.held_out);
  }
  // The folds' gsm differ (each fitted without its scene): their first predictions do.
  const auto a = folds[0].predictors[1]->predict(folds[0].windows[0].observation);
  const auto b = folds[1].predictors[1]->predict(folds[0].windows[0].observation);
  ASSERT_FALSE(a.empty());
  bool differ = a[0].steps[0].size() != b[0].steps[0].size();
  for (std::size_t c = 0; !differ && c < a[0].steps[0].size(); ++c) {
    differ = a[0].steps[0].components()[c].weight != b[0].steps[0].components()[c].weight;
  }
  EXPECT_TRUE(differ);
  o.predictors = {"cv", "cv_conf"};
  EXPECT_THROW(nestedSelectionFolds(o), covnav::Error);
  fs::remove_all(root);
}
