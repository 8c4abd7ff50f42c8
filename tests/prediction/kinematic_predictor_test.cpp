#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "covnav/core/error.h"

#include <cmath>
#include <random>

#include "covnav/prediction/kinematic_predictor.h"

using namespace covnav::prediction;

namespace {
covnav::core::AgentTrack line(int id, Eigen::Vector2d p0, Eigen::Vector2d v, int n) {
  covnav::core::AgentTrack t;
  t.id = id;
  for (int k = 0; k < n; ++k) t.append(0.4 * k, p0 + v * 0.4 * k);
  return t;
}
}  // namespace

TEST(KinematicPredictor, ExtrapolatesAStraightWalkExactly) {
  Observation obs;
  obs.t0_s = 2.8;
  obs.agents = {line(1, {0, 0}, {1.2, -0.3}, 8)};
  for (auto kind : {KinematicMean::kConstantVelocity, KinematicMean::kLinearFit}) {
    KinematicOptions o;
    o.mean = kind;
    const auto pred = KinematicPredictor(o).predict(obs);
    ASSERT_EQ(pred.size(), 1u);
    ASSERT_EQ(pred[0].steps.size(), 12u);
    for (int k = 0; k < 12; ++k) {
      const Eigen::Vector2d truth = Eigen::Vector2d(1.2, -0.3) * (2.8 + 0.4 * (k + 1));
      EXPECT_NEAR((pred[0].steps[k].top().mean() - truth).norm(), 0.0, 1e-9);
    }
    // Variance grows with the horizon and is larger along the heading when long > lat.
    EXPECT_GT(pred[0].steps[11].top().det(), pred[0].steps[0].top().det());
  }
}

TEST(KinematicPredictor, CvUsesLastDisplacementLinearUsesAllSamples) {
  covnav::core::AgentTrack t;
  t.id = 0;
  // Stands for 6 samples, then walks 0.4 m per step for the last one.
  for (int k = 0; k < 7; ++k) t.append(0.4 * k, {0, 0});
  t.append(2.8, {0.4, 0});
  Observation obs;
  obs.t0_s = 2.8;
  obs.agents = {t};
  KinematicOptions cv, lin;
  lin.mean = KinematicMean::kLinearFit;
  const auto pc = KinematicPredictor(cv).predict(obs)[0].steps[0].top().mean();
  const auto pl = KinematicPredictor(lin).predict(obs)[0].steps[0].top().mean();
  EXPECT_NEAR(pc.x(), 0.8, 1e-9);  // 1 m/s from the last displacement
  EXPECT_LT(pl.x(), 0.4);          // the line through all samples is much slower
}

TEST(KinematicPredictor, PredictsShortTracks) {
  Observation obs;
  obs.t0_s = 2.8;
  covnav::core::AgentTrack one, two;
  one.id = 1;
  one.append(2.8, {1, 1});
  two.id = 2;
  two.append(2.4, {0, 0});
  two.append(2.8, {0.5, 0});
  obs.agents = {one, two};
  for (auto kind : {KinematicMean::kConstantVelocity, KinematicMean::kLinearFit}) {
    KinematicOptions o;
    o.mean = kind;
    const auto pred = KinematicPredictor(o).predict(obs);
    ASSERT_EQ(pred.size(), 2u);
    EXPECT_NEAR((pred[0].steps[5].top().mean() - Eigen::Vector2d(1, 1)).norm(), 0.0, 1e-12);
    EXPECT_NEAR(pred[1].steps[0].top().mean().x(), 1.0, 1e-9);
    EXPECT_GT(pred[0].steps[11].top().det(), pred[0].steps[0].top().det());
  }
}

TEST(KinematicPredictor, RejectsBadOptions) {
  KinematicOptions o;
  o.growth.obs_noise_long_m = -1;
  EXPECT_THROW(KinematicPredictor{o}, covnav::Error);
  o = {};
  o.growth.accel_psd_lat = NAN;
  EXPECT_THROW(KinematicPredictor{o}, covnav::Error);
}

TEST(KinematicPredictor, FitRecoversKnownGrowthParameters) {
  // Straight walkers along random headings; observations carry iid noise of sigma_obs, the
  // future deviates from the straight line with the model's velocity and acceleration terms
  // (independent of the observation noise), so the cv error has exactly the model's variance.
  GrowthParams truth;
  truth.obs_noise_long_m = 0.04;
  truth.obs_noise_lat_m = 0.03;
  truth.vel_noise_long_mps = 0.15;
  truth.vel_noise_lat_mps = 0.10;
  truth.vel_noise_per_speed_long = 0.12;
  truth.vel_noise_per_speed_lat = 0.08;
  truth.accel_psd_long = 0.20;
  truth.accel_psd_lat = 0.05;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> z(0.0, 1.0);
  std::uniform_real_distribution<double> ang(0.0, 2 * M_PI), spd(0.8, 1.8);
  std::vector<Window> windows(1);
  auto& w = windows[0];
  w.observation.t0_s = 2.8;
  for (int i = 0; i < 6000; ++i) {
    const double a = ang(rng), s = spd(rng);
    const Eigen::Vector2d u(std::cos(a), std::sin(a)), n(-u.y(), u.x()), v = s * u;
    covnav::core::AgentTrack obs, fut;
    obs.id = fut.id = i;
    for (int k = 0; k < 8; ++k) {
      obs.append(0.4 * k, v * 0.4 * k + truth.obs_noise_long_m * z(rng) * u +
                              truth.obs_noise_lat_m * z(rng) * n);
    }
    // Random-walk velocity and white acceleration integrated on the future grid.
    Eigen::Vector2d dv_long_lat(0, 0), off(0, 0);
    double t_prev = 2.8;
    const double bl = std::sqrt(std::pow(truth.vel_noise_long_mps, 2) +
                                std::pow(truth.vel_noise_per_speed_long * s, 2));
    const double bt = std::sqrt(std::pow(truth.vel_noise_lat_mps, 2) +
                                std::pow(truth.vel_noise_per_speed_lat * s, 2));
    const Eigen::Vector2d vel_off(bl * z(rng), bt * z(rng));  // constant velocity error
    Eigen::Vector2d acc_v(0, 0), acc_p(0, 0);
    for (int k = 0; k < 12; ++k) {
      const double t = 2.8 + 0.4 * (k + 1), h = t - 2.8, dt = t - t_prev;
      // Exact discretization of white acceleration (integrated Wiener process).
      const double ql = truth.accel_psd_long, qt = truth.accel_psd_lat;
      Eigen::Matrix2d q;
      for (int ax = 0; ax < 2; ++ax) {
        const double qq = ax == 0 ? ql : qt;
        q << qq * dt * dt * dt / 3, qq * dt * dt / 2, qq * dt * dt / 2, qq * dt;
        const Eigen::Matrix2d l = q.llt().matrixL();
        const Eigen::Vector2d e = l * Eigen::Vector2d(z(rng), z(rng));
        acc_p[ax] += acc_v[ax] * dt + e[0];
        acc_v[ax] += e[1];
      }
      t_prev = t;
      const Eigen::Vector2d dev = vel_off * h + acc_p;
      fut.append(t, v * t + dev.x() * u + dev.y() * n);
    }
    w.targets.push_back(w.observation.agents.size());
    w.observation.agents.push_back(obs);
    w.future.push_back(fut);
  }
  GrowthFitReport rep;
  const auto fit = fitGrowthParams(KinematicMean::kConstantVelocity, windows, &rep);
  EXPECT_EQ(rep.samples, 6000u);
  EXPECT_NEAR(fit.obs_noise_long_m, truth.obs_noise_long_m, 0.15 * truth.obs_noise_long_m);
  EXPECT_NEAR(fit.obs_noise_lat_m, truth.obs_noise_lat_m, 0.15 * truth.obs_noise_lat_m);
  EXPECT_NEAR(fit.accel_psd_long, truth.accel_psd_long, 0.25 * truth.accel_psd_long);
  // The two velocity terms trade off against each other; their total at the mean speed is
  // identified well.
  const double s2 = 1.3 * 1.3;
  auto total = [s2](double b, double c) { return b * b + c * c * s2; };
  EXPECT_NEAR(total(fit.vel_noise_long_mps, fit.vel_noise_per_speed_long),
              total(truth.vel_noise_long_mps, truth.vel_noise_per_speed_long),
              0.15 * total(truth.vel_noise_long_mps, truth.vel_noise_per_speed_long));
  EXPECT_NEAR(total(fit.vel_noise_lat_mps, fit.vel_noise_per_speed_lat),
              total(truth.vel_noise_lat_mps, truth.vel_noise_per_speed_lat),
              0.15 * total(truth.vel_noise_lat_mps, truth.vel_noise_per_speed_lat));
}
