// Contract tests run over every registered predictor: later predictors are covered by
// registering them.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <tuple>

#include "common/test_data.h"
#include "covnav/core/error.h"
#include "covnav/prediction/dataset.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/synthetic_walkers.h"

using namespace covnav::prediction;

namespace {

// Ten walkers on curved, noisy paths over 40 frames, some arriving late and some leaving early
// (prediction::syntheticRecording).
RecordedScene syntheticScene(unsigned seed) {
  SyntheticWalkersOptions o;
  o.agents = 10;
  o.seed = seed;
  return syntheticRecording(o, 40);
}

/// Every predictor is built from the committed models of one split, as evaluate builds them (a
/// learned baseline whose eth model is not committed yet from its tiny model, see
/// modelsWithFallbacks: the contract is the architecture's).
PredictorConfig committedModels() {
  PredictorConfig config;
  config.models_dir = covnav::test::modelsWithFallbacks(
      COVNAV_TEST_MODELS_DIR, std::string(COVNAV_TEST_SOURCE_DIR) + "/golden/models");
  config.model_set = "eth";
  return config;
}

bool samePrediction(const std::vector<covnav::core::PredictedTrajectory>& a,
                    const std::vector<covnav::core::PredictedTrajectory>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].agent_id != b[i].agent_id || a[i].steps.size() != b[i].steps.size()) return false;
    for (std::size_t k = 0; k < a[i].steps.size(); ++k) {
      const auto& ca = a[i].steps[k].components();
      const auto& cb = b[i].steps[k].components();
      if (ca.size() != cb.size()) return false;
      for (std::size_t c = 0; c < ca.size(); ++c) {
        if (ca[c].weight != cb[c].weight || ca[c].gaussian.mean() != cb[c].gaussian.mean() ||
            ca[c].gaussian.cov() != cb[c].gaussian.cov()) {
          return false;
        }
      }
    }
  }
  return true;
}

}  // namespace

TEST(PredictorContract, NoRegisteredPredictorSeesTheFuture) {
  const auto ctx = committedModels();
  const RecordedScene rec = syntheticScene(1);
  // The same recording with every position after each window's t0 moved at random, an agent
  // added that appears only after t0, and the samples after t0 of a non-target agent removed.
  const auto windows = buildWindows(rec);
  ASSERT_GT(windows.size(), 3u);
  auto& registry = PredictorRegistry::instance();
  int checked = 0, removals = 0;
  for (const auto& name : registry.names()) {
    if (registry.entry(name).oracle) continue;
    auto predictor = registry.create(name, ctx);
    ASSERT_FALSE(isOracle(*predictor)) << name;
    for (std::size_t wi = 0; wi < windows.size(); wi += 3) {
      const double t0 = windows[wi].observation.t0_s;
      RecordedScene moved = rec;
      std::mt19937 rng(wi);
      std::normal_distribution<double> z(0.0, 2.0);
      for (auto& a : moved.scene.agents) {
        for (std::size_t k = 0; k < a.size(); ++k) {
          if (a.t_s[k] > t0 + 1e-9) a.p_world[k] += Eigen::Vector2d(z(rng), z(rng));
        }
      }
      covnav::core::AgentTrack newcomer;
      newcomer.id = 1000;
      for (int k = 1; k <= 12; ++k) newcomer.append(t0 + 0.4 * k, {z(rng), z(rng)});
      moved.scene.agents.push_back(newcomer);
      const auto& w = windows[wi];
      int removed = -1;
      for (std::size_t i = 0; i < w.observation.agents.size(); ++i) {
        if (std::find(w.targets.begin(), w.targets.end(), i) != w.targets.end()) continue;
        removed = w.observation.agents[i].id;
        break;
      }
      for (auto& a : moved.scene.agents) {
        if (a.id == removed) a = a.until(t0);
      }
      removals += removed >= 0;
      const auto moved_windows = buildWindows(moved);
      const auto it =
          std::find_if(moved_windows.begin(), moved_windows.end(),
                       [&](const Window& w) { return w.first_frame == windows[wi].first_frame; });
      ASSERT_NE(it, moved_windows.end());
      // The observation is unchanged; the predictor must not see the difference after t0.
      ASSERT_EQ(it->observation.agents.size(), w.observation.agents.size());
      const auto a = predictWindow(*predictor, windows[wi]);
      const auto b = predictWindow(*predictor, *it);
      EXPECT_TRUE(samePrediction(a, b)) << name << " changed its output when the future moved";
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  EXPECT_GT(removals, 0) << "no window had a non-target agent to remove samples from";
}

TEST(PredictorContract, PredictManyGivesEveryScenesPredictionBitForBit) {
  // Predictor::predictMany() (the batched entry point evaluate uses): scenes of different sizes,
  // an empty one among them, give exactly what predict() gives scene by scene.
  const auto ctx = committedModels();
  std::vector<Observation> scenes;
  for (unsigned seed : {1u, 2u}) {
    const auto windows = buildWindows(syntheticScene(seed));
    for (std::size_t wi = 0; wi < windows.size(); wi += 4)
      scenes.push_back(windows[wi].observation);
  }
  ASSERT_GT(scenes.size(), 4u);
  Observation empty = scenes.front();
  empty.agents.clear();
  scenes.insert(scenes.begin() + 2, empty);
  auto& registry = PredictorRegistry::instance();
  int checked = 0;
  for (const auto& name : registry.names()) {
    if (registry.entry(name).oracle) continue;
    auto predictor = registry.create(name, ctx);
    const auto many = predictor->predictMany(scenes);
    ASSERT_EQ(many.size(), scenes.size()) << name;
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      EXPECT_TRUE(samePrediction(many[s], predictor->predict(scenes[s])))
          << name << " scene " << s << " differs between predictMany and predict";
    }
    ++checked;
  }
  EXPECT_GT(checked, 5);
}

TEST(PredictorContract, StagesRunAloneAndAtMostOneIsTheRemainder) {
  // Predictor::stages() (`covnav bench predict`): each stage with a call runs on the observation
  // alone after its prepare and answers for every agent; at most one is the remainder.
  const auto ctx = committedModels();
  const auto windows = buildWindows(syntheticScene(1));
  ASSERT_FALSE(windows.empty());
  const Observation& obs = windows.front().observation;
  auto& registry = PredictorRegistry::instance();
  int staged = 0;
  for (const auto& name : registry.names()) {
    if (registry.entry(name).oracle) continue;
    auto predictor = registry.create(name, ctx);
    const auto stages = predictor->stages();
    int remainders = 0;
    for (const auto& s : stages) {
      EXPECT_FALSE(s.name.empty()) << name;
      EXPECT_FALSE(s.description.empty()) << name << " " << s.name;
      if (s.prepare) s.prepare(obs);
      if (s.run) {
        EXPECT_EQ(s.run(obs), obs.agents.size()) << name << " stage " << s.name;
      } else {
        ++remainders;
      }
    }
    EXPECT_LE(remainders, 1) << name;
    staged += !stages.empty();
  }
  // CovarianceNet around sfm_goal: the goal network, the SFM toward given goals, the network.
  std::vector<std::string> covnet;
  for (const auto& s : registry.create("covnet", ctx)->stages()) covnet.push_back(s.name);
  EXPECT_EQ(covnet, (std::vector<std::string>{"goal", "sfm", "covnet"}));
  EXPECT_TRUE(registry.create("cv", ctx)->stages().empty());
  EXPECT_GT(staged, 1);
}

TEST(PredictorContract, OnlinePredictorsReadOnlyRevealedOutcomes) {
  // The online protocol on two synthetic scenes: the true futures of every window whose future
  // ends after T are moved; the predictions of every window with t0 <= T must not change (only
  // futures ending at or before t0 may have been revealed to them), and later ones must (the
  // predictor does adapt to what it is shown, or this test could not fail).
  const auto ctx = committedModels();
  auto windows = buildWindows(syntheticScene(2));
  for (auto w : buildWindows(syntheticScene(3))) {
    w.scene = "synthetic_b";
    windows.push_back(std::move(w));
  }
  ASSERT_GT(windows.size(), 20u);
  double t_min = 1e300, t_max = -1e300;
  for (const auto& w : windows) {
    t_min = std::min(t_min, w.observation.t0_s);
    t_max = std::max(t_max, w.observation.t0_s);
  }
  const double T = 0.5 * (t_min + t_max);
  auto moved = windows;
  std::mt19937 rng(5);
  std::normal_distribution<double> z(0.0, 3.0);
  for (auto& w : moved) {
    if (w.observation.t0_s + w.observation.horizon_steps * w.observation.dt_s <= T + 1e-9) continue;
    for (auto& f : w.future) {
      for (auto& p : f.p_world) p += Eigen::Vector2d(z(rng), z(rng));
    }
  }
  // Revealed step by step (EvaluationOptions::reveal_each_step), each future position after T
  // moves: no prediction at t0 <= T may change.
  auto moved_steps = windows;
  for (auto& w : moved_steps) {
    for (auto& f : w.future) {
      for (std::size_t k = 0; k < f.p_world.size(); ++k) {
        if (f.t_s[k] > T + 1e-9) f.p_world[k] += Eigen::Vector2d(z(rng), z(rng));
      }
    }
  }
  using Key = std::tuple<std::string, std::int64_t, std::size_t>;
  auto run = [&](Predictor& p, const std::vector<Window>& ws, bool each_step = false) {
    std::map<Key, covnav::core::PredictedTrajectory> out;
    EvaluationOptions o;
    o.progress = false;
    o.reveal_each_step = each_step;
    visitPredictions(
        p, ws,
        [&](const Window& w, std::size_t idx, const auto& pred) {
          out.emplace(Key{w.scene, w.first_frame, idx}, pred);
        },
        o);
    return out;
  };
  auto& registry = PredictorRegistry::instance();
  int online = 0;
  std::set<std::string> checked;
  for (const auto& name : registry.names()) {
    if (registry.entry(name).oracle) continue;
    auto predictor = registry.create(name, ctx);
    if (!isOnline(*predictor)) continue;
    ++online;
    checked.insert(name);
    // Predictions at t0 <= T must not change between the two walks; later ones must, somewhere.
    const auto compare = [&](bool each_step, const std::vector<Window>& changed,
                             const std::string& label, const std::string& what) {
      const auto a = run(*predictor, windows, each_step), b = run(*predictor, changed, each_step);
      ASSERT_EQ(a.size(), b.size());
      int later_changed = 0;
      for (const auto& w : windows) {
        for (std::size_t idx : w.targets) {
          const Key key{w.scene, w.first_frame, idx};
          const bool same = samePrediction({a.at(key)}, {b.at(key)});
          if (w.observation.t0_s <= T + 1e-9) {
            EXPECT_TRUE(same) << label << ": window at t0 " << w.observation.t0_s
                              << " changed although only " << what << " after " << T << " moved";
          } else {
            later_changed += !same;
          }
        }
      }
      EXPECT_GT(later_changed, 0) << label << " never adapted to the revealed outcomes";
    };
    compare(false, moved, name, "futures ending");
    compare(true, moved_steps, name + " (each step)", "positions");
    // Offline scoring of an online predictor is refused.
    EXPECT_THROW(scoreWindows(static_cast<const Predictor&>(*predictor), windows), covnav::Error);
  }
  EXPECT_GT(online, 0) << "no online predictor registered";
  // Every online updater is among them: ACI, the SQUAREM-window ogsm and the incremental igsm.
  for (const char* name :
       {"cv_aci", "covnet_aci", "cv_ogsm", "covnet_ogsm", "cv_igsm", "covnet_igsm"}) {
    EXPECT_EQ(checked.count(name), 1u) << name << " was not checked";
  }
}

TEST(PredictorContract, EveryPredictorHandlesShortTracksAndKeepsTheContract) {
  const auto ctx = committedModels();
  Observation obs;
  obs.t0_s = 2.8;
  covnav::core::AgentTrack one, two, full;
  one.id = 7;
  one.append(2.8, {1, 1});
  two.id = 8;
  two.append(2.4, {0, 0});
  two.append(2.8, {0.5, 0.1});
  full.id = 9;
  for (int k = 0; k < 8; ++k) full.append(0.4 * k, {0.5 * k, 2.0});
  obs.agents = {one, two, full};
  Window w;
  w.observation = obs;
  w.future.resize(3);
  for (std::size_t i = 0; i < 3; ++i) w.future[i].id = obs.agents[i].id;
  auto& registry = PredictorRegistry::instance();
  for (const auto& name : registry.names()) {
    if (registry.entry(name).oracle) continue;
    auto predictor = registry.create(name, ctx);
    const auto pred = predictWindow(*predictor, w);  // throws on a broken contract
    ASSERT_EQ(pred.size(), 3u) << name;
    for (const auto& p : pred) {
      for (const auto& step : p.steps) {
        EXPECT_TRUE(step.top().mean().allFinite()) << name;
        EXPECT_TRUE(step.top().cov().allFinite()) << name;
      }
    }
  }
}

TEST(PredictorContract, ObservationsReachingIntoTheFutureAreRejected) {
  const auto ctx = committedModels();
  auto predictor = PredictorRegistry::instance().create("cv", ctx);
  Window w;
  w.observation.t0_s = 1.0;
  covnav::core::AgentTrack t;
  t.id = 1;
  t.append(0.6, {0, 0});
  t.append(1.4, {1, 0});  // after t0
  w.observation.agents = {t};
  w.future.resize(1);
  EXPECT_THROW(predictWindow(*predictor, w), covnav::Error);
}

TEST(PredictorRegistry, UnknownNameListsTheKnownOnes) {
  try {
    PredictorRegistry::instance().create("nope", committedModels());
    FAIL() << "no exception";
  } catch (const covnav::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cv"), std::string::npos);
  }
}
