// The deployment door: predictors built from model files and options alone (makePredictor), the
// cv/linear model files, and the resolver of the models folder.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "common/test_data.h"
#include "covnav/core/error.h"
#include "covnav/prediction/calibration.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/folders.h"
#include "covnav/prediction/kinematic_model.h"
#include "covnav/prediction/predictor_errors.h"
#include "covnav/prediction/predictor_registry.h"

using namespace covnav::prediction;
namespace fs = std::filesystem;
using covnav::test::errorOf;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    path =
        fs::temp_directory_path() / ("covnav_deploy_" + std::to_string(std::random_device{}()) +
                                     "_" + std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

/// Windows of walkers whose heading noise differs along and across the heading.
std::vector<Window> noisyWindows(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<Window> out;
  for (int w = 0; w < 40; ++w) {
    Window win;
    win.observation.t0_s = 2.8;
    for (int a = 0; a < 3; ++a) {
      covnav::core::AgentTrack obs, fut;
      obs.id = fut.id = a;
      Eigen::Vector2d p(z(rng), z(rng)), v(1.2 + 0.1 * z(rng), 0.0);
      for (int k = 0; k < 20; ++k) {
        const double t = 0.4 * k;
        (k < 8 ? obs : fut).append(t, p);
        v += Eigen::Vector2d(0.06 * z(rng), 0.02 * z(rng));
        p += 0.4 * v;
      }
      win.observation.agents.push_back(obs);
      win.future.push_back(fut);
      win.targets.push_back(static_cast<std::size_t>(a));
    }
    out.push_back(std::move(win));
  }
  return out;
}

}  // namespace

TEST(KinematicModel, SavedFitLoadsBitForBitAndPredictsLikeTheFit) {
  TempDir dir;
  const auto windows = noisyWindows(3);
  for (auto mean : {KinematicMean::kConstantVelocity, KinematicMean::kLinearFit}) {
    KinematicModel m = fitKinematicModel(mean, "eth", windows);
    EXPECT_TRUE(m.fit.converged);
    EXPECT_GT(m.fit.samples, 0u);
    // The fit found the anisotropy of the synthetic walkers (they walk along x with more
    // velocity noise along the heading): the predicted spread at 4.8 s is wider along x.
    const auto last = KinematicPredictor(m.options).predict(windows[0].observation)[0].steps.back();
    EXPECT_GT(last.top().cov()(0, 0), 1.5 * last.top().cov()(1, 1));
    const std::string path = kinematicModelPath(dir.path.string(), mean, "eth");
    saveKinematicModel(m, path);
    const KinematicModel back = loadKinematicModel(path, mean, "eth");
    EXPECT_EQ(back.options.growth.obs_noise_long_m, m.options.growth.obs_noise_long_m);
    EXPECT_EQ(back.options.growth.accel_psd_lat, m.options.growth.accel_psd_lat);
    EXPECT_EQ(back.options.growth.vel_noise_per_speed_long,
              m.options.growth.vel_noise_per_speed_long);
    EXPECT_EQ(back.fit.samples, m.fit.samples);
    // The registered predictor built from the file alone gives the fitted predictor's output.
    const auto from_file =
        makePredictor(kinematicModelName(mean), dir.path.string(), "eth", PredictorOptions{});
    const KinematicPredictor direct(m.options);
    const auto a = from_file->predict(windows[0].observation);
    const auto b = direct.predict(windows[0].observation);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (std::size_t k = 0; k < a[i].steps.size(); ++k) {
        EXPECT_EQ(a[i].steps[k].top().cov(), b[i].steps[k].top().cov());
        EXPECT_EQ(a[i].steps[k].top().mean(), b[i].steps[k].top().mean());
      }
    }
  }
}

TEST(KinematicModel, BadFilesGiveErrorsThatSayHowToRegenerate) {
  TempDir dir;
  const std::string d = dir.path.string();
  const std::string path = kinematicModelPath(d, KinematicMean::kConstantVelocity, "eth");
  std::string msg = errorOf([&] { makePredictor("cv", d, "eth"); });
  EXPECT_NE(msg.find("not found"), std::string::npos) << msg;
  EXPECT_NE(msg.find("covnav train cv --split eth"), std::string::npos) << msg;
  std::ofstream(path) << "{\"format\": \"covnav-kinematic\", \"format_";
  msg = errorOf([&] { makePredictor("cv", d, "eth"); });
  EXPECT_NE(msg.find("not a valid cv model file"), std::string::npos) << msg;
  // A linear file under the cv name, and a file of another set.
  KinematicModel lin = fitKinematicModel(KinematicMean::kLinearFit, "eth", noisyWindows(4));
  saveKinematicModel(lin, path);
  msg = errorOf([&] { makePredictor("cv", d, "eth"); });
  EXPECT_NE(msg.find("holds model 'linear'"), std::string::npos) << msg;
  saveKinematicModel(lin, kinematicModelPath(d, KinematicMean::kLinearFit, "hotel"));
  msg = errorOf([&] { makePredictor("linear", d, "hotel"); });
  EXPECT_NE(msg.find("fitted on 'eth', expected 'hotel'"), std::string::npos) << msg;
}

TEST(MakePredictor, BuildsEveryPredictorFromTheCommittedModelsWithoutDataOrOutput) {
  // No data folder anywhere: a factory that reached for the dataset would throw.
  const char* old = std::getenv("COVNAV_DATA");
  const std::string saved = old ? old : "";
  setenv("COVNAV_DATA", "/nonexistent/covnav-data", 1);
  auto& registry = PredictorRegistry::instance();
  int built = 0;
  for (const auto& name : registry.names()) {
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    // (A learned baseline whose all5 model is not committed yet is built from its tiny model.)
    const auto p = makePredictor(
        name,
        covnav::test::modelsWithFallbacks(COVNAV_TEST_MODELS_DIR,
                                          std::string(COVNAV_TEST_SOURCE_DIR) + "/golden/models"),
        "all5");
    const std::string out = testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(out + err, "") << name << " printed while being built";
    EXPECT_EQ(p->name(), name);
    // The registry's oracle flag (what tables mark) is what the predictor is.
    EXPECT_EQ(registry.entry(name).oracle, isOracle(*p)) << name;
    ++built;
  }
  EXPECT_GE(built, 10);
  if (old) {
    setenv("COVNAV_DATA", saved.c_str(), 1);
  } else {
    unsetenv("COVNAV_DATA");
  }
}

// A walker seen once has no velocity. CovarianceNet, trained on full histories, predicted it
// standing with a tight spread (its truth within 3 sigma at steps 1-3 in about 10 % of the ETH/UCY
// test cases); the CovarianceNet family now gives it at least the variance of an unknown
// velocity, (1 m/s x h)^2 per axis, as cv does, and leaves a walker with a history as it was.
TEST(MakePredictor, AWalkerSeenOnceGetsTheSpreadOfAnUnknownVelocity) {
  Observation obs;
  obs.t0_s = 2.8;
  covnav::core::AgentTrack walker, once;
  walker.id = 1;
  for (int k = 0; k < 8; ++k) walker.append(0.4 * k, Eigen::Vector2d(1.2 * 0.4 * k, 0.0));
  once.id = 2;
  once.append(2.8, Eigen::Vector2d(3.0, 4.0));
  obs.agents = {walker, once};
  // A mixture's variance along x.
  const auto var_x = [](const covnav::core::GaussianMixture2& m) {
    double mean = 0.0, var = 0.0;
    for (const auto& c : m.components()) mean += c.weight * c.gaussian.mean().x();
    for (const auto& c : m.components())
      var += c.weight * (c.gaussian.cov()(0, 0) + std::pow(c.gaussian.mean().x() - mean, 2.0));
    return var;
  };
  for (const std::string name : {"covnet", "covnet_gsm", "covnet_igsm"}) {
    const auto p = makePredictor(name, COVNAV_TEST_MODELS_DIR, "all5");
    const auto preds = p->predict(obs);
    ASSERT_EQ(preds.size(), 2u) << name;
    ASSERT_EQ(preds[1].agent_id, 2) << name;
    for (int k = 0; k < obs.horizon_steps; ++k) {
      const double h = 0.4 * (k + 1);
      const auto i = static_cast<std::size_t>(k);
      EXPECT_GE(var_x(preds[1].steps[i]), 0.5 * h * h) << name << " step " << k + 1;
      // The walker with a history keeps the network's own, far smaller, spread.
      EXPECT_LT(var_x(preds[0].steps[i]), 0.5 * h * h) << name << " step " << k + 1;
    }
  }
}

TEST(MakePredictor, RejectsUnknownSetsAndOptions) {
  EXPECT_NE(errorOf([] {
              makePredictor("cv", COVNAV_TEST_MODELS_DIR, "mars");
            }).find("unknown model set 'mars'"),
            std::string::npos);
  PredictorOptions o;
  o.network_backend = "cuda";
  EXPECT_NE(errorOf([&] {
              makePredictor("covnet", COVNAV_TEST_MODELS_DIR, "all5", o);
            }).find("network_backend"),
            std::string::npos);
  o = {};
  o.samples = -1;
  EXPECT_FALSE(o.validate().empty());
  EXPECT_NE(errorOf([] { makePredictor("nope"); }).find("unknown predictor 'nope'"),
            std::string::npos);
  // A typed error, so that a caller (the CLI) can tell a bad name from a bad model file.
  try {
    makePredictor("nope");
    ADD_FAILURE() << "no error for an unknown predictor";
  } catch (const UnknownPredictorError& e) {
    EXPECT_EQ(e.name(), "nope");
    EXPECT_EQ(e.known(), PredictorRegistry::instance().names());
  }
}

TEST(MakePredictor, OptionsReachThePredictor) {
  // covnet_k with 1 sample differs from its default of 20 samples.
  PredictorOptions one;
  one.samples = 1;
  const auto k1 = makePredictor("covnet_k", COVNAV_TEST_MODELS_DIR, "all5", one);
  const auto k20 = makePredictor("covnet_k", COVNAV_TEST_MODELS_DIR, "all5");
  const auto w = noisyWindows(5).front();
  const auto a = k1->predict(w.observation), b = k20->predict(w.observation);
  EXPECT_NE(a[0].steps.back().top().cov(), b[0].steps.back().top().cov());
  // A conformal set at 80 % is smaller than at the file's 98.89 %; below 1 / (n + 1) it is refused.
  PredictorOptions wide;
  wide.alpha = 0.2;
  const auto c20 = makePredictor("covnet_conf", COVNAV_TEST_MODELS_DIR, "all5", wide);
  const auto c = makePredictor("covnet_conf", COVNAV_TEST_MODELS_DIR, "all5");
  EXPECT_LT(c20->predict(w.observation)[0].steps.back().top().cov().determinant(),
            c->predict(w.observation)[0].steps.back().top().cov().determinant());
  PredictorOptions tiny;
  tiny.alpha = 1e-4;
  EXPECT_NE(errorOf([&] {
              makePredictor("covnet_conf", COVNAV_TEST_MODELS_DIR, "all5", tiny);
            }).find("below the smallest"),
            std::string::npos);
  // The recommended predictor predicts as the one it names.
  const auto rec = makePredictor("recommended", COVNAV_TEST_MODELS_DIR, "all5");
  const auto named = makePredictor(kRecommendedPredictor, COVNAV_TEST_MODELS_DIR, "all5");
  EXPECT_EQ(rec->predict(w.observation)[0].steps.back().top().cov(),
            named->predict(w.observation)[0].steps.back().top().cov());
}

TEST(Folders, ModelsFolderPrecedence) {
  EXPECT_EQ(resolveModelsDir("/some/where"), "/some/where");
  const char* old = std::getenv("COVNAV_MODELS");
  const std::string saved = old ? old : "";
  setenv("COVNAV_MODELS", "/from/env", 1);
  EXPECT_EQ(resolveModelsDir(""), "/from/env");
  unsetenv("COVNAV_MODELS");
  // In the build tree there is no share/covnav/models beside the library: the source models/.
  EXPECT_EQ(fs::weakly_canonical(resolveModelsDir("")),
            fs::weakly_canonical(COVNAV_TEST_MODELS_DIR));
  if (old) setenv("COVNAV_MODELS", saved.c_str(), 1);
}

TEST(Folders, ScenariosFolderPrecedence) {
  EXPECT_EQ(resolveScenariosDir("/some/where"), "/some/where");
  const char* old = std::getenv("COVNAV_SCENARIOS");
  const std::string saved = old ? old : "";
  setenv("COVNAV_SCENARIOS", "/from/env", 1);
  EXPECT_EQ(resolveScenariosDir(""), "/from/env");
  unsetenv("COVNAV_SCENARIOS");
  // In the build tree: the source tree's scenarios/data (the installed layout is checked by
  // install.DownstreamFindPackage).
  const fs::path dir = resolveScenariosDir("");
  EXPECT_EQ(fs::weakly_canonical(dir),
            fs::weakly_canonical(fs::path(COVNAV_TEST_MODELS_DIR) / ".." / "scenarios" / "data"));
  EXPECT_TRUE(fs::is_regular_file(dir / "closed_loop" / "crossing.yaml"));
  if (old) setenv("COVNAV_SCENARIOS", saved.c_str(), 1);
}

TEST(Folders, DataFolderErrorSpeaksOfTheLibrary) {
  const std::string msg = errorOf([] { resolveDataRoot("/nonexistent/covnav-data"); });
  EXPECT_NE(msg.find("set the data folder"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("--data"), std::string::npos) << "a CLI flag in a library error: " << msg;
  EXPECT_TRUE(isModelSetName("all5"));
  EXPECT_TRUE(isModelSetName("zara2"));
  EXPECT_FALSE(isModelSetName("all"));
}

// The registry's model-file lists (what `covnav predictors` prints) are exact: every predictor
// builds from a folder holding only its listed files, and fails naming the file when one of its
// own files is missing.
TEST(PredictorRegistry, ModelFileListsAreCompleteAndNeeded) {
  const fs::path all = covnav::test::modelsWithFallbacks(
      COVNAV_TEST_MODELS_DIR, std::string(COVNAV_TEST_SOURCE_DIR) + "/golden/models");
  auto& registry = PredictorRegistry::instance();
  auto concrete = [](std::string f) { return f.replace(f.find("<set>"), 5, "all5"); };
  EXPECT_EQ(
      registry.modelFiles("covnet"),
      (std::vector<std::string>{"covnet_<set>.pt", "sfm_transformer_<set>.json", "goal_<set>.pt"}));
  EXPECT_EQ(registry.modelFiles("cv_aci"),
            (std::vector<std::string>{"cv_aci_<set>.json", "cv_gsm_<set>.json", "cv_<set>.json"}));
  int checked = 0;
  for (const auto& name : registry.names()) {
    const auto files = registry.modelFiles(name);
    bool all_present = true;
    for (const auto& f : files) {
      ASSERT_NE(f.find("<set>"), std::string::npos) << name << ": " << f;
      all_present = all_present && fs::exists(all / concrete(f));
    }
    if (!all_present) continue;  // a model set not committed (the ogsm files have no all5 yet)
    ++checked;
    TempDir only;
    for (const auto& f : files) fs::create_symlink(all / concrete(f), only.path / concrete(f));
    EXPECT_EQ(errorOf([&] { makePredictor(name, only.path.string(), "all5"); }), "")
        << name << " needs a file its list lacks";
    for (const auto& own : registry.entry(name).model_files) {
      fs::remove(only.path / concrete(own));
      EXPECT_NE(
          errorOf([&] { makePredictor(name, only.path.string(), "all5"); }).find(concrete(own)),
          std::string::npos)
          << name << " built without " << own;
      fs::create_symlink(all / concrete(own), only.path / concrete(own));
    }
  }
  EXPECT_GE(checked, 20);
}

// A model file copied under another variant's name is refused, naming the file and the field.
TEST(PredictorRegistry, CovarianceNetMetadataMustMatchTheFileName) {
  const fs::path models = COVNAV_TEST_MODELS_DIR;
  COVNAV_REQUIRE_FILE((models / "covnet_cv_all5.pt").string());
  TempDir dir;
  for (const auto& f : PredictorRegistry::instance().modelFiles("covnet")) {
    const std::string name = std::string(f).replace(f.find("<set>"), 5, "all5");
    fs::create_symlink(models / name, dir.path / name);
  }
  fs::remove(dir.path / "covnet_all5.pt");
  fs::copy_file(models / "covnet_cv_all5.pt", dir.path / "covnet_all5.pt");
  const std::string e = errorOf([&] { makePredictor("covnet", dir.path.string(), "all5"); });
  EXPECT_NE(e.find("covnet_all5.pt: metadata field 'variant' is 'covnet_cv'"), std::string::npos)
      << e;
}
