// The Trajectron++-style CVAE: forward shapes, mixture weights, SPD covariances, the single-
// integrator propagation against its closed form, save/load, the Eigen path against libtorch,
// the predictors, and the golden outputs of the tiny checked-in model
// tests/golden/models/trajectron_eth.pt. Includes the private network headers.
//
// Regenerate the tiny model and its outputs after an intended change (and say why in the commit):
//   COVNAV_UPDATE_GOLDEN=1 build/bin/covnav_network_tests --gtest_filter='Trajectron.Golden*'
#include <gtest/gtest.h>
#include <unistd.h>

#include <ATen/CPUGeneratorImpl.h>

#include <Eigen/LU>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "common/test_data.h"
#include "covnav/core/atomic_file.h"
#include "networks/eigen_trajectron.h"
#include "networks/learned_baselines.h"
#include "networks/trajectron_model.h"
#include "nn_test_samples.h"

using namespace covnav::prediction;
using namespace covnav::prediction::detail;
namespace fs = std::filesystem;

namespace {

constexpr double kRtol = 1e-5;
constexpr double kAtol = 1e-6;

TrajectronConfig tinyConfig() {
  TrajectronConfig c;
  c.hist_hidden = 8;
  c.edge_hidden = 8;
  c.attention = 8;
  c.future_hidden = 8;
  c.latent_mlp = 8;
  c.dec_hidden = 8;
  c.pos_scale_m = 1.8;
  return c;
}

void scaleParameters(torch::nn::Module& m, double gain) {
  torch::NoGradGuard ng;
  for (auto& p : m.parameters()) p.mul_(gain);
}

EigenTrajectron eigenOf(Trajectron& net) {
  EigenTrajectron::Options o;
  o.dt_s = net->cfg.dt_s;
  o.pos_scale_m = net->cfg.pos_scale_m;
  o.neighbour_radius_m = net->cfg.neighbour_radius_m;
  o.sigma_floor_mps = net->cfg.sigma_floor_mps;
  return EigenTrajectron(namedWeights(*net), o);
}

/// Absolute tolerance of the integrated outputs (m, m^2): sums over the steps, whose float
/// rounding does not shrink with a mean or cross covariance near zero.
constexpr double kIntegratedAtol = 1e-5;

/// a [P, Z * n] (column z * n + i) against b [n, Z, P]: |a - b| <= atol + rtol |b|.
void expectClose(const Eigen::ArrayXXf& a, const torch::Tensor& b, const char* what,
                 double atol = kAtol) {
  const auto t = b.permute({1, 0, 2}).reshape({-1, a.rows()}).contiguous();
  ASSERT_EQ(t.size(0), a.cols()) << what;
  const auto acc = t.accessor<float, 2>();
  for (Eigen::Index c = 0; c < a.cols(); ++c) {
    for (Eigen::Index k = 0; k < a.rows(); ++k) {
      EXPECT_LE(std::abs(a(k, c) - acc[c][k]), atol + kRtol * std::abs(acc[c][k]))
          << what << " column " << c << " step " << k;
    }
  }
}

std::string saveTemp(Trajectron& net, const fs::path& dir, const std::string& split = "eth") {
  const std::string path = baselineModelPath(dir.string(), kTrajectronModelName, split);
  saveModelFile(path,
                {{"format_version", kModelFormatVersion},
                 {"model", kTrajectronModelName},
                 {"split", split},
                 {"config", nlohmann::json(net->cfg)}},
                *net);
  return path;
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("covnav_trajectron_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

TEST(Trajectron, SingleIntegratorPropagationMatchesTheClosedForm) {
  // Constant velocity Gaussians: p_k = k dt mu, Sigma_k = k dt^2 Sigma_v.
  const double dt = 0.4;
  const auto sx = torch::full({1, 12}, 0.3), sy = torch::full({1, 12}, 0.2),
             rho = torch::full({1, 12}, -0.5);
  const auto mu = torch::tensor({1.0f, -0.5f}).view({1, 1, 2}).expand({1, 12, 2});
  const auto o = integrateSingleIntegrator(mu, sx, sy, rho, dt);
  for (int k = 0; k < 12; ++k) {
    const double n = k + 1;
    EXPECT_NEAR(o.mean[0][k][0].item<double>(), n * dt * 1.0, 1e-5);
    EXPECT_NEAR(o.mean[0][k][1].item<double>(), -n * dt * 0.5, 1e-5);
    EXPECT_NEAR(o.xx[0][k].item<double>(), n * dt * dt * 0.09, 1e-6);
    EXPECT_NEAR(o.yy[0][k].item<double>(), n * dt * dt * 0.04, 1e-6);
    EXPECT_NEAR(o.xy[0][k].item<double>(), -n * dt * dt * 0.5 * 0.3 * 0.2, 1e-6);
  }
  // Varying velocity Gaussians against a sum in double: the position covariance is dt^2 times
  // the sum of the velocity covariances so far (independent steps), and each is SPD.
  torch::manual_seed(1);
  const auto vx = torch::rand({3, 12}) + 0.1, vy = torch::rand({3, 12}) + 0.1,
             vr = torch::rand({3, 12}) * 1.8 - 0.9;
  const auto o2 = integrateSingleIntegrator(torch::randn({3, 12, 2}), vx, vy, vr, dt);
  for (int b = 0; b < 3; ++b) {
    Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 12; ++k) {
      const double a = vx[b][k].item<double>(), c = vy[b][k].item<double>(),
                   r = vr[b][k].item<double>();
      Eigen::Matrix2d s;
      s << a * a, r * a * c, r * a * c, c * c;
      sum += dt * dt * s;
      EXPECT_NEAR(o2.xx[b][k].item<double>(), sum(0, 0), 1e-5);
      EXPECT_NEAR(o2.xy[b][k].item<double>(), sum(0, 1), 1e-5);
      EXPECT_NEAR(o2.yy[b][k].item<double>(), sum(1, 1), 1e-5);
      EXPECT_GT(sum.determinant(), 0.0);
    }
  }
}

TEST(Trajectron, ShapesWeightsSumToOneAndCovariancesAreSpd) {
  torch::manual_seed(2);
  Trajectron net(tinyConfig());
  scaleParameters(*net, 2.0);
  net->eval();
  torch::NoGradGuard ng;
  const SampleSet s = randomSamples(7, 3);
  const auto [w, o] = net->infer(toBatch(s));
  EXPECT_EQ(w.sizes(), (std::vector<int64_t>{7, 25}));
  EXPECT_EQ(o.mean.sizes(), (std::vector<int64_t>{7, 25, 12, 2}));
  EXPECT_EQ(o.xx.sizes(), (std::vector<int64_t>{7, 25, 12}));
  EXPECT_TRUE(torch::allclose(w.sum(1), torch::ones({7}), 1e-6, 1e-6));
  EXPECT_TRUE(torch::all(w > 0).item<bool>());
  const auto det = o.xx * o.yy - o.xy * o.xy;
  EXPECT_TRUE(torch::all(o.xx > 0).item<bool>() && torch::all(det > 0).item<bool>());
  // The first step's covariance is at least the floor's: dt^2 floor^2.
  const double f = 0.4 * 0.4 * net->cfg.sigma_floor_mps * net->cfg.sigma_floor_mps;
  EXPECT_TRUE(torch::all(o.xx.select(2, 0) >= f * (1 - 1e-5)).item<bool>());
}

TEST(Trajectron, LossIsFiniteAndTheExactExpectationOverTheLatent) {
  torch::manual_seed(4);
  Trajectron net(tinyConfig());
  SampleSet s = randomSamples(6, 5);
  s.fut = s.base;  // some future
  const Batch b = toBatch(s);
  auto gen = at::make_generator<at::CPUGeneratorImpl>(1);
  const auto loss = trajectronLoss(net, b, gen, 0, false);
  EXPECT_TRUE(std::isfinite(loss.item<double>()));
  // The same objective computed category by category.
  const auto x = net->encode(b);
  const auto log_p = torch::log_softmax(net->priorLogits(x), -1);
  const auto log_q = torch::log_softmax(net->posteriorLogits(x, b.fut), -1);
  const auto out = net->decode(x, net->lastVelocity(b), 12);
  double total = 0;
  for (int64_t i = 0; i < b.size(); ++i) {
    double e = 0, kl = 0;
    for (int z = 0; z < 25; ++z) {
      double ll = 0;
      for (int k = 0; k < 12; ++k) {
        Eigen::Matrix2d c;
        c << out.xx[i][z][k].item<double>(), out.xy[i][z][k].item<double>(),
            out.xy[i][z][k].item<double>(), out.yy[i][z][k].item<double>();
        const Eigen::Vector2d d(
            b.fut[i][k][0].item<double>() - out.mean[i][z][k][0].item<double>(),
            b.fut[i][k][1].item<double>() - out.mean[i][z][k][1].item<double>());
        const double lp =
            -std::log(2 * M_PI) - 0.5 * std::log(c.determinant()) - 0.5 * d.dot(c.inverse() * d);
        ll += std::min(lp, kTrajectronLogLikelihoodCap);
      }
      const double q = std::exp(log_q[i][z].item<double>());
      e += q * ll;
      kl += q * (log_q[i][z].item<double>() - log_p[i][z].item<double>());
    }
    total += -e + kl / kTrajectronKlWarmupEpochs;  // beta in the first epoch
  }
  EXPECT_NEAR(loss.item<double>(), total / b.size(), 1e-3 * std::abs(total / b.size()));
}

TEST(Trajectron, SaveLoadGivesIdenticalOutputs) {
  TempDir dir;
  torch::manual_seed(6);
  Trajectron a(tinyConfig());
  const std::string path = saveTemp(a, dir.path);
  Trajectron b(tinyConfig());
  loadModelWeights(path, *b);
  a->eval();
  b->eval();
  torch::NoGradGuard ng;
  const Batch batch = toBatch(randomSamples(5, 7));
  const auto [wa, oa] = a->infer(batch);
  const auto [wb, ob] = b->infer(batch);
  EXPECT_TRUE(torch::equal(wa, wb));
  EXPECT_TRUE(torch::equal(oa.mean, ob.mean));
  EXPECT_TRUE(torch::equal(oa.xy, ob.xy));
}

TEST(Trajectron, EigenMatchesLibtorch) {
  for (int hidden : {8, 64}) {
    torch::manual_seed(8);
    TrajectronConfig cfg = tinyConfig();
    cfg.hist_hidden = cfg.dec_hidden = hidden;
    cfg.edge_hidden = hidden / 2;
    Trajectron net(cfg);
    scaleParameters(*net, 1.5);
    net->eval();
    const EigenTrajectron eig = eigenOf(net);
    // More agents than one block, with the short histories and masks of randomSamples.
    const SampleSet s = randomSamples(kNnAgentsPerBlock + 5, 9);
    torch::NoGradGuard ng;
    const Batch b = toBatch(s);
    const auto x_ref = net->encode(b);
    const NnMatrix x = eig.encode(s);
    const auto xa = x_ref.accessor<float, 2>();
    for (Eigen::Index i = 0; i < x.cols(); ++i) {
      for (Eigen::Index r = 0; r < x.rows(); ++r) {
        EXPECT_NEAR(x(r, i), xa[i][r], kAtol + kRtol * std::abs(xa[i][r])) << i << " " << r;
      }
    }
    for (int steps : {12, 14}) {
      const auto [w, o] = net->infer(b, steps);
      const auto out = eig.infer(s, steps);
      for (Eigen::Index i = 0; i < out.weights.cols(); ++i) {
        for (Eigen::Index z = 0; z < 25; ++z) {
          EXPECT_NEAR(out.weights(z, i), w[i][z].item<double>(), 1e-6);
        }
      }
      expectClose(out.mean_x, o.mean.select(-1, 0), "mean x", kIntegratedAtol);
      expectClose(out.mean_y, o.mean.select(-1, 1), "mean y", kIntegratedAtol);
      expectClose(out.xx, o.xx, "xx", kIntegratedAtol);
      expectClose(out.xy, o.xy, "xy", kIntegratedAtol);
      expectClose(out.yy, o.yy, "yy", kIntegratedAtol);
    }
  }
}

TEST(Trajectron, PredictorsGiveTheSameMixturesOnBothBackends) {
  TempDir dir;
  torch::manual_seed(10);
  Trajectron net(tinyConfig());
  scaleParameters(*net, 2.0);
  const std::string path = saveTemp(net, dir.path);
  const Observation obs = walkersObservation(11);
  const auto me = makeTrajectronPredictor("t", path, "eth", false, NetworkBackend::kEigen);
  const auto mt = makeTrajectronPredictor("t", path, "eth", false, NetworkBackend::kLibtorch);
  const auto top = makeTrajectronPredictor("t", path, "eth", true, NetworkBackend::kEigen);
  const auto pe = me->predict(obs), pt = mt->predict(obs), pp = top->predict(obs);
  ASSERT_EQ(pe.size(), obs.agents.size());
  for (std::size_t i = 0; i < pe.size(); ++i) {
    ASSERT_EQ(pe[i].steps.size(), 12u);
    for (std::size_t k = 0; k < 12; ++k) {
      const auto& ce = pe[i].steps[k].components();
      const auto& ct = pt[i].steps[k].components();
      ASSERT_EQ(ce.size(), ct.size());
      double sum = 0;
      for (std::size_t c = 0; c < ce.size(); ++c) {
        sum += ce[c].weight;
        EXPECT_NEAR(ce[c].weight, ct[c].weight, 1e-6);
        EXPECT_LE((ce[c].gaussian.mean() - ct[c].gaussian.mean()).norm(), 1e-4);
        EXPECT_GT(ce[c].gaussian.cov().determinant(), 0.0);
      }
      EXPECT_NEAR(sum, 1.0, 1e-9);
      // trajectron_top is the mixture's highest-weight component.
      ASSERT_EQ(pp[i].steps[k].size(), 1u);
      EXPECT_EQ(pp[i].steps[k].top().mean(), pe[i].steps[k].top().mean());
      EXPECT_EQ(pp[i].steps[k].top().cov(), pe[i].steps[k].top().cov());
    }
  }
}

TEST(Trajectron, GoldenOutputsOfTheTinyModel) {
  const fs::path dir = fs::path(COVNAV_TEST_SOURCE_DIR) / "golden";
  const fs::path model = dir / "models" / "trajectron_eth.pt";
  const fs::path golden = dir / "trajectron_tiny.json";
  const bool update = std::getenv("COVNAV_UPDATE_GOLDEN") != nullptr;
  ASSERT_FALSE(update && covnav::test::runningInCi()) << "regenerate golden files locally";
  if (update && !fs::exists(model)) {
    torch::manual_seed(30);
    Trajectron net(tinyConfig());
    scaleParameters(*net, 2.0);
    fs::create_directories(model.parent_path());
    saveTemp(net, model.parent_path());
    saveTemp(net, model.parent_path(), "all5");  // for the deployment test's all5 models
  }
  const Observation obs = walkersObservation(31, 5);
  nlohmann::json now;
  const auto p =
      makeTrajectronPredictor("trajectron", model.string(), "eth", false, NetworkBackend::kEigen);
  for (const auto& traj : p->predict(obs)) {
    for (const auto& step : traj.steps) {
      for (const auto& c : step.components()) {
        const auto& g = c.gaussian;
        now.push_back(
            {c.weight, g.mean().x(), g.mean().y(), g.cov()(0, 0), g.cov()(0, 1), g.cov()(1, 1)});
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
  ASSERT_EQ(want.size(), now.size());
  for (std::size_t i = 0; i < now.size(); ++i) {
    for (std::size_t j = 0; j < 6; ++j) {
      const double a = now[i][j].get<double>(), b = want[i][j].get<double>();
      EXPECT_LE(std::abs(a - b), 1e-5 * std::max(1.0, std::abs(b))) << i << " " << j;
    }
  }
}
