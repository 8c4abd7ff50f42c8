// Tests of the synthetic crowds: simulation, their observation at another rate (plan once),
// sampled collisions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "covnav/scenarios/plan_once.h"  // observeAt
#include "covnav/scenarios/synthetic_crowd.h"

namespace covnav::scenarios {
namespace {

TEST(SyntheticCrowd, SimulationKeepsItsPopulationAndIsSeeded) {
  CrowdSimulationOptions o;
  o.pattern = "crossing";
  o.pedestrians = 12;
  o.duration_s = 30.0;
  const core::Scene a = simulateCrowd({-8, -6}, {8, 6}, {}, o);
  const core::Scene b = simulateCrowd({-8, -6}, {8, 6}, {}, o);
  ASSERT_EQ(a.agents.size(), b.agents.size());
  EXPECT_GE(a.agents.size(), 12u);
  EXPECT_EQ(a.agents[3].p_world.back(), b.agents[3].p_world.back());
  // Present at t: every walker of the moment, plus one replaced within the last step (a
  // tracker still holds it): 12 to 24 tracks, each seen within 0.4 s before t.
  const auto obs = observeAt(a, 20.0);
  EXPECT_GE(obs.agents.size(), 12u);
  EXPECT_LE(obs.agents.size(), 24u);
  for (const auto& tr : obs.agents) {
    EXPECT_LE(tr.t_s.back(), 20.0 + 1e-9);
    EXPECT_LE(tr.size(), 8u);
  }
  // Walkers move at pedestrian speeds.
  const auto& t = a.agents[0];
  if (t.size() > 2) {
    const double v = (t.p_world[2] - t.p_world[1]).norm() / (t.t_s[2] - t.t_s[1]);
    EXPECT_LT(v, 2.5);
  }
}

TEST(SyntheticCrowd, WalkersFromOutsideComeInThroughTheOpenings) {
  // entry "outside" in the crossing hall with doorways (scenarios/data/crossing.yaml): every
  // walker created after t = 0 is first seen kOutsideEntryM beyond an edge, none through a wall;
  // with entry "edge" (the default) they appear 0.6 m inside it, also next to the walls.
  using core::SegmentObstacle;
  const std::vector<core::Obstacle> walls = {
      SegmentObstacle{{-8, -6}, {-3.8, -6}, 0.2}, SegmentObstacle{{3.8, -6}, {8, -6}, 0.2},
      SegmentObstacle{{-8, 6}, {-3.8, 6}, 0.2}, SegmentObstacle{{3.8, 6}, {8, 6}, 0.2}};
  CrowdSimulationOptions o;
  o.pattern = "crossing";
  o.pedestrians = 16;
  o.duration_s = 120.0;
  o.entry = "outside";
  EXPECT_EQ(o.validate(), "");
  const core::Scene s = simulateCrowd({-8, -6}, {8, 6}, walls, o);
  const auto beyond = [](const Eigen::Vector2d& p) {
    return std::max({-8.0 - p.x(), p.x() - 8.0, -6.0 - p.y(), p.y() - 6.0});
  };
  int late = 0, through_doorway = 0;
  for (const auto& tr : s.agents) {
    for (const auto& p : tr.p_world) {
      // No sample inside a wall: within 0.1 m of the line y = +-6 outside the doorways.
      if (std::abs(p.x()) > 3.8) EXPECT_GT(std::abs(std::abs(p.y()) - 6.0), 0.1) << p.transpose();
    }
    if (tr.t_s.front() < 1e-9) continue;  // the initial walkers, spread along their ways
    ++late;
    EXPECT_NEAR(beyond(tr.p_world.front()), kOutsideEntryM, 0.5) << tr.p_world.front().transpose();
    if (std::abs(tr.p_world.front().y()) > 6.0) {
      ++through_doorway;
      EXPECT_LT(std::abs(tr.p_world.front().x()), 3.8);
    }
  }
  EXPECT_GT(late, 20);
  EXPECT_GT(through_doorway, 5);  // the stream across the hall comes in through the doorways
  o.entry = "edge";
  const core::Scene e = simulateCrowd({-8, -6}, {8, 6}, walls, o);
  int inside = 0;
  for (const auto& tr : e.agents)
    if (tr.t_s.front() > 1e-9 && std::abs(beyond(tr.p_world.front()) + 0.6) < 0.3) ++inside;
  EXPECT_GT(inside, 20);
  o.entry = "door";
  EXPECT_NE(o.validate().find("unknown crowd entry 'door' (known: edge, outside)"),
            std::string::npos);
}

TEST(SyntheticCrowd, ObservationResamplesAnotherRate) {
  // A track at 10 Hz moving at 1 m/s along x: the observation lies on the 0.4 s grid.
  core::Scene scene;
  core::AgentTrack tr;
  tr.id = 4;
  for (int i = 0; i <= 50; ++i) tr.append(0.1 * i, {0.1 * i, 0.0});
  scene.agents.push_back(tr);
  const auto obs = observeAt(scene, 4.95);
  ASSERT_EQ(obs.agents.size(), 1u);
  // The grid 4.95 - 0.4 k: the sample at 5.0 s is the future, so t0 itself lies after the
  // track's newest sample (4.9 s) and stays empty; the 7 earlier grid times are interpolated.
  ASSERT_EQ(obs.agents[0].size(), 7u);
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_NEAR(obs.agents[0].t_s[k], 4.95 - 0.4 * (7 - k), 1e-9);
    EXPECT_NEAR(obs.agents[0].p_world[k].x(), obs.agents[0].t_s[k], 1e-9);
  }
  // An agent last seen more than a step before t has left: not observed.
  EXPECT_TRUE(observeAt(scene, 6.0).agents.empty());
}

TEST(SyntheticCrowd, SampledCollisionFindsClosestApproachBetweenSamples) {
  core::PredictedTrajectory p;
  p.agent_id = 1;
  p.t0_s = 0.0;
  p.dt_s = 0.4;
  p.steps.emplace_back(core::Gaussian2({0.0, 0.0}, Eigen::Matrix2d::Identity()));
  p.steps.emplace_back(core::Gaussian2({0.0, 0.0}, Eigen::Matrix2d::Identity()));
  // Pedestrian from (-1, 0) at t=0 to (1, 0) at t=0.8 (through the origin at 0.4); the robot
  // stands at (0, 0.5): closest approach 0.5 at t = 0.4.
  const std::vector<Eigen::Vector2d> sample = {{-1.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}};
  EXPECT_TRUE(sampledCollision({0.0, 0.8}, {{0.0, 0.5}, {0.0, 0.5}}, p, sample, 0.51));
  EXPECT_FALSE(sampledCollision({0.0, 0.8}, {{0.0, 0.5}, {0.0, 0.5}}, p, sample, 0.49));
}

}  // namespace
}  // namespace covnav::scenarios
