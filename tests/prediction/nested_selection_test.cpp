// The nested leave-one-scene-out selection (issue 28) never reads the split's test scene: a data
// root whose test file would make the reader throw, and the folds built from it all the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <unistd.h>
#include <nlohmann/json.hpp>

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
  // One fold per training scene of eth (the four other benchmark scenes); the training-only
  // files (crowds_zara03, uni_examples) are never held out.
  const std::set<std::string> training_scenes = {"hotel", "univ", "zara1", "zara2"};
  ASSERT_EQ(folds.size(), training_scenes.size());
  std::set<std::string> held;
  for (const auto& f : folds) {
    EXPECT_TRUE(held.insert(f.held_out).second) << f.held_out << " held out twice";
    EXPECT_EQ(training_scenes.count(f.held_out), 1u) << f.held_out;
    ASSERT_EQ(f.predictors.size(), 3u);
    ASSERT_EQ(f.online_params.size(), 3u);
    ASSERT_FALSE(f.windows.empty());
    std::set<std::string> files;
    for (const auto& w : f.windows) {
      EXPECT_EQ(benchmarkSceneOf(w.scene), f.held_out) << w.scene;
      files.insert(w.scene);
    }
    if (f.held_out == "univ") EXPECT_EQ(files.size(), 2u);  // students001 and students003
    // The online row's prior strength and forgetting come from the grid; the others have none.
    EXPECT_TRUE(std::isnan(f.online_params[0].prior_strength));
    EXPECT_TRUE(std::isnan(f.online_params[1].forgetting));
    const auto& grid = o.fit.prior_strengths;
    EXPECT_NE(std::find(grid.begin(), grid.end(), f.online_params[2].prior_strength), grid.end());
  }
  // Per file (session 16's folds): one fold per val file.
  NestedSelectionOptions by_file = o;
  by_file.by_file = true;
  by_file.online_params_per_fold = false;
  const auto file_folds = nestedSelectionFolds(by_file);
  EXPECT_EQ(file_folds.size(), val_scenes.size());
  for (const auto& f : file_folds) EXPECT_EQ(val_scenes.count(f.held_out), 1u) << f.held_out;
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

TEST(CalibrateOgsm, ChoosesItsPriorOnWalksThatHoldOutWholeScenes) {
  // The deployed online scale mixture's prior strength and forgetting are chosen as the nested
  // selection scores them: each benchmark scene of the val part held out in turn (hotel's split:
  // eth, univ, zara1, zara2), not each file (a held-out zara01 whose prior saw zara02).
  COVNAV_REQUIRE_SHARED_DATA(data);
  COVNAV_REQUIRE_FILE(std::string(COVNAV_TEST_MODELS_DIR) + "/cv_gsm_hotel.json");
  const fs::path models =
      fs::temp_directory_path() / ("covnav_calibrate_ogsm_" + std::to_string(::getpid()));
  fs::remove_all(models);
  fs::create_directories(models);
  for (const char* f : {"cv_hotel.json", "cv_gsm_hotel.json"})
    fs::copy_file(fs::path(COVNAV_TEST_MODELS_DIR) / f, models / f);
  CalibrateOptions o;
  o.method = "ogsm";
  o.base = "cv";
  o.model_set = "hotel";
  o.data_root = data;
  o.models_dir = models.string();
  o.prior_strengths = {3, 30};
  o.forgettings = {0.98};
  o.progress = false;
  EXPECT_EQ(o.held_out, "scene");  // the default
  const auto read = [&](const CalibrateOptions& opt) {
    const auto rep = calibrate(opt);
    std::ifstream in(rep.model_path);
    return nlohmann::json::parse(in);
  };
  const auto by_scene = read(o);
  EXPECT_EQ(by_scene["report"]["held_out_unit"], "scene");
  std::set<std::string> scenes;
  for (const auto& s : by_scene["report"]["held_out_scenes"]) scenes.insert(s.get<std::string>());
  EXPECT_EQ(scenes, (std::set<std::string>{"eth", "univ", "zara1", "zara2"}));
  const double lambda = by_scene["prior_strength"].get<double>();
  EXPECT_TRUE(lambda == 3.0 || lambda == 30.0) << lambda;
  EXPECT_EQ(by_scene["forgetting"].get<double>(), 0.98);
  o.held_out = "file";
  const auto by_file = read(o);
  EXPECT_EQ(by_file["report"]["held_out_unit"], "file");
  std::set<std::string> files;
  for (const auto& s : by_file["report"]["held_out_scenes"]) files.insert(s.get<std::string>());
  EXPECT_EQ(files.size(), 7u);  // every val file, crowds_zara03 and uni_examples among them
  EXPECT_EQ(files.count("students001_val"), 1u);
  o.held_out = "split";
  EXPECT_NE(o.validate().find("held_out must be file or scene"), std::string::npos);
  fs::remove_all(models);
}
