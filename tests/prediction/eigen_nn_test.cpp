// The Eigen inference path (prediction/src/networks/eigen_nn.h) against libtorch: the same networks
// with random (and, where present, trained) weights on random inputs with masked and padded
// neighbours and short histories give the same outputs to 1e-5 relative, and the predictors
// built on either backend give the same goals and covariances.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <random>

#include "common/test_data.h"
#include "covnav/core/error.h"
#include "covnav/prediction/predictor_registry.h"
#include "networks/covariance_net_model.h"
#include "networks/covnet_mix.h"
#include "networks/eigen_nn.h"
#include "networks/goal_net_model.h"
#include "networks/networks.h"
#include "networks/nn_torch.h"
#include "nn_test_samples.h"

using namespace covnav::prediction;
using namespace covnav::prediction::detail;
namespace fs = std::filesystem;

namespace {

constexpr double kRtol = 1e-5;  ///< relative tolerance of every comparison
constexpr double kAtol = 1e-6;  ///< absolute part, for values near zero (rho, goal offsets)

/// Multiplies every parameter by `gain` so that the random networks leave their linear range.
void scaleParameters(torch::nn::Module& m, double gain) {
  torch::NoGradGuard ng;
  for (auto& p : m.parameters()) p.mul_(gain);
}

/// |a - b| <= atol + rtol |b| for every element of the Eigen array a [P, n] and the tensor b
/// [n, P]; returns the worst relative error for the record.
double expectClose(const Eigen::ArrayXXf& a, const torch::Tensor& b, const char* what) {
  const auto t = b.contiguous();
  const auto acc = t.accessor<float, 2>();
  EXPECT_EQ(a.rows(), t.size(1));
  EXPECT_EQ(a.cols(), t.size(0));
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    for (Eigen::Index k = 0; k < a.rows(); ++k) {
      const double x = a(k, i), y = acc[i][k];
      EXPECT_LE(std::abs(x - y), kAtol + kRtol * std::abs(y))
          << what << " agent " << i << " step " << k;
      worst = std::max(worst, std::abs(x - y) / std::max(std::abs(y), 1e-3));
    }
  }
  return worst;
}

CovNetConfig covConfig(int hidden, int attention, int z_dim) {
  CovNetConfig c;
  c.hidden = hidden;
  c.attention = attention;
  c.z_dim = z_dim;
  c.pos_scale_m = 1.7;
  return c;
}

EigenCovNet eigenOf(CovNet& net) {
  EigenCovNet::Options o;
  o.dt_s = net->cfg.dt_s;
  o.pos_scale_m = net->cfg.pos_scale_m;
  o.sigma_floor_m = net->cfg.sigma_floor_m;
  return EigenCovNet(namedWeights(*net), o);
}

EigenGoalNet eigenOf(GoalNet& net) {
  EigenGoalNet::Options o;
  o.heads = net->cfg.heads;
  o.dt_s = net->cfg.dt_s;
  o.pos_scale_m = net->cfg.pos_scale_m;
  o.pred_len = net->cfg.pred_len;
  return EigenGoalNet(namedWeights(*net), o);
}

void expectGoalsClose(const NnMatrix& a, const torch::Tensor& b) {
  const auto t = b.contiguous();
  const auto acc = t.accessor<float, 2>();
  ASSERT_EQ(a.cols(), b.size(0));
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    for (int k = 0; k < 2; ++k) {
      EXPECT_LE(std::abs(a(k, i) - acc[i][k]), kAtol + kRtol * std::abs(acc[i][k]))
          << "agent " << i << " coordinate " << k;
    }
  }
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("covnav_eigen_nn_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST(EigenNn, CovNetMatchesLibtorchWithMaskedNeighboursAndShortHistories) {
  for (const auto& cfg : {covConfig(64, 32, 16), covConfig(32, 16, 8)}) {
    torch::manual_seed(11);
    CovNet net(cfg);
    scaleParameters(*net, 2.0);
    net->eval();
    const EigenCovNet eig = eigenOf(net);
    EXPECT_EQ(eig.zDim(), cfg.z_dim);
    const SampleSet s = randomSamples(9, 3);
    torch::NoGradGuard ng;
    const Batch b = toBatch(s);
    const auto ref = net->infer(b, false);
    const auto out = eig.inferPriorMean(s);
    const double w = std::max({expectClose(out.sx, ref.sx, "sx"), expectClose(out.sy, ref.sy, "sy"),
                               expectClose(out.rho, ref.rho, "rho")});
    RecordProperty("worst_relative_error_h" + std::to_string(cfg.hidden), std::to_string(w));
    // The scene encoding itself, and a decode with random codes (the sampled mode's path).
    const auto e_ref = net->encode(b);
    const NnMatrix e = eig.encode(s);
    const auto e_acc = e_ref.accessor<float, 2>();
    for (Eigen::Index i = 0; i < e.cols(); ++i) {
      for (Eigen::Index r = 0; r < e.rows(); ++r) {
        EXPECT_NEAR(e(r, i), e_acc[i][r], kAtol + kRtol * std::abs(e_acc[i][r]));
      }
    }
    const auto z_ref = torch::randn({b.size(), cfg.z_dim});
    const NnMatrix z = Eigen::Map<const NnMatrix>(z_ref.data_ptr<float>(), cfg.z_dim, b.size());
    const auto dec_ref = net->decode(e_ref, z_ref, b.base);
    const auto dec = eig.decode(e, z, s.base.data(), static_cast<int>(s.P()));
    expectClose(dec.sx, dec_ref.sx, "decode sx");
    expectClose(dec.rho, dec_ref.rho, "decode rho");
  }
}

TEST(EigenNn, CovNetIgnoresGarbageInMaskedNeighbourSlots) {
  torch::manual_seed(12);
  CovNet net(covConfig(64, 32, 16));
  net->eval();
  const EigenCovNet eig = eigenOf(net);
  SampleSet s = randomSamples(6, 4);
  const auto clean = eig.inferPriorMean(s);
  for (std::size_t j = 0; j < s.nb_mask.size(); ++j) {
    if (s.nb_mask[j] == 0.0f) s.nb[2 * j] = s.nb[2 * j + 1] = 1e3f;
  }
  const auto noisy = eig.inferPriorMean(s);
  EXPECT_TRUE((clean.sx == noisy.sx).all() && (clean.rho == noisy.rho).all());
  // A present neighbour does matter.
  for (std::size_t j = 0; j < s.nb_mask.size(); ++j) {
    if (s.nb_mask[j] == 1.0f) s.nb[2 * j] += 5.0f;
  }
  EXPECT_FALSE((clean.sx == eig.inferPriorMean(s).sx).all());
}

TEST(EigenNn, CovNetWithoutAnyNeighbourMatchesLibtorch) {
  torch::manual_seed(13);
  CovNet net(covConfig(64, 32, 16));
  scaleParameters(*net, 2.0);
  net->eval();
  SampleSet s = randomSamples(3, 5);
  std::fill(s.nb_mask.begin(), s.nb_mask.end(), 0.0f);
  std::fill(s.nb.begin(), s.nb.end(), 0.0f);
  torch::NoGradGuard ng;
  const auto ref = net->infer(toBatch(s), false);
  const auto out = eigenOf(net).inferPriorMean(s);
  expectClose(out.sx, ref.sx, "sx");
  expectClose(out.sy, ref.sy, "sy");
  expectClose(out.rho, ref.rho, "rho");
}

TEST(EigenNn, GoalNetMatchesLibtorchWithShortHistories) {
  for (int layers : {1, 2}) {
    torch::manual_seed(21);
    GoalNetConfig cfg;
    cfg.layers = layers;
    cfg.pos_scale_m = 2.3;
    GoalNet net(cfg);
    scaleParameters(*net, 1.5);
    net->eval();
    const SampleSet s = randomSamples(9, 6);
    torch::NoGradGuard ng;
    const auto ref = net->forward(toBatch(s));
    expectGoalsClose(eigenOf(net).goals(s), ref);
  }
}

TEST(EigenNn, ScenesLargerThanOneBlockMatchLibtorch) {
  const std::size_t n = 2 * kNnAgentsPerBlock + 5;
  const SampleSet s = randomSamples(n, 8);
  torch::NoGradGuard ng;
  torch::manual_seed(14);
  CovNet cov(covConfig(64, 32, 16));
  scaleParameters(*cov, 2.0);
  cov->eval();
  const auto ref = cov->infer(toBatch(s), false);
  const auto out = eigenOf(cov).inferPriorMean(s);
  expectClose(out.sx, ref.sx, "sx");
  expectClose(out.sy, ref.sy, "sy");
  expectClose(out.rho, ref.rho, "rho");
  torch::manual_seed(22);
  GoalNet goal(GoalNetConfig{});
  goal->eval();
  expectGoalsClose(eigenOf(goal).goals(s), goal->forward(toBatch(s)));
}

TEST(EigenNn, TrainedGoalNetworkMatchesLibtorch) {
  const fs::path path = fs::path(COVNAV_TEST_MODELS_DIR) / "goal_eth.pt";
  COVNAV_REQUIRE_FILE(path);
  const auto meta = readModelMeta(path.string(), "goal", "eth");
  GoalNet net(meta.at("config").get<GoalNetConfig>());
  loadModelWeights(path.string(), *net);
  net->eval();
  const SampleSet s = randomSamples(20, 7);
  torch::NoGradGuard ng;
  expectGoalsClose(eigenOf(net).goals(s), net->forward(toBatch(s)));
}

TEST(EigenNn, SigmaFloorMustComeFromTheModel) {
  torch::manual_seed(5);
  CovNet net(covConfig(64, 32, 16));
  EigenCovNet::Options o;  // no sigma floor given: the constructor must not invent one
  o.pos_scale_m = net->cfg.pos_scale_m;
  EXPECT_THROW(EigenCovNet(namedWeights(*net), o), covnav::Error);
  o.sigma_floor_m = net->cfg.sigma_floor_m;
  EXPECT_NO_THROW(EigenCovNet(namedWeights(*net), o));
}

TEST(EigenNn, PredictorsGiveTheSameResultsOnBothBackends) {
  const fs::path sfm = fs::path(COVNAV_TEST_MODELS_DIR) / "sfm_transformer_eth.json";
  COVNAV_REQUIRE_FILE(sfm);
  TempDir dir;
  fs::copy_file(sfm, dir.path / "sfm_transformer_eth.json");
  // A random CovNet around sfm_goal (the base a covnet file must name) with a random goal network
  // beside it, as model files (no data needed).
  torch::manual_seed(31);
  CovNetConfig cfg = covConfig(64, 32, 16);
  cfg.base = "sfm_goal";
  CovNet net(cfg);
  scaleParameters(*net, 2.0);
  std::vector<double> calibration(cfg.pred_len);
  for (int k = 0; k < cfg.pred_len; ++k) calibration[k] = 0.8 + 0.05 * k;
  const std::string cov_path = (dir.path / "covnet_eth.pt").string();
  saveModelFile(cov_path,
                {{"format_version", kModelFormatVersion},
                 {"model", kCovNetModelName},
                 {"split", "eth"},
                 {"config", nlohmann::json(cfg)},
                 {"calibration", calibration}},
                *net);
  GoalNetConfig gcfg;
  gcfg.pos_scale_m = 2.0;
  GoalNet gnet(gcfg);
  scaleParameters(*gnet, 1.5);
  const std::string goal_path = (dir.path / "goal_eth.pt").string();
  saveModelFile(goal_path,
                {{"format_version", kModelFormatVersion},
                 {"model", "goal"},
                 {"split", "eth"},
                 {"config", nlohmann::json(gcfg)}},
                *gnet);
  const PredictorConfig ctx{dir.path.string(), "eth", {}};
  const Observation obs = walkersObservation(5);

  const auto g_eig =
      loadTransformerGoal(goal_path, "eth", NetworkBackend::kEigen)->predictGoals(obs);
  const auto g_ref =
      loadTransformerGoal(goal_path, "eth", NetworkBackend::kLibtorch)->predictGoals(obs);
  ASSERT_EQ(g_eig.size(), obs.agents.size());
  for (std::size_t i = 0; i < g_eig.size(); ++i) {
    EXPECT_LE((g_eig[i] - g_ref[i]).norm(), 1e-5 * (1.0 + g_ref[i].norm())) << "agent " << i;
  }

  for (const CovNetMode mode : {CovNetMode::kPriorMean, CovNetMode::kCalibrated}) {
    const auto eig = makeCovNetPredictor("covnet", cov_path, ctx, mode, 1, NetworkBackend::kEigen);
    const auto ref =
        makeCovNetPredictor("covnet", cov_path, ctx, mode, 1, NetworkBackend::kLibtorch);
    const auto pe = eig->predict(obs), pr = ref->predict(obs);
    ASSERT_EQ(pe.size(), obs.agents.size());
    for (std::size_t i = 0; i < pe.size(); ++i) {
      for (std::size_t k = 0; k < pe[i].steps.size(); ++k) {
        const auto& a = pe[i].steps[k].top();
        const auto& b = pr[i].steps[k].top();
        EXPECT_EQ(a.mean(), b.mean());
        const double scale = b.cov().cwiseAbs().maxCoeff();
        EXPECT_LE((a.cov() - b.cov()).cwiseAbs().maxCoeff(), 2 * kRtol * scale)
            << "agent " << i << " step " << k;
      }
    }
  }
  // The sampled mode draws other codes on the Eigen path: deterministic, positive definite, and
  // with 20 samples the same order of magnitude as libtorch's.
  const auto k_eig = makeCovNetPredictor("covnet_k", cov_path, ctx, CovNetMode::kSampled, 20,
                                         NetworkBackend::kEigen);
  const auto k_ref = makeCovNetPredictor("covnet_k", cov_path, ctx, CovNetMode::kSampled, 20,
                                         NetworkBackend::kLibtorch);
  const auto s1 = k_eig->predict(obs), s2 = k_eig->predict(obs), sr = k_ref->predict(obs);
  for (std::size_t i = 0; i < s1.size(); ++i) {
    for (std::size_t k = 0; k < s1[i].steps.size(); ++k) {
      const Eigen::Matrix2d c = s1[i].steps[k].top().cov();
      EXPECT_EQ(c, s2[i].steps[k].top().cov());  // bit-identical between calls
      EXPECT_GT(c.determinant(), 0.0);
      const double ratio = c.trace() / sr[i].steps[k].top().cov().trace();
      EXPECT_GT(ratio, 0.3);
      EXPECT_LT(ratio, 3.0);
    }
  }
}

TEST(EigenNn, BadWeightsGiveClearErrors) {
  torch::manual_seed(41);
  CovNet net(covConfig(32, 16, 8));
  NamedWeights w = namedWeights(*net);
  w.erase("gru.weight_hh");
  try {
    EigenCovNet(w, {});
    FAIL() << "no error";
  } catch (const covnav::Error& e) {
    EXPECT_NE(std::string(e.what()).find("gru.weight_hh"), std::string::npos) << e.what();
  }
  w = namedWeights(*net);
  w["att_v.weight"] = NnMatrix::Zero(2, 16);
  EXPECT_THROW(EigenCovNet(w, {}), covnav::Error);
}

TEST(EigenNn, MixtureHeadMatchesLibtorchAndItsLossIsTheMixtureLogDensity) {
  CovNetConfig cfg = covConfig(32, 16, 8);
  cfg.head_outputs = kMixComponents * kOutputsPerComponent;
  torch::manual_seed(21);
  CovNet net(cfg);
  scaleParameters(*net, 2.0);
  net->eval();
  EigenCovNet::Options o;
  o.dt_s = cfg.dt_s;
  o.pos_scale_m = cfg.pos_scale_m;
  o.sigma_floor_m = cfg.sigma_floor_m;
  o.head_outputs = cfg.head_outputs;
  const EigenCovNet eig(namedWeights(*net), o);
  // 40 agents: more than one block of kNnAgentsPerBlock.
  const SampleSet s = randomSamples(40, 9);
  torch::NoGradGuard ng;
  const Batch b = toBatch(s);
  const auto raw_ref = net->inferRaw(b, false).contiguous();  // [n, P, 18]
  const NnMatrix raw = eig.inferPriorMeanHead(s);             // [18, P n]
  const auto acc = raw_ref.accessor<float, 3>();
  const auto n = static_cast<Eigen::Index>(s.size), P = static_cast<Eigen::Index>(s.P());
  ASSERT_EQ(raw.rows(), cfg.head_outputs);
  ASSERT_EQ(raw.cols(), P * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < P; ++k) {
      for (int c = 0; c < cfg.head_outputs; ++c) {
        ASSERT_NEAR(raw(c, k * n + i), acc[i][k][c], kAtol + kRtol * std::abs(acc[i][k][c]))
            << "agent " << i << " step " << k << " output " << c;
      }
    }
  }
  // The libtorch mixture NLL against GaussianMixture2::logPdf of the same mixture.
  const Batch fb = [&] {
    Batch x = b;
    x.fut = b.base + 0.5 * torch::randn(b.base.sizes());
    return x;
  }();
  const auto nll = mixtureNll(mixOf(cfg, raw_ref, fb.base), fb.fut).contiguous();
  const auto nll_acc = nll.accessor<float, 2>();
  const auto fut = fb.fut.accessor<float, 3>();
  for (Eigen::Index i = 0; i < n; i += 7) {
    for (Eigen::Index k = 0; k < P; k += 3) {
      const float* r = raw.col(k * n + i).data();
      const Eigen::Vector2d base(s.base[(i * P + k) * 2], s.base[(i * P + k) * 2 + 1]);
      const auto mix = mixtureFromRaw(cfg, r, kMixComponents, base, Eigen::Vector2d::Zero());
      ASSERT_EQ(mix.size(), 3u);
      EXPECT_EQ(mix.components()[0].gaussian.mean(), Eigen::Vector2d::Zero());      // stays
      EXPECT_NEAR((mix.components()[1].gaussian.mean() - base).norm(), 0.0, 1e-6);  // moves
      const double ref = -mix.logPdf(Eigen::Vector2d(fut[i][k][0], fut[i][k][1]));
      EXPECT_NEAR(nll_acc[i][k], ref, 1e-4 + 1e-4 * std::abs(ref)) << i << " " << k;
    }
  }
}

TEST(EigenNn, MixtureWarmStartGivesEveryComponentCovnetsCovariance) {
  const std::string path = std::string(COVNAV_TEST_MODELS_DIR) + "/covnet_eth.pt";
  COVNAV_REQUIRE_FILE(path);
  const auto meta = readModelMeta(path, kCovNetModelName, "eth");
  const CovNetConfig cov_cfg = meta.at("config").get<CovNetConfig>();
  CovNet covnet(cov_cfg);
  loadModelWeights(path, *covnet);
  covnet->eval();
  CovNetConfig cfg = cov_cfg;
  cfg.head_outputs = kMixComponents * kOutputsPerComponent;
  CovNet mix(cfg);
  warmStart(mix, path, "eth");
  mix->eval();
  torch::NoGradGuard ng;
  const Batch b = toBatch(randomSamples(6, 10));
  const auto c = covnet->infer(b, false);
  const auto m = mixOf(cfg, mix->inferRaw(b, false), b.base);
  for (int j = 0; j < kMixComponents; ++j) {
    EXPECT_TRUE(torch::allclose(m.sx.select(2, j), c.sx, 1e-5, 1e-6)) << j;
    EXPECT_TRUE(torch::allclose(m.rho.select(2, j), c.rho, 1e-5, 1e-6)) << j;
  }
  const auto w = m.log_w.exp();
  EXPECT_NEAR(w.select(2, 0).mean().item<double>(), 0.026, 0.002);
  EXPECT_NEAR(w.select(2, 1).mean().item<double>(), 0.858, 0.002);
  // Component 2 starts on the base mean (zero offsets).
  EXPECT_TRUE(torch::allclose(m.mean.select(2, 2), b.base, 1e-6, 1e-6));
}
