// The closed loop's people tracker (scenarios/src/closed_loop/tracker_model.h): each imperfection
// measured on many detections against the rate or bound it was given.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "closed_loop/tracker_model.h"
#include "covnav/core/error.h"

namespace covnav::scenarios::detail {
namespace {

/// `n` people standing in a row at x = 1 .. n m, y = 0, seen every 0.4 s from 0 to t1.
std::vector<core::AgentTrack> standingRow(int n, double t1) {
  std::vector<core::AgentTrack> out;
  for (int i = 1; i <= n; ++i) {
    core::AgentTrack a;
    a.id = i;
    for (int k = 0; 0.4 * k <= t1 + 1e-9; ++k) a.append(0.4 * k, {double(i), 0.0});
    out.push_back(a);
  }
  return out;
}

const TrackerModel::RobotAt kAtOrigin = [](double) { return Eigen::Vector2d(0.0, 0.0); };

TEST(TrackerModel, ThePerfectTrackerReportsTheTruth) {
  TrackerModel tracker(TrackerOptions{}, 1, 0.4);
  const auto truth = standingRow(5, 8.0);
  const auto seen = tracker.observe(truth, 8.0, kAtOrigin);
  ASSERT_EQ(seen.size(), truth.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].t_s, truth[i].t_s);
    EXPECT_EQ(seen[i].p_world, truth[i].p_world);
  }
}

TEST(TrackerModel, NoiseHasTheGivenSigmaAndStaysPutAcrossCycles) {
  TrackerOptions o;
  o.noise_m = 0.1;
  TrackerModel tracker(o, 7, 0.4);
  const auto truth = standingRow(200, 40.0);
  const auto seen = tracker.observe(truth, 40.0, kAtOrigin);
  const auto again = tracker.observe(truth, 40.0, kAtOrigin);
  double sum2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < seen.size(); ++i)
    for (std::size_t k = 0; k < seen[i].size(); ++k) {
      const Eigen::Vector2d e = seen[i].p_world[k] - truth[i].p_world[k];
      sum2 += e.squaredNorm();
      n += 2;
      EXPECT_EQ(seen[i].p_world[k], again[i].p_world[k]);
    }
  ASSERT_EQ(n, 2u * 200u * 101u);
  // The bias of a person over 40 s is a few samples of a slow process: sigma within 10 %.
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.1, 0.01);
}

TEST(TrackerModel, MissesTheGivenShareOfDetections) {
  TrackerOptions o;
  o.dropout = 0.3;
  TrackerModel tracker(o, 3, 0.4);
  const auto truth = standingRow(100, 40.0);
  std::size_t kept = 0;
  for (const auto& a : tracker.observe(truth, 40.0, kAtOrigin)) kept += a.size();
  const double missed = 1.0 - kept / (100.0 * 101.0);
  EXPECT_NEAR(missed, 0.3, 0.02);  // 10,100 detections: 4.5 standard errors
}

TEST(TrackerModel, ReportsNothingNewerThanItsLatency) {
  TrackerOptions o;
  o.latency_ms = 300.0;
  TrackerModel tracker(o, 3, 0.4);
  EXPECT_DOUBLE_EQ(tracker.extraHistoryS(), 0.3);
  const auto truth = standingRow(3, 8.0);
  for (const double t : {8.0, 7.8, 7.6}) {
    const auto seen = tracker.observe(truth, t, kAtOrigin);
    ASSERT_EQ(seen.size(), 3u);
    for (const auto& a : seen) {
      EXPECT_LE(a.t_s.back(), t - 0.3 + 1e-9);
      EXPECT_GT(a.t_s.back(), t - 0.3 - 0.4);
    }
  }
}

TEST(TrackerModel, SeesNobodyBeyondItsRange) {
  TrackerOptions o;
  o.range_m = 6.0;
  TrackerModel tracker(o, 3, 0.4);
  // The robot drives along +x at 1 m/s from x = 0: person i is seen while |i - t| <= 6.
  const TrackerModel::RobotAt driving = [](double t) { return Eigen::Vector2d(t, 0.0); };
  const auto truth = standingRow(20, 10.0);
  std::set<int> ids;
  for (const auto& a : tracker.observe(truth, 10.0, driving)) {
    ids.insert(a.id);
    for (std::size_t k = 0; k < a.size(); ++k)
      EXPECT_LE((a.p_world[k] - driving(a.t_s[k])).norm(), 6.0 + 1e-9);
  }
  EXPECT_EQ(ids.size(), 16u);  // 1 .. 16: person 16 is seen from t = 10 on
  EXPECT_EQ(*ids.rbegin(), 16);
}

TEST(TrackerModel, InventsGhostsAtTheGivenRateNearTheRobot) {
  TrackerOptions o;
  o.ghosts_per_s = 2.0;
  TrackerModel tracker(o, 5, 0.4);
  std::map<int, core::AgentTrack> ghosts;
  for (int k = 0; k <= 500; ++k) {  // 200 s of cycles
    const double t = 0.4 * k;
    for (const auto& a : tracker.observe({}, t, kAtOrigin)) {
      EXPECT_LT(a.id, 0);
      ghosts[a.id] = a;
    }
  }
  // 400 expected, Poisson: within 4 standard deviations (80).
  EXPECT_NEAR(static_cast<double>(ghosts.size()), 400.0, 80.0);
  for (const auto& [id, a] : ghosts) {
    EXPECT_LE(a.t_s.back() - a.t_s.front(), 1.2 + 1e-9);
    EXPECT_GE(a.p_world.front().norm(), 1.0 - 1e-9);
    EXPECT_LE(a.p_world.front().norm(), 4.0 + 1e-9);
  }
}

TEST(TrackerModel, RefusesBadOptions) {
  TrackerOptions o;
  o.dropout = 1.0;
  EXPECT_THROW(TrackerModel(o, 1, 0.4), Error);
  EXPECT_THROW(TrackerModel(TrackerOptions{}, 1, 0.0), Error);
  o = {};
  EXPECT_FALSE(o.active());
  EXPECT_EQ(o.describe(), "");
  o.noise_m = 0.1;
  o.ghosts_per_s = 1.0;
  EXPECT_TRUE(o.active());
  EXPECT_EQ(o.describe(), "noise 0.1 m, ghosts 1/s");
}

}  // namespace
}  // namespace covnav::scenarios::detail
