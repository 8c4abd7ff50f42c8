// OgsmPredictor (<base>_ogsm): every revealed outcome is absorbed once, from any thread; the
// predictions it holds awaiting their outcome stay bounded; an outcome it did not predict is
// ignored. (Private header: calibrated_predictors.h.)
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "calibration/calibrated_predictors.h"
#include "common/test_data.h"
#include "covnav/core/error.h"
#include "covnav/prediction/calibration.h"
#include "covnav/prediction/predictor_registry.h"
#include "covnav/prediction/scale_mixture.h"

using namespace covnav::prediction;
using covnav::prediction::detail::CalibrationModel;
using covnav::prediction::detail::OgsmPredictor;

namespace {

/// Five straight walkers with ids id0.., observed for 8 frames up to t0.
Observation walkers(double t0_s, int id0) {
  Observation obs;
  obs.t0_s = t0_s;
  for (int a = 0; a < 5; ++a) {
    covnav::core::AgentTrack track;
    track.id = id0 + a;
    for (int f = 0; f < 8; ++f) {
      const double t = t0_s - 0.4 * (7 - f);
      track.append(t, {0.3 * a + 1.1 * t, 0.5 * a + 0.2 * t});
    }
    obs.agents.push_back(track);
  }
  return obs;
}

std::unique_ptr<OgsmPredictor> makeCvOgsm(bool incremental = false) {
  PredictorConfig config;
  config.models_dir = COVNAV_TEST_MODELS_DIR;
  config.model_set = "eth";
  auto gsm_model = detail::loadCalibrationModel(
      calibrationModelPath(config.models_dir, "cv", "gsm", "eth"), "gsm", "cv", "eth");
  CalibrationModel om = gsm_model;
  om.method = "ogsm";
  om.prior_strength = 50.0;
  auto gsm = std::make_unique<detail::GsmPredictor>(
      "cv_gsm", PredictorRegistry::instance().create("cv", config), gsm_model);
  return std::make_unique<OgsmPredictor>(incremental ? "cv_igsm" : "cv_ogsm", std::move(gsm), om,
                                         incremental);
}

std::vector<Eigen::Vector2d> truthOf(const covnav::core::PredictedTrajectory& p,
                                     std::mt19937_64& rng) {
  std::normal_distribution<double> z(0.0, 0.3);
  std::vector<Eigen::Vector2d> y;
  for (const auto& s : p.steps) y.push_back(s.top().mean() + Eigen::Vector2d(z(rng), z(rng)));
  return y;
}

}  // namespace

class OgsmBothUpdaters : public ::testing::TestWithParam<bool> {};

TEST_P(OgsmBothUpdaters, AbsorbsEveryOutcomeOnceFromConcurrentThreads) {
  COVNAV_REQUIRE_FILE(std::string(COVNAV_TEST_MODELS_DIR) + "/cv_gsm_eth.json");
  auto ogsm = makeCvOgsm(GetParam());
  constexpr int kThreads = 4, kRounds = 30;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      std::mt19937_64 rng(t);
      for (int i = 0; i < kRounds; ++i) {
        const auto preds = ogsm->predict(walkers(3.0 + 0.4 * i, 100 * t));
        for (const auto& p : preds) ogsm->reveal(p, truthOf(p, rng));
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(ogsm->absorbed(), static_cast<std::size_t>(kThreads * kRounds * 5 * 12));
  EXPECT_EQ(ogsm->unmatched(), 0u);
  EXPECT_EQ(ogsm->pending(), 0u);
  // The truths were 0.3 m off the mean at every step: the early steps' weight moves to the
  // scales that hold that (wider than cv's first-step covariance), away from the prior.
  const auto w = ogsm->weightsOf(0, 0);
  double sum = 0.0;
  for (double x : w) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  ogsm->reset();
  EXPECT_EQ(ogsm->absorbed(), 0u);
  EXPECT_NE(ogsm->weightsOf(0, 0), w);
}

TEST_P(OgsmBothUpdaters, LearnsEachStepOnceWhenRevealedStepByStep) {
  // revealSoFar() with growing prefixes, then reveal() of the whole outcome, learns every step
  // once: the weights equal those of one whole reveal, a prefix revealed again adds nothing, and
  // the prediction stays held until reveal().
  COVNAV_REQUIRE_FILE(std::string(COVNAV_TEST_MODELS_DIR) + "/cv_gsm_eth.json");
  auto whole = makeCvOgsm(GetParam()), steps = makeCvOgsm(GetParam());
  const auto preds = whole->predict(walkers(3.0, 0));
  ASSERT_EQ(steps->predict(walkers(3.0, 0)).size(), preds.size());
  std::mt19937_64 rng(9);
  std::vector<std::vector<Eigen::Vector2d>> truths;
  for (const auto& p : preds) truths.push_back(truthOf(p, rng));
  for (std::size_t i = 0; i < preds.size(); ++i) whole->reveal(preds[i], truths[i]);
  const auto prefix = [&](std::size_t i, std::size_t n) {
    return std::vector<Eigen::Vector2d>(truths[i].begin(), truths[i].begin() + n);
  };
  for (std::size_t n : {std::size_t{3}, std::size_t{3}, std::size_t{8}}) {
    for (std::size_t i = 0; i < preds.size(); ++i) steps->revealSoFar(preds[i], prefix(i, n));
  }
  EXPECT_EQ(steps->absorbed(), preds.size() * 8);
  EXPECT_EQ(steps->pending(), preds.size());
  for (int k = 0; k < 3; ++k) EXPECT_EQ(steps->weightsOf(0, k), whole->weightsOf(0, k)) << k;
  EXPECT_NE(steps->weightsOf(0, 10), whole->weightsOf(0, 10));  // not revealed yet
  for (std::size_t i = 0; i < preds.size(); ++i) steps->reveal(preds[i], truths[i]);
  EXPECT_EQ(steps->absorbed(), whole->absorbed());
  EXPECT_EQ(steps->pending(), 0u);
  EXPECT_EQ(steps->unmatched(), 0u);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(steps->weightsOf(0, k), whole->weightsOf(0, k)) << k;
}

INSTANTIATE_TEST_SUITE_P(OgsmPredictor, OgsmBothUpdaters, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "igsm" : "ogsm"; });

TEST(OgsmPredictor, IncrementalUpdaterLearnsOnlyFromRevealedOutcomes) {
  // <base>_igsm: predictions made before any outcome is revealed use the prior law whatever
  // they observe; once outcomes are revealed its weights are exactly those of an
  // IncrementalScaleMixture fed the same base Gaussians and truths, and nothing else.
  COVNAV_REQUIRE_FILE(std::string(COVNAV_TEST_MODELS_DIR) + "/cv_gsm_eth.json");
  auto igsm = makeCvOgsm(true);
  const auto w0 = igsm->weightsOf(0, 0);
  const auto first = igsm->predict(walkers(3.0, 0));
  const auto second = igsm->predict(walkers(3.4, 10));  // nothing revealed: the same law
  EXPECT_EQ(igsm->weightsOf(0, 0), w0);
  EXPECT_EQ(igsm->absorbed(), 0u);
  ASSERT_EQ(first[0].steps[0].size(), second[0].steps[0].size());
  for (std::size_t c = 0; c < first[0].steps[0].size(); ++c) {
    EXPECT_EQ(first[0].steps[0].components()[c].weight, second[0].steps[0].components()[c].weight);
  }
  std::mt19937_64 rng(3);
  std::vector<std::vector<Eigen::Vector2d>> truths;
  for (const auto& p : first) truths.push_back(truthOf(p, rng));
  for (std::size_t i = 0; i < first.size(); ++i) igsm->reveal(first[i], truths[i]);
  EXPECT_EQ(igsm->absorbed(), first.size() * 12);
  EXPECT_NE(igsm->weightsOf(0, 0), w0);
  // The same updater fed directly with cv's Gaussians (the base of cv_gsm) and the truths, per
  // step in reveal order (the walkers move: motion class 0), with the gsm law as the prior.
  PredictorConfig config;
  config.models_dir = COVNAV_TEST_MODELS_DIR;
  config.model_set = "eth";
  const auto gsm_model = detail::loadCalibrationModel(
      calibrationModelPath(config.models_dir, "cv", "gsm", "eth"), "gsm", "cv", "eth");
  const detail::GsmPredictor gsm("cv_gsm", PredictorRegistry::instance().create("cv", config),
                                 gsm_model);
  const auto base = PredictorRegistry::instance().create("cv", config)->predict(walkers(3.0, 0));
  OnlineScaleMixtureOptions o;
  o.prior_strength = 50.0;
  o.forgetting = gsm_model.forgetting;
  o.window = gsm_model.window;
  o.uniform_share = gsm_model.uniform_share;
  o.em_iterations = gsm_model.em_iterations;
  o.floor_m = gsm_model.sigma_floor_m;
  for (int k = 0; k < 12; ++k) {
    IncrementalScaleMixture direct(gsm.law(0, k), o);
    for (std::size_t i = 0; i < base.size(); ++i)
      direct.update(base[i].steps[k].top(), truths[i][k]);
    const auto w = igsm->weightsOf(0, k);
    for (std::size_t j = 0; j < w.size(); ++j) EXPECT_NEAR(w[j], direct.weights()[j], 1e-15) << k;
  }
  // The second batch is still pending; an outcome revealed again is not absorbed twice.
  EXPECT_EQ(igsm->pending(), second.size());
  igsm->reveal(first[0], truths[0]);
  EXPECT_EQ(igsm->unmatched(), 1u);
}

TEST(OgsmPredictor, HoldsBoundedMemoryAndIgnoresOutcomesItDidNotPredict) {
  COVNAV_REQUIRE_FILE(std::string(COVNAV_TEST_MODELS_DIR) + "/cv_gsm_eth.json");
  auto ogsm = makeCvOgsm();
  std::mt19937_64 rng(7);
  const auto first = ogsm->predict(walkers(3.0, 0));
  const int rounds = static_cast<int>(OgsmPredictor::kMaxPending / 5) + 10;
  std::vector<covnav::core::PredictedTrajectory> last;
  for (int i = 1; i <= rounds; ++i) last = ogsm->predict(walkers(3.0 + 0.4 * i, 0));
  EXPECT_EQ(ogsm->pending(), OgsmPredictor::kMaxPending);
  ogsm->reveal(first[0], truthOf(first[0], rng));  // forgotten: the oldest went first
  EXPECT_EQ(ogsm->unmatched(), 1u);
  auto other = last[1];
  other.steps[0] = covnav::core::GaussianMixture2(covnav::core::Gaussian2(
      other.steps[0].top().mean() + Eigen::Vector2d(1, 0), other.steps[0].top().cov()));
  ogsm->reveal(other, truthOf(other, rng));  // not the prediction it made
  EXPECT_EQ(ogsm->unmatched(), 2u);
  EXPECT_EQ(ogsm->absorbed(), 0u);
  ogsm->reveal(last[0], truthOf(last[0], rng));
  EXPECT_EQ(ogsm->absorbed(), 12u);
  EXPECT_EQ(ogsm->pending(), OgsmPredictor::kMaxPending - 1);
  ogsm->reveal(last[0], truthOf(last[0], rng));  // revealed twice: absorbed once
  EXPECT_EQ(ogsm->absorbed(), 12u);
  EXPECT_THROW(ogsm->reveal(last[2], {Eigen::Vector2d(std::nan(""), 0.0)}), covnav::Error);
}
