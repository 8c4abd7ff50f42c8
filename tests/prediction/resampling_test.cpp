#include "covnav/prediction/resampling.h"

#include <gtest/gtest.h>

#include <cmath>

#include "covnav/core/error.h"
#include "covnav/prediction/predictor_registry.h"

using namespace covnav::prediction;
using covnav::core::AgentTrack;

namespace {

/// A walker on a curved path sampled every `dt` seconds over [t_begin, t_end].
Eigen::Vector2d curved(double t) { return {1.1 * t, 0.5 * std::sin(0.4 * t)}; }
Eigen::Vector2d straight(double t) { return {1.1 * t, 0.3 * t}; }
AgentTrack sampled(int id, double t_begin, double t_end, double dt,
                   Eigen::Vector2d (*path)(double) = curved) {
  AgentTrack t;
  t.id = id;
  for (int k = 0; t_begin + k * dt <= t_end + 1e-9; ++k)
    t.append(t_begin + k * dt, path(t_begin + k * dt));
  return t;
}

}  // namespace

TEST(Resampling, TrackOnTheGridComesBackUnchanged) {
  AgentTrack t;
  t.id = 4;
  for (int k = 0; k < 12; ++k) t.append(0.4 * k, {0.3 * k + 0.01 * k * k, -0.2 * k});
  const double t0 = 0.4 * 9;
  const AgentTrack r = resampleTrack(t, t0);
  ASSERT_EQ(r.size(), 8u);
  EXPECT_EQ(r.id, 4);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(r.t_s[i], t0 - 0.4 * (7 - static_cast<double>(i)), 1e-12);
    EXPECT_EQ(r.p_world[i], t.p_world[i + 2]) << i;  // the exact samples, nothing interpolated
  }
}

TEST(Resampling, OffRateTrackLandsOnTheGridByInterpolation) {
  // 8.3 Hz (0.12 s), so that most grid times fall between samples; t0 is the latest sample.
  const AgentTrack t = sampled(1, 0.03, 6.0, 0.12);
  const double t0 = 0.03 + 0.12 * 41;
  const AgentTrack r = resampleTrack(t, t0);
  ASSERT_EQ(r.size(), 8u);
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double want_t = t0 - 0.4 * (7 - static_cast<double>(i));
    EXPECT_NEAR(r.t_s[i], want_t, 1e-12);
    // Linear interpolation of a smooth path 0.12 s apart: within its curvature error.
    EXPECT_LT((r.p_world[i] - curved(want_t)).norm(), 1e-3) << i;
    // and exactly the interpolation of the two neighbouring samples.
    const int a = static_cast<int>(std::floor((want_t - 0.03) / 0.12 + 1e-9));
    const double ta = t.t_s[a], tb = t.t_s[a + 1];
    const double w = (want_t - ta) / (tb - ta);
    EXPECT_NEAR((r.p_world[i] - ((1 - w) * t.p_world[a] + w * t.p_world[a + 1])).norm(), 0.0,
                1e-12);
  }
}

TEST(Resampling, NothingAfterT0AndNoInterpolationAcrossLongGaps) {
  AgentTrack t;
  t.id = 2;
  t.append(0.0, {0, 0});
  t.append(0.8, {0.8, 0});
  t.append(3.0, {3.0, 0});  // a 2.2 s gap: longer than max_gap_s
  t.append(3.3, {3.3, 0});
  t.append(3.7, {-50, 0});  // after t0
  GridOptions o;
  o.max_gap_s = 1.0;
  const AgentTrack r = resampleTrack(t, 3.3, o);
  // Grid 0.5 .. 3.3: 0.5 lies in the first piece; 0.9 .. 2.9 in the gap; 3.3 is a sample.
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r.t_s[0], 0.5, 1e-12);
  EXPECT_NEAR(r.p_world[0].x(), 0.5, 1e-12);
  EXPECT_NEAR(r.t_s[1], 3.3, 1e-12);
  EXPECT_EQ(r.p_world[1], Eigen::Vector2d(3.3, 0));
  // With t0 between two samples the later one is the future: no grid sample at t0.
  const AgentTrack before = resampleTrack(t, 3.1, o);
  ASSERT_FALSE(before.empty());
  EXPECT_LT(before.t_s.back(), 3.1 - 1e-6);
  for (const auto& p : before.p_world) EXPECT_GE(p.x(), 0.0);
}

TEST(Resampling, ShortTracksKeepTheirLatestSampleOnTheNearestGridTime) {
  AgentTrack one;
  one.id = 7;
  one.append(4.93, {1, 2});
  AgentTrack r = resampleTrack(one, 5.0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r.t_s[0], 5.0, 1e-12);
  EXPECT_EQ(r.p_world[0], Eigen::Vector2d(1, 2));
  AgentTrack between;  // two samples strictly between the grid times 4.6 and 5.0
  between.id = 8;
  between.append(4.65, {0, 0});
  between.append(4.75, {0.1, 0});
  r = resampleTrack(between, 5.0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r.t_s[0], 4.6, 1e-12);
  EXPECT_EQ(r.p_world[0], Eigen::Vector2d(0.1, 0));
  AgentTrack stale;  // last seen long before the first grid time: left out
  stale.id = 9;
  stale.append(0.5, {0, 0});
  EXPECT_TRUE(resampleTrack(stale, 5.0).empty());
  GridOptions bad;
  bad.dt_s = 0;
  EXPECT_THROW(resampleTrack(one, 5.0, bad), covnav::Error);
}

TEST(Resampling, TenHertzSceneWithShortAgentsPredictsLikeItsGridVersion) {
  // Agents seen for 0.4 .. 2.8 s before t0 (2 .. 8 grid samples).
  const double t0 = 6.0;
  std::vector<AgentTrack> tracks_10hz, tracks_grid;
  for (int n = 2; n <= 8; ++n) {
    const double begin = t0 - 0.4 * (n - 1);
    // Straight walks, so that interpolation is exact and both versions are the same walk; the
    // fast track at 0.12 s ends its history at t0 and goes on after it.
    AgentTrack fast;
    fast.id = n;
    const int m_first = static_cast<int>(std::ceil(0.4 * (n - 1) / 0.12));
    for (int m = m_first; m >= -8; --m) fast.append(t0 - 0.12 * m, straight(t0 - 0.12 * m));
    AgentTrack grid = sampled(n, begin, t0, 0.4, straight);
    for (auto& p : fast.p_world) p += Eigen::Vector2d(0, 3.0 * n);
    for (auto& p : grid.p_world) p += Eigen::Vector2d(0, 3.0 * n);
    tracks_10hz.push_back(fast);
    tracks_grid.push_back(grid);
  }
  const Observation obs = resampleObservation(tracks_10hz, t0);
  ASSERT_EQ(obs.agents.size(), 7u);
  for (std::size_t i = 0; i < obs.agents.size(); ++i) {
    EXPECT_EQ(obs.agents[i].size(), tracks_grid[i].size()) << "agent with " << i + 2 << " samples";
    for (std::size_t k = 0; k < obs.agents[i].size(); ++k) {
      EXPECT_LT((obs.agents[i].p_world[k] - tracks_grid[i].p_world[k]).norm(), 1e-9);
    }
  }
  Observation grid_obs = obs;
  grid_obs.agents = tracks_grid;
  for (const char* name : {"cv", "linear", "sfm_cvgoal", "covnet", "covnet_cv"}) {
    const auto p = makePredictor(name, COVNAV_TEST_MODELS_DIR, "all5");
    const auto a = p->predict(obs), b = p->predict(grid_obs);
    ASSERT_EQ(a.size(), 7u) << name;
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (std::size_t k = 0; k < a[i].steps.size(); ++k) {
        EXPECT_TRUE(a[i].steps[k].top().cov().allFinite()) << name;
        EXPECT_LT((a[i].steps[k].top().mean() - b[i].steps[k].top().mean()).norm(), 1e-6) << name;
      }
    }
  }
}
