// The transformer goal predictor and the model-file format, on a tiny synthetic data set (no
// shared data, a few seconds of training).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "common/test_data.h"
#include "covnav/core/error.h"
#include "covnav/prediction/goal_predictor.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/training.h"

namespace fs = std::filesystem;
using covnav::test::errorOf;
using namespace covnav::prediction;

namespace {

void writeFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// Groups of walkers crossing a plaza; the same generator for train, val and test.
std::string plaza(unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<covnav::test::Walker> w;
  for (int i = 0; i < 40; ++i) {
    const double a = z(rng);
    w.push_back(
        {i, {z(rng) * 4, z(rng) * 4}, {std::cos(a) * 1.2, std::sin(a) * 1.2}, 10 * (i % 8), 24});
  }
  return covnav::test::walkersToText(w);
}

struct TinyData {
  fs::path root, models;
  TinyData() {
    root = fs::temp_directory_path() / ("covnav_goal_" + std::to_string(getpid()));
    models = root / "models";
    writeFile(root / "eth" / "train" / "a.txt", plaza(1));
    writeFile(root / "eth" / "train" / "b.txt", plaza(2));
    writeFile(root / "eth" / "val" / "a.txt", plaza(3));
    writeFile(root / "eth" / "test" / "a.txt", plaza(4));
  }
  ~TinyData() { fs::remove_all(root); }
  TrainReport train(const fs::path& models_dir, unsigned seed = 3) const {
    TrainOptions o;
    o.model = "goal";
    o.split = "eth";
    o.data_root = root.string();
    o.models_dir = models_dir.string();
    o.epochs = 2;
    o.seed = seed;
    o.progress = false;
    o.command = "test";
    return trainModel(o);
  }
};

Observation sampleObservation() {
  Observation obs;
  obs.t0_s = 2.8;
  for (int id = 0; id < 3; ++id) {
    covnav::core::AgentTrack t;
    t.id = id;
    for (int k = 6 - 3 * id; k < 8; ++k) {  // 2, 5 and 8 observed samples
      if (k < 0) continue;
      t.append(0.4 * k, {0.5 * k + id, 0.1 * k});
    }
    obs.agents.push_back(t);
  }
  return obs;
}

}  // namespace

TEST(GoalModel, TrainsSavesLoadsAndIsDeterministic) {
  TinyData d;
  const auto rep = d.train(d.models);
  EXPECT_TRUE(fs::exists(rep.model_path));
  EXPECT_GT(rep.best_val, 0.0);
  const auto meta = readModelMetadata(rep.model_path, "goal", "eth");
  EXPECT_NE(meta.find("\"pos_scale_m\""), std::string::npos);
  EXPECT_NE(meta.find("\"command\":\"test\""), std::string::npos);
  PredictorConfig ctx{d.models.string(), "eth", {}};
  const auto goal = createGoalPredictor("transformer", ctx);
  const auto obs = sampleObservation();
  const auto g1 = goal->predictGoals(obs);
  ASSERT_EQ(g1.size(), obs.agents.size());
  for (const auto& g : g1) EXPECT_TRUE(g.allFinite());
  // The same seed trains the same network.
  const auto rep2 = d.train(d.root / "models2");
  PredictorConfig ctx2{(d.root / "models2").string(), "eth", {}};
  const auto g2 = createGoalPredictor("transformer", ctx2)->predictGoals(obs);
  for (std::size_t i = 0; i < g1.size(); ++i) EXPECT_LT((g1[i] - g2[i]).norm(), 1e-6);
  EXPECT_DOUBLE_EQ(rep.best_val, rep2.best_val);
}

TEST(GoalModel, ResumeContinuesFromTheCheckpoint) {
  TinyData d;
  TrainOptions o;
  o.model = "goal";
  o.split = "eth";
  o.data_root = d.root.string();
  o.models_dir = d.models.string();
  o.epochs = 1;
  o.seed = 3;
  o.progress = false;
  trainModel(o);
  o.epochs = 2;
  o.resume = true;
  const auto resumed = trainModel(o);
  EXPECT_TRUE(resumed.resumed);
  EXPECT_EQ(resumed.epochs_run, 2);
  // Two epochs in one go reach the same weights as one epoch plus one resumed epoch.
  const auto straight = d.train(d.root / "straight");
  EXPECT_NEAR(resumed.best_val, straight.best_val, 1e-6);
}

TEST(GoalModel, BadModelFilesGiveClearErrors) {
  TinyData d;
  const auto rep = d.train(d.models);
  PredictorConfig ctx{(d.root / "bad").string(), "eth", {}};
  const fs::path bad = d.root / "bad" / "goal_eth.pt";
  fs::create_directories(bad.parent_path());
  // Missing.
  EXPECT_NE(errorOf([&] { createGoalPredictor("transformer", ctx); }).find("not found"),
            std::string::npos);
  // Truncated.
  {
    std::ifstream in(rep.model_path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(bad, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  auto msg = errorOf([&] { createGoalPredictor("transformer", ctx); });
  EXPECT_NE(msg.find(bad.string()), std::string::npos) << msg;
  // Foreign (a text file).
  std::ofstream(bad, std::ios::trunc) << "frame ped x y\n";
  msg = errorOf([&] { createGoalPredictor("transformer", ctx); });
  EXPECT_NE(msg.find("not a readable covnav model file"), std::string::npos) << msg;
  // Another split's model.
  fs::copy_file(rep.model_path, bad, fs::copy_options::overwrite_existing);
  auto ctx_hotel = ctx;
  ctx_hotel.model_set = "hotel";
  fs::copy_file(rep.model_path, d.root / "bad" / "goal_hotel.pt");
  msg = errorOf([&] { createGoalPredictor("transformer", ctx_hotel); });
  EXPECT_NE(msg.find("trained for split 'eth'"), std::string::npos) << msg;
  // Another model's name, and a torch archive without covnav metadata (a checkpoint).
  msg = errorOf([&] { readModelMetadata(rep.model_path, "covnet"); });
  EXPECT_NE(msg.find("holds model 'goal'"), std::string::npos) << msg;
  const fs::path ckpt = d.models / "checkpoints" / "goal_eth.ckpt";
  ASSERT_TRUE(fs::exists(ckpt));
  msg = errorOf([&] { readModelMetadata(ckpt.string(), "goal"); });
  EXPECT_NE(msg.find("no covnav metadata"), std::string::npos) << msg;
}

TEST(Training, OneTableListsEveryTrainerAndChecksTheSfmGoals) {
  std::vector<std::string> names;
  for (const auto& t : trainers()) {
    names.push_back(t.model);
    EXPECT_FALSE(t.description.empty()) << t.model;
  }
  for (const char* m : {"goal", "covnet", "covnet_cv", "covnet_mix", "cv", "linear", "sfm",
                        "social_lstm", "trajectron"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), m), names.end()) << m;
  }
  TrainOptions o;
  o.model = "sfm";
  o.split = "eth";
  o.models_dir = "/tmp";
  EXPECT_EQ(o.validate(), "");
  o.goals = "oracle";
  EXPECT_NE(o.validate().find("goals"), std::string::npos);
  o.model = "nomodel";
  EXPECT_NE(o.validate().find("unknown model 'nomodel'"), std::string::npos);
  EXPECT_THROW(trainModel(o), covnav::Error);
}
