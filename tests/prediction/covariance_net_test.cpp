// CovarianceNet's network: shapes, masking, positivity, NaN safety, save/load, and a learning
// test on synthetic data with known per-step covariances. Includes the private network header
// (as Ceres' internal tests do), so this file sees libtorch.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdio>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "networks/covariance_net_model.h"

using namespace covnav::prediction::detail;
namespace fs = std::filesystem;

namespace {

CovNetConfig smallConfig() {
  CovNetConfig c;
  c.hidden = 32;
  c.attention = 16;
  c.z_dim = 8;
  c.pos_scale_m = 2.0;
  return c;
}

Batch randomBatch(int64_t n, unsigned seed) {
  torch::manual_seed(seed);
  Batch b;
  const int64_t T = 8, K = 12, P = 12;
  b.obs = torch::randn({n, T, 2}) * 2;
  b.obs_mask = torch::ones({n, T});
  b.obs_mask.narrow(1, 0, 3).select(0, 0).zero_();  // sample 0 has a short history
  b.obs = b.obs * b.obs_mask.unsqueeze(-1);
  b.nb = torch::randn({n, K, T, 2}) * 3;
  b.nb_mask = (torch::rand({n, K, T}) > 0.5).to(torch::kFloat32);
  b.nb_mask.select(0, 1).zero_();  // sample 1 has no neighbour at all
  b.nb = b.nb * b.nb_mask.unsqueeze(-1);
  b.base = torch::randn({n, P, 2});
  b.fut = b.base + 0.3 * torch::randn({n, P, 2});
  b.shift = torch::zeros({n});
  return b;
}

void expectSame(const CovOut& a, const CovOut& b) {
  EXPECT_TRUE(torch::equal(a.sx, b.sx));
  EXPECT_TRUE(torch::equal(a.sy, b.sy));
  EXPECT_TRUE(torch::equal(a.rho, b.rho));
}

}  // namespace

TEST(CovarianceNet, ShapesAndPaddedNeighboursChangeNothing) {
  CovNet net(smallConfig());
  net->eval();
  torch::NoGradGuard ng;
  Batch b = randomBatch(5, 1);
  const auto c = net->infer(b, false);
  EXPECT_EQ(c.sx.sizes(), (std::vector<int64_t>{5, 12}));
  EXPECT_EQ(c.rho.sizes(), (std::vector<int64_t>{5, 12}));
  // Garbage in masked neighbour slots (and in masked steps of present neighbours) changes nothing.
  Batch noisy = b;
  noisy.nb = b.nb + torch::randn(b.nb.sizes()) * 100 * (1 - b.nb_mask).unsqueeze(-1);
  expectSame(c, net->infer(noisy, false));
  // Moving a real neighbour does change the output.
  Batch moved = b;
  moved.nb = b.nb + 5.0 * b.nb_mask.unsqueeze(-1);
  EXPECT_FALSE(torch::equal(c.sx, net->infer(moved, false).sx));
}

TEST(CovarianceNet, SigmaPositiveRhoInsideAndNoNanOnExtremeInputs) {
  CovNet net(smallConfig());
  net->eval();
  torch::NoGradGuard ng;
  for (double scale : {0.0, 1e-6, 1.0, 1e4}) {
    Batch b = randomBatch(6, 2);
    b.obs = b.obs * scale;
    b.nb = b.nb * scale;
    b.base = b.base * scale;
    b.fut = b.fut * scale;
    const auto c = net->infer(b, false);
    EXPECT_TRUE(torch::all(c.sx > 0).item<bool>()) << scale;
    EXPECT_TRUE(torch::all(c.sy > 0).item<bool>()) << scale;
    EXPECT_TRUE(torch::all(c.rho.abs() < 1).item<bool>()) << scale;
    const auto nll = gaussianNll(c, b.fut - b.base);
    EXPECT_TRUE(torch::all(torch::isfinite(nll)).item<bool>()) << scale;
    auto gen = at::make_generator<at::CPUGeneratorImpl>(3);
    EXPECT_TRUE(torch::isfinite(covnetLoss(net, b, gen, 0, true)).item<bool>()) << scale;
  }
}

TEST(CovarianceNet, SaveLoadGivesIdenticalOutputs) {
  CovNet a(smallConfig());
  a->eval();
  const auto path =
      (fs::temp_directory_path() / ("covnet_" + std::to_string(getpid()) + ".pt")).string();
  saveModelFile(path, {{"format_version", kModelFormatVersion}, {"model", "covnet"}}, *a);
  CovNet b(smallConfig());
  loadModelWeights(path, *b);
  b->eval();
  torch::NoGradGuard ng;
  const Batch batch = randomBatch(4, 5);
  expectSame(a->infer(batch, false), b->infer(batch, false));
  fs::remove(path);
}

TEST(CovarianceNet, ShortTrainingRecoversKnownHeteroscedasticCovariances) {
  // Straight walkers; the future scatters around the known mean (the base) with per-step
  // standard deviations that grow with the horizon and with the walker's speed, and a fixed
  // correlation: sigma_x = (0.05 + 0.04 k) (0.5 + speed), sigma_y = 0.6 sigma_x, rho = 0.4.
  auto make = [](int64_t n, unsigned seed, torch::Tensor* sx_true, torch::Tensor* sy_true) {
    torch::manual_seed(seed);
    // Lone walkers: one masked neighbour slot keeps the attention path in the graph without
    // encoding twelve empty ones per walker (most of this test's time before).
    const int64_t T = 8, K = 1, P = 12;
    const auto speed = torch::rand({n}) * 1.5;
    const auto ang = torch::rand({n}) * 2 * M_PI;
    const auto v = torch::stack({torch::cos(ang), torch::sin(ang)}, -1) * speed.unsqueeze(-1);
    const auto ts = torch::arange(-(T - 1), 1).to(torch::kFloat32) * 0.4;  // [T]
    const auto tf = torch::arange(1, P + 1).to(torch::kFloat32) * 0.4;     // [P]
    Batch b;
    b.obs = ts.view({1, T, 1}) * v.unsqueeze(1);
    b.obs_mask = torch::ones({n, T});
    b.nb = torch::zeros({n, K, T, 2});
    b.nb_mask = torch::zeros({n, K, T});
    b.shift = torch::zeros({n});
    b.base = tf.view({1, P, 1}) * v.unsqueeze(1);
    const auto k = torch::arange(1, P + 1).to(torch::kFloat32);
    *sx_true = (0.05 + 0.04 * k).unsqueeze(0) * (0.5 + speed).unsqueeze(1);  // [n,P]
    *sy_true = 0.6 * *sx_true;
    const double rho = 0.4;
    const auto z1 = torch::randn({n, P}), z2 = torch::randn({n, P});
    const auto ex = *sx_true * z1;
    const auto ey = *sy_true * (rho * z1 + std::sqrt(1 - rho * rho) * z2);
    b.fut = b.base + torch::stack({ex, ey}, -1);
    return b;
  };
  torch::Tensor sx_tr, sy_tr, sx_va, sy_va;
  const Batch train = make(4000, 11, &sx_tr, &sy_tr);
  const Batch val = make(1000, 12, &sx_va, &sy_va);
  auto cfg = smallConfig();
  cfg.pos_scale_m = 1.0;
  torch::set_num_threads(2);
  torch::manual_seed(4);
  CovNet net(cfg);
  TrainLoopConfig lc;
  lc.epochs = 8;
  lc.batch_size = 128;
  lc.lr = 3e-3;
  lc.progress = false;
  lc.seed = 4;
  auto loss = [&](const Batch& b, torch::Generator& gen, int epoch) {
    return covnetLoss(net, b, gen, epoch, /*augment=*/false);
  };
  auto validate = [&]() {
    return gaussianNll(net->infer(val, false), val.fut - val.base).mean().item<double>();
  };
  runTrainLoop(*net, train, loss, validate, lc);
  torch::NoGradGuard ng;
  const auto c = net->infer(val, false);
  const double ex = ((c.sx - sx_va).abs() / sx_va).mean().item<double>();
  const double ey = ((c.sy - sy_va).abs() / sy_va).mean().item<double>();
  const double er = (c.rho - 0.4).abs().mean().item<double>();
  std::printf("short training: sigma_x %.4f, sigma_y %.4f, rho %.4f\n", ex, ey, er);
  EXPECT_LT(ex, 0.15) << "mean relative error of sigma_x";
  EXPECT_LT(ey, 0.15) << "mean relative error of sigma_y";
  EXPECT_LT(er, 0.15) << "mean absolute error of rho";
}
