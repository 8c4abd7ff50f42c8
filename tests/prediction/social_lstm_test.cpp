// Social-LSTM's network: social pooling against a hand computation, forward shapes, save/load,
// the Eigen inference path against libtorch (mean and sampled rollouts, both predictors), and
// the golden outputs of the tiny checked-in model tests/golden/models/social_lstm_eth.pt on a
// fixed scene. Includes the private network headers (as Ceres' internal tests do).
//
// Regenerate the tiny model and its outputs after an intended change (and say why in the commit):
//   COVNAV_UPDATE_GOLDEN=1 build/bin/covnav_network_tests --gtest_filter='SocialLstm.Golden*'
#include <gtest/gtest.h>
#include <unistd.h>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "common/test_data.h"
#include "covnav/core/atomic_file.h"
#include "networks/eigen_social_lstm.h"
#include "networks/learned_baselines.h"
#include "networks/social_lstm_model.h"
#include "nn_test_samples.h"

using namespace covnav::prediction;
using namespace covnav::prediction::detail;
namespace fs = std::filesystem;

namespace {

constexpr double kRtol = 1e-5;
constexpr double kAtol = 1e-6;

SocialLstmConfig tinyConfig() {
  SocialLstmConfig c;
  c.embed = 8;
  c.hidden = 8;
  c.grid = 4;
  c.cell_m = 1.0;
  c.step_scale_m = 0.45;
  return c;
}

void scaleParameters(torch::nn::Module& m, double gain) {
  torch::NoGradGuard ng;
  for (auto& p : m.parameters()) p.mul_(gain);
}

EigenSocialLstm eigenOf(SocialLstm& net) {
  EigenSocialLstm::Options o;
  o.obs_len = net->cfg.obs_len;
  o.grid = net->cfg.grid;
  o.cell_m = net->cfg.cell_m;
  o.step_scale_m = net->cfg.step_scale_m;
  o.sigma_floor_m = net->cfg.sigma_floor_m;
  return EigenSocialLstm(namedWeights(*net), o);
}

/// |a - b| <= atol + rtol |b| elementwise; a [P, C] column-major, b [C, P] as a tensor.
void expectClose(const Eigen::ArrayXXf& a, const torch::Tensor& b, const char* what) {
  const auto t = b.reshape({-1, a.rows()}).contiguous();
  ASSERT_EQ(t.size(0), a.cols()) << what;
  const auto acc = t.accessor<float, 2>();
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    for (Eigen::Index k = 0; k < a.rows(); ++k) {
      EXPECT_LE(std::abs(a(k, c) - acc[c][k]), kAtol + kRtol * std::abs(acc[c][k]))
          << what << " column " << c << " step " << k;
    }
  }
}

std::string saveTemp(SocialLstm& net, const std::string& split, const fs::path& dir) {
  const std::string path = baselineModelPath(dir.string(), kSocialLstmModelName, split);
  saveModelFile(path,
                {{"format_version", kModelFormatVersion},
                 {"model", kSocialLstmModelName},
                 {"split", split},
                 {"config", nlohmann::json(net->cfg)}},
                *net);
  return path;
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("covnav_social_lstm_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST(SocialLstm, PoolingSumsNeighbourStatesPerGridCell) {
  SocialLstm net(tinyConfig());
  const int64_t H = 8, G = 4;
  // One scene, four agents; agent 3 is inactive.
  const auto x = torch::tensor({0.0f, 0.0f, 0.5f, 0.5f, -2.0f, 0.2f, 0.4f, 0.4f}).view({1, 4, 2});
  const auto active = torch::tensor({true, true, true, false}).view({1, 4});
  const auto h = torch::randn({4, H});
  const auto pooled = net->pool(h, x, active).view({4, G * G, H});
  // Independent computation: cell (floor(dx + 2), floor(dy + 2)) of the 4 x 4 grid of 1 m cells.
  auto expected = torch::zeros({4, G * G, H});
  const float px[4] = {0.0f, 0.5f, -2.0f, 0.4f}, py[4] = {0.0f, 0.5f, 0.2f, 0.4f};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (i == j) continue;
      const int gx = static_cast<int>(std::floor(px[j] - px[i] + 2.0f));
      const int gy = static_cast<int>(std::floor(py[j] - py[i] + 2.0f));
      if (gx < 0 || gy < 0 || gx >= G || gy >= G) continue;
      expected[i][gx * G + gy] += h[j];
    }
  }
  EXPECT_TRUE(torch::allclose(pooled, expected));
  // Agent 1 sits in cell (2, 2) of agent 0, agent 2 (2 m behind it along x: on the grid's edge)
  // in cell (0, 2); agent 0 is in cell (1, 1) of agent 1, and agent 2 (2.5 m behind agent 1) is
  // outside agent 1's grid.
  EXPECT_TRUE(torch::allclose(pooled[0][2 * G + 2], h[1]));
  EXPECT_TRUE(torch::allclose(pooled[0][0 * G + 2], h[2]));
  EXPECT_TRUE(torch::allclose(pooled[1][1 * G + 1], h[0]));
  EXPECT_EQ(pooled[1].abs().sum().item<float>(), h[0].abs().sum().item<float>());
  EXPECT_EQ(pooled[3].abs().sum().item<float>(), 0.0f);  // inactive agents pool nothing
}

TEST(SocialLstm, ForwardShapesAndPaddingChangesNothing) {
  torch::manual_seed(2);
  SocialLstm net(tinyConfig());
  net->eval();
  torch::NoGradGuard ng;
  const SceneSet a = sceneFromObservation(walkersObservation(1, 5), 8);
  const SceneSet b = sceneFromObservation(walkersObservation(2, 3), 8);
  SceneSet both = a;
  both.pos.insert(both.pos.end(), b.pos.begin(), b.pos.end());
  both.mask.insert(both.mask.end(), b.mask.begin(), b.mask.end());
  both.target.insert(both.target.end(), b.target.begin(), b.target.end());
  both.first_agent.push_back(a.agents() + b.agents());
  const auto batch = toSceneBatch(both, {0, 1});
  EXPECT_EQ(batch.pos.sizes(), (std::vector<int64_t>{2, 5, 8, 2}));
  const auto r = net->rollout(batch, 12);
  EXPECT_EQ(r.pos.sizes(), (std::vector<int64_t>{2, 5, 12, 2}));
  EXPECT_EQ(r.sx.sizes(), (std::vector<int64_t>{2, 5, 12}));
  EXPECT_TRUE(torch::all(r.sx >= net->cfg.sigma_floor_m).item<bool>());
  EXPECT_TRUE(torch::all(r.rho.abs() < 1).item<bool>());
  // Scene 1 padded to 5 agents gives what it gives alone.
  const auto alone = net->rollout(toSceneBatch(both, {1}), 12);
  EXPECT_TRUE(torch::allclose(r.pos[1].narrow(0, 0, 3), alone.pos[0], 1e-5, 1e-6));
  // The mean rollout's positions are its one-step means.
  EXPECT_TRUE(torch::equal(r.pos, r.cond_mean));
}

TEST(SocialLstm, TeacherForcedLossIsFiniteAndCountsThePresentSteps) {
  torch::manual_seed(3);
  SocialLstm net(tinyConfig());
  Window w;
  w.observation = walkersObservation(4, 6);
  w.future.resize(w.observation.agents.size());
  for (std::size_t i = 0; i < w.future.size(); ++i) {
    w.future[i].id = w.observation.agents[i].id;
    if (i < 4) continue;  // agents 0-3 leave at t0; 4 and 5 walk on and are targets
    const auto& tr = w.observation.agents[i];
    const Eigen::Vector2d v = (tr.p_world.back() - tr.p_world[tr.size() - 2]) / 0.4;
    for (int k = 1; k <= 12; ++k)
      w.future[i].append(10.0 + 0.4 * k, tr.p_world.back() + v * 0.4 * k);
    w.targets.push_back(i);
  }
  const SceneSet s = scenesFromWindows({w}, 8, 12);
  EXPECT_EQ(s.agents(), 6u);
  const auto [total, count] = net->teacherForcedNll(toSceneBatch(s, {0}));
  // Present at t and t + 1: agent 0: 1 pair, agent 1: 0, agent 2 (slot 4 missing): 5, agent 3
  // (slots 0-5): 5, agents 4 and 5: 19 each.
  EXPECT_EQ(count.item<float>(), 1 + 0 + 5 + 5 + 19 + 19);
  EXPECT_TRUE(std::isfinite(total.item<float>()));
  auto gen = at::make_generator<at::CPUGeneratorImpl>(5);
  EXPECT_TRUE(std::isfinite(socialLstmLoss(net, toSceneBatch(s, {0}), gen, true).item<float>()));
}

TEST(SocialLstm, SaveLoadGivesIdenticalRollouts) {
  TempDir dir;
  torch::manual_seed(6);
  SocialLstm a(tinyConfig());
  const std::string path = saveTemp(a, "eth", dir.path);
  SocialLstm b(tinyConfig());
  loadModelWeights(path, *b);
  a->eval();
  b->eval();
  torch::NoGradGuard ng;
  const auto batch = toSceneBatch(sceneFromObservation(walkersObservation(7), 8), {0});
  const auto ra = a->rollout(batch, 12), rb = b->rollout(batch, 12);
  EXPECT_TRUE(torch::equal(ra.pos, rb.pos));
  EXPECT_TRUE(torch::equal(ra.sx, rb.sx));
  EXPECT_TRUE(torch::equal(ra.rho, rb.rho));
}

TEST(SocialLstm, EigenMatchesLibtorchForMeanAndSampledRollouts) {
  for (int hidden : {8, 64}) {
    torch::manual_seed(8);
    SocialLstmConfig cfg = tinyConfig();
    cfg.hidden = hidden;
    cfg.embed = hidden / 2;
    SocialLstm net(cfg);
    scaleParameters(*net, 1.5);
    net->eval();
    const EigenSocialLstm eig = eigenOf(net);
    const SceneSet scene = sceneFromObservation(walkersObservation(9, 12), 8);
    torch::NoGradGuard ng;
    for (int copies : {1, 3}) {
      const int64_t A = static_cast<int64_t>(scene.agents()), L = 8 + 12 - 1;
      const auto eps = torch::randn({copies, A, L, 2});
      const bool sampled = copies > 1;
      const auto ref = net->rollout(replicateScenes(toSceneBatch(scene, {0}), copies), 12,
                                    sampled ? eps : torch::Tensor());
      const auto out = eig.rollout(scene, 12, sampled ? eps.data_ptr<float>() : nullptr, copies);
      expectClose(out.pos_x, ref.pos.select(-1, 0), "pos x");
      expectClose(out.pos_y, ref.pos.select(-1, 1), "pos y");
      expectClose(out.mean_x, ref.cond_mean.select(-1, 0), "mean x");
      expectClose(out.sx, ref.sx, "sigma x");
      expectClose(out.sy, ref.sy, "sigma y");
      expectClose(out.rho, ref.rho, "rho");
    }
  }
}

TEST(SocialLstm, PredictorsGiveTheSameResultsOnBothBackends) {
  TempDir dir;
  torch::manual_seed(10);
  SocialLstm net(tinyConfig());
  scaleParameters(*net, 1.5);
  const std::string path = saveTemp(net, "eth", dir.path);
  const Observation obs = walkersObservation(11);
  for (int samples : {0, 20}) {
    const auto e = makeSocialLstmPredictor("x", path, "eth", samples, 7, NetworkBackend::kEigen);
    const auto t = makeSocialLstmPredictor("x", path, "eth", samples, 7, NetworkBackend::kLibtorch);
    const auto pe = e->predict(obs), pt = t->predict(obs);
    ASSERT_EQ(pe.size(), obs.agents.size());
    for (std::size_t i = 0; i < pe.size(); ++i) {
      EXPECT_EQ(pe[i].agent_id, obs.agents[i].id);
      ASSERT_EQ(pe[i].steps.size(), 12u);
      for (std::size_t k = 0; k < 12; ++k) {
        const auto& a = pe[i].steps[k].top();
        const auto& b = pt[i].steps[k].top();
        EXPECT_LE((a.mean() - b.mean()).norm(), 1e-5 * (1 + b.mean().norm())) << i << " " << k;
        EXPECT_LE((a.cov() - b.cov()).cwiseAbs().maxCoeff(), 5e-5 * b.cov().cwiseAbs().maxCoeff())
            << i << " " << k;
      }
    }
    // The sampled marginal is wider than the one-step conditional and grows with the horizon.
    if (samples > 0) {
      const auto mean_rollout =
          makeSocialLstmPredictor("x", path, "eth", 0, 7, NetworkBackend::kEigen)->predict(obs);
      for (std::size_t i = 0; i < pe.size(); ++i) {
        EXPECT_GT(pe[i].steps[11].top().cov().trace(), pe[i].steps[0].top().cov().trace());
        EXPECT_GT(pe[i].steps[11].top().cov().trace(),
                  mean_rollout[i].steps[11].top().cov().trace());
      }
    }
  }
}

TEST(SocialLstm, GoldenOutputsOfTheTinyModel) {
  const fs::path dir = fs::path(COVNAV_TEST_SOURCE_DIR) / "golden";
  const fs::path model = dir / "models" / "social_lstm_eth.pt";
  const fs::path golden = dir / "social_lstm_tiny.json";
  const bool update = std::getenv("COVNAV_UPDATE_GOLDEN") != nullptr;
  ASSERT_FALSE(update && covnav::test::runningInCi()) << "regenerate golden files locally";
  if (update && !fs::exists(model)) {
    torch::manual_seed(20);
    SocialLstm net(tinyConfig());
    scaleParameters(*net, 1.5);
    fs::create_directories(model.parent_path());
    // The same weights as the all5 model too (the deployment test builds every predictor of
    // all5, modelsWithFallbacks).
    saveTemp(net, "eth", model.parent_path());
    saveTemp(net, "all5", model.parent_path());
  }
  const Observation obs = walkersObservation(21, 5);
  nlohmann::json now;
  for (const auto& [name, samples] : {std::pair<std::string, int>{"social_lstm", 0},
                                      std::pair<std::string, int>{"social_lstm_sampled", 20}}) {
    const auto p = makeSocialLstmPredictor(name, model.string(), "eth", samples, 12345,
                                           NetworkBackend::kEigen);
    for (const auto& traj : p->predict(obs)) {
      for (const auto& step : traj.steps) {
        const auto& g = step.top();
        now[name].push_back(
            {g.mean().x(), g.mean().y(), g.cov()(0, 0), g.cov()(0, 1), g.cov()(1, 1)});
      }
    }
  }
  if (update) {
    covnav::core::writeFileAtomic(golden.string(), now.dump(1) + "\n");
    return;
  }
  std::ifstream in(golden);
  ASSERT_TRUE(in.good()) << golden << " missing; run with COVNAV_UPDATE_GOLDEN=1";
  const auto want = nlohmann::json::parse(in);
  for (const auto& name : {"social_lstm", "social_lstm_sampled"}) {
    ASSERT_EQ(want.at(name).size(), now.at(name).size()) << name;
    for (std::size_t i = 0; i < now[name].size(); ++i) {
      for (std::size_t j = 0; j < 5; ++j) {
        const double a = now[name][i][j].get<double>(), b = want[name][i][j].get<double>();
        EXPECT_LE(std::abs(a - b), 1e-5 * std::max(1.0, std::abs(b)))
            << name << " " << i << " " << j;
      }
    }
  }
}
