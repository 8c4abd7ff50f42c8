// The Social Force Model, its Jacobians, forward propagation, fits and model files.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <Eigen/Eigenvalues>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include "common/test_data.h"
#include "covnav/core/error.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/social_force.h"
#include "covnav/prediction/social_force_fit.h"
#include "covnav/prediction/social_force_fp.h"
#include "covnav/prediction/social_force_model.h"
#include "covnav/prediction/social_force_predictor.h"

using namespace covnav::prediction;
namespace fs = std::filesystem;

namespace {

SfmAgent walker(int id, const Eigen::Vector2d& goal, double speed) {
  SfmAgent a;
  a.id = id;
  a.goal_m = goal;
  a.desired_speed_mps = speed;
  return a;
}

SfmState<double> state(const Eigen::Vector2d& p, const Eigen::Vector2d& v) {
  SfmState<double> s;
  s.p_m = p;
  s.v_mps = v;
  return s;
}

/// A track of n samples 0.4 s apart ending at t0 = 0.4 (n - 1), from p0 with velocity v.
covnav::core::AgentTrack straightTrack(int id, const Eigen::Vector2d& p0, const Eigen::Vector2d& v,
                                       int n) {
  covnav::core::AgentTrack t;
  t.id = id;
  for (int k = 0; k < n; ++k) t.append(0.4 * k, p0 + v * (0.4 * k));
  return t;
}

double minDistance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < a.size(); ++k) d = std::min(d, (a[k] - b[k]).norm());
  return d;
}

/// A crowd of agents that interact within one step, one standing, and a wall near one of them.
struct JacobianScene {
  std::vector<SfmAgent> agents;
  std::vector<SfmState<double>> states;
  std::vector<SfmObstacle> obstacles;
};

JacobianScene jacobianScene() {
  JacobianScene s;
  s.agents = {walker(0, {6, 0.2}, 1.3), walker(1, {-6, 0.0}, 1.1), walker(2, {0.5, 6}, 0.9),
              walker(3, {9, 9}, 1.0), walker(4, {0, 0}, 0.0)};
  s.agents[4].standing = true;
  s.states = {state({-0.5, 0.1}, {1.2, 0.05}), state({0.5, -0.1}, {-1.0, 0.1}),
              state({0.2, -0.9}, {0.1, 0.8}), state({5, 5}, {0.5, 0.6}),
              state({-0.3, 0.9}, {0, 0})};
  covnav::core::SegmentObstacle wall;
  wall.a_m = {-3, -1.4};
  wall.b_m = {3, -1.5};
  wall.thickness_m = 0.1;
  s.obstacles = prepareObstacles({wall});
  return s;
}

}  // namespace

TEST(SocialForce, JetJacobianMatchesCentralDifferences) {
  SocialForceParams params;
  const JacobianScene scene = jacobianScene();
  std::vector<SfmState<double>> at = scene.states;
  const Eigen::MatrixXd g =
      detail::socialForceStepJacobian(params, scene.agents, scene.obstacles, 0.4, &at);
  const std::size_t n = scene.states.size();
  ASSERT_EQ(g.rows(), static_cast<Eigen::Index>(4 * n));
  auto flatten = [](const std::vector<SfmState<double>>& s) {
    Eigen::VectorXd x(4 * s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
      x.segment<2>(4 * i) = s[i].p_m;
      x.segment<2>(4 * i + 2) = s[i].v_mps;
    }
    return x;
  };
  auto step = [&](const Eigen::VectorXd& x) {
    std::vector<SfmState<double>> s(n);
    for (std::size_t i = 0; i < n; ++i) {
      s[i].p_m = x.segment<2>(4 * i);
      s[i].v_mps = x.segment<2>(4 * i + 2);
    }
    socialForceStep(params, SfmCoefficients<double>::from(params), scene.agents, scene.obstacles,
                    0.4, &s);
    return flatten(s);
  };
  const Eigen::VectorXd x0 = flatten(scene.states);
  EXPECT_NEAR((step(x0) - flatten(at)).norm(), 0.0, 1e-12) << "the Jacobian pass moved the mean";
  const double h = 1e-6;
  Eigen::MatrixXd fd(4 * n, 4 * n);
  for (std::size_t c = 0; c < 4 * n; ++c) {
    Eigen::VectorXd xp = x0, xm = x0;
    xp[c] += h;
    xm[c] -= h;
    fd.col(c) = (step(xp) - step(xm)) / (2 * h);
  }
  EXPECT_LT((g - fd).cwiseAbs().maxCoeff(), 1e-6) << "G:\n" << g << "\nFD:\n" << fd;
  // The test means something: agents 0 and 1 are coupled, the far agent 3 is not, the standing
  // agent keeps its position and loses its velocity.
  EXPECT_GT((g.block<4, 4>(0, 4).cwiseAbs().maxCoeff()), 1e-3);
  EXPECT_EQ((g.block<4, 4>(12, 0).cwiseAbs().maxCoeff()), 0.0);
  EXPECT_TRUE((g.block<2, 2>(16, 16).isIdentity(1e-12)));
  EXPECT_EQ((g.block<2, 2>(18, 18).cwiseAbs().maxCoeff()), 0.0);
}

TEST(SocialForce, JetGradientInTheCoefficientsMatchesCentralDifferences) {
  using J = ceres::Jet<double, 4>;
  SocialForceParams params;
  const JacobianScene scene = jacobianScene();
  const double base[4] = {params.relaxation_time_s, params.repulsion_mps2, params.repulsion_range_m,
                          params.anisotropy};
  SfmCoefficients<J> cj{J(base[0], 0), J(base[1], 1), J(base[2], 2), J(base[3], 3)};
  std::vector<SfmState<J>> sj(scene.states.size());
  for (std::size_t i = 0; i < sj.size(); ++i) {
    sj[i].p_m = scene.states[i].p_m.cast<J>();
    sj[i].v_mps = scene.states[i].v_mps.cast<J>();
  }
  for (int k = 0; k < 3; ++k) socialForceStep(params, cj, scene.agents, scene.obstacles, 0.4, &sj);
  auto rollout = [&](const double* c) {
    SfmCoefficients<double> cd{c[0], c[1], c[2], c[3]};
    auto s = scene.states;
    for (int k = 0; k < 3; ++k) socialForceStep(params, cd, scene.agents, scene.obstacles, 0.4, &s);
    return s;
  };
  double max_grad = 0.0;
  for (int p = 0; p < 4; ++p) {
    double cp[4], cm[4];
    std::copy(base, base + 4, cp);
    std::copy(base, base + 4, cm);
    const double h = 1e-6 * base[p];
    cp[p] += h;
    cm[p] -= h;
    const auto sp = rollout(cp), sm = rollout(cm);
    for (std::size_t i = 0; i < 3; ++i) {
      for (int r = 0; r < 2; ++r) {
        const double fd = (sp[i].p_m[r] - sm[i].p_m[r]) / (2 * h);
        EXPECT_NEAR(sj[i].p_m[r].v[p], fd, 1e-5 * std::max(1.0, std::abs(fd)))
            << "agent " << i << " coordinate " << r << " coefficient " << p;
        max_grad = std::max(max_grad, std::abs(fd));
      }
    }
  }
  EXPECT_GT(max_grad, 1e-2);
}

TEST(SocialForce, StandingAgentsStayPut) {
  SocialForceParams params;
  Observation obs;
  obs.t0_s = 2.8;
  // Agent 1 shuffles on the spot (net speed 0.013 m/s, path speed 0.14 m/s), agent 2 is seen
  // once, agent 3 walks straight through both.
  covnav::core::AgentTrack jitter;
  jitter.id = 1;
  for (int k = 0; k < 8; ++k) {
    jitter.append(0.4 * k, Eigen::Vector2d(0.03 * ((k % 3) - 1), 0.02 * (k % 2)));
  }
  covnav::core::AgentTrack once;
  once.id = 2;
  once.append(2.8, {1.0, 0.3});
  const auto walkerTrack = straightTrack(3, {-5, 0.1}, {1.3, 0}, 8);
  obs.agents = {jitter, once, walkerTrack};
  const auto goals = ConstantVelocityGoal().predictGoals(obs);
  const SfmScene scene = makeSfmScene(params, obs, goals);
  EXPECT_TRUE(scene.agents[0].standing);
  EXPECT_TRUE(scene.agents[1].standing);
  EXPECT_FALSE(scene.agents[2].standing);
  EXPECT_EQ(scene.agents[0].desired_speed_mps, 0.0);
  const auto pos = rolloutSocialForce(params, scene, {}, 0.4, 12);
  for (int k = 0; k < 12; ++k) {
    EXPECT_EQ(pos[0][k], jitter.p_world.back()) << k;
    EXPECT_EQ(pos[1][k], once.p_world.back()) << k;
  }
  // The walker passes them and is deflected by them (it does not walk through).
  EXPECT_GT(pos[2][11].x(), 1.5);
  EXPECT_GT(minDistance(pos[2], pos[0]), 0.3);
}

TEST(SocialForce, AgentSeenTwiceUsesItsOnlyDisplacement) {
  SocialForceParams params;
  Observation obs;
  obs.t0_s = 2.8;
  covnav::core::AgentTrack two;
  two.id = 5;
  two.append(2.4, {0, 0});
  two.append(2.8, {0.5, 0.1});
  obs.agents = {two};
  const SfmScene scene = makeSfmScene(params, obs, {Eigen::Vector2d(6.0, 1.2)});
  EXPECT_FALSE(scene.agents[0].standing);
  EXPECT_NEAR(scene.agents[0].desired_speed_mps, std::hypot(0.5, 0.1) / 0.4, 1e-12);
  EXPECT_TRUE(scene.initial[0].v_mps.isApprox(Eigen::Vector2d(1.25, 0.25), 1e-12));
  EXPECT_TRUE(scene.initial[0].p_m.isApprox(Eigen::Vector2d(0.5, 0.1), 1e-12));
}

TEST(SocialForce, AgentLastSeenBeforeT0IsExtrapolatedWithObservedVelocity) {
  SocialForceParams params;
  Observation obs;
  obs.t0_s = 2.8;
  obs.agents = {straightTrack(1, {0, 0}, {1, 0}, 6)};  // last sample at 2.0 s
  const SfmScene scene = makeSfmScene(params, obs, {Eigen::Vector2d(10, 0)});
  EXPECT_NEAR(scene.initial[0].p_m.x(), 2.8, 1e-12);
  EXPECT_NEAR(scene.extrapolation_s[0], 0.8, 1e-12);
}

TEST(SocialForce, TwoAgentsOnACollisionCourseDeflect) {
  SocialForceParams params;
  // Head on along x, 0.1 m lateral offset, meeting after about 2 s.
  const std::vector<SfmAgent> agents = {walker(0, {8, 0.05}, 1.3), walker(1, {-8, -0.05}, 1.3)};
  SfmScene scene;
  scene.agents = agents;
  scene.initial = {state({-2.6, 0.05}, {1.3, 0}), state({2.6, -0.05}, {-1.3, 0})};
  scene.velocity_spacing_s = {0.4, 0.4};
  scene.extrapolation_s = {0, 0};
  const auto with = rolloutSocialForce(params, scene, {}, 0.4, 12);
  SocialForceParams off = params;
  off.repulsion_mps2 = 0.0;
  const auto without = rolloutSocialForce(off, scene, {}, 0.4, 12);
  EXPECT_LT(minDistance(without[0], without[1]), 0.2);
  EXPECT_GT(minDistance(with[0], with[1]), 0.25);
  // Each sidesteps to its own side and both still get past each other.
  double max_y0 = 0.0, min_y1 = 0.0;
  for (int k = 0; k < 12; ++k) {
    max_y0 = std::max(max_y0, with[0][k].y());
    min_y1 = std::min(min_y1, with[1][k].y());
  }
  std::printf("closest approach %.3f m with repulsion, %.3f m without; sidesteps %.3f / %.3f m\n",
              minDistance(with[0], with[1]), minDistance(without[0], without[1]), max_y0, min_y1);
  EXPECT_GT(max_y0, 0.1);
  EXPECT_LT(min_y1, -0.1);
  EXPECT_GT(with[0][11].x(), 2.0);
  EXPECT_LT(with[1][11].x(), -2.0);
}

// A crowd's pair candidates from the grid (detail::PairCandidates, used by sub-steps from 32
// agents on) hold every agent within the interaction cutoff, in increasing order, and the
// accelerations over them are bit-identical to the plain loop over every agent: dense crowds,
// one agent far away (a wide grid), and a crowd spread over kilometres (the all-pairs fallback).
TEST(SocialForce, GridPairCandidatesGiveBitIdenticalAccelerations) {
  SocialForceParams params;
  const auto c = SfmCoefficients<double>::from(params);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double side : {6.0, 20.0, 5000.0}) {
    for (std::size_t n : {40u, 150u}) {
      std::vector<SfmAgent> agents;
      std::vector<SfmState<double>> s;
      for (std::size_t i = 0; i < n; ++i) {
        agents.push_back(walker(static_cast<int>(i), {side * u(rng), side * u(rng)}, 1.2));
        s.push_back(state({side * u(rng), side * u(rng)}, {u(rng) - 0.5, u(rng) - 0.5}));
      }
      if (side == 20.0) s.back().p_m = Eigen::Vector2d(300.0, -40.0);  // a wide, sparse grid
      detail::PairCandidates grid;
      grid.build(params, params.repulsion_range_m, s);
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t* cand = grid.of(i);
        const std::size_t k = grid.count(i);
        EXPECT_TRUE(std::is_sorted(cand, cand + k));
        for (std::size_t j = 0; j < n; ++j) {
          if (detail::agentsInteract(params, params.repulsion_range_m, s[i].p_m, s[j].p_m)) {
            EXPECT_TRUE(std::binary_search(cand, cand + k, static_cast<std::uint32_t>(j)))
                << "side " << side << " n " << n << ": agent " << j << " missing for " << i;
          }
        }
        const Eigen::Vector2d plain = socialForceAcceleration(params, c, agents, {}, s, i);
        const Eigen::Vector2d via = socialForceAcceleration(params, c, agents, {}, s, i, cand, k);
        EXPECT_EQ(plain.x(), via.x()) << "side " << side << " n " << n << " agent " << i;
        EXPECT_EQ(plain.y(), via.y()) << "side " << side << " n " << n << " agent " << i;
      }
    }
  }
}

TEST(SocialForce, NeighbourBehindPushesLessThanAhead) {
  SocialForceParams params;
  const auto c = SfmCoefficients<double>::from(params);
  const std::vector<SfmAgent> agents = {walker(0, {10, 0}, 1.0), walker(1, {10, 0}, 1.0)};
  // Agent 0 at rest relative to its desired velocity; the neighbour 0.8 m ahead or behind.
  auto repulsion = [&](double dx) {
    std::vector<SfmState<double>> s = {state({0, 0}, {1.0, 0}), state({dx, 0}, {1.0, 0})};
    const Eigen::Vector2d a = socialForceAcceleration(params, c, agents, {}, s, 0);
    const Eigen::Vector2d drive =
        (Eigen::Vector2d(10, 0) / std::sqrt(100.0 + 0.04) - s[0].v_mps) / params.relaxation_time_s;
    return (a - drive).norm();
  };
  const double ahead = repulsion(0.8), behind = repulsion(-0.8);
  EXPECT_NEAR(behind / ahead, params.anisotropy, 1e-3);
  EXPECT_GT(repulsion(0.7), ahead);  // decays with distance
}

TEST(SocialForce, ObstacleRepulsionPushesAway) {
  SocialForceParams params;
  // Walking along x 0.45 m above a wall, a box and a disc; the goal keeps the line.
  covnav::core::SegmentObstacle wall;
  wall.a_m = {-10, 0};
  wall.b_m = {10, 0};
  covnav::core::BoxObstacle box;
  box.center_m = {0, -1};
  box.half_extents_m = {10, 1};
  covnav::core::CircleObstacle disc;
  disc.center_m = {1.5, -1.0};
  disc.radius_m = 1.0;
  for (const covnav::core::Obstacle& o : std::vector<covnav::core::Obstacle>{wall, box, disc}) {
    SfmScene scene;
    scene.agents = {walker(0, {8, 0.45}, 1.2)};
    scene.initial = {state({-2, 0.45}, {1.2, 0})};
    scene.velocity_spacing_s = {0.4};
    scene.extrapolation_s = {0};
    const auto free = rolloutSocialForce(params, scene, {}, 0.4, 8);
    const auto pushed = rolloutSocialForce(params, scene, prepareObstacles({o}), 0.4, 8);
    double closest_free = 1e9, closest_pushed = 1e9;
    for (int k = 0; k < 8; ++k) {
      closest_free =
          std::min(closest_free, covnav::core::closestPoint(o, free[0][k]).signed_distance_m);
      closest_pushed =
          std::min(closest_pushed, covnav::core::closestPoint(o, pushed[0][k]).signed_distance_m);
    }
    EXPECT_GT(closest_pushed, closest_free + 0.05);
    EXPECT_GT(pushed[0][7].x(), 1.0);  // still walks on (free: 1.84 m)
  }
}

TEST(SocialForce, ObstacleDistanceMatchesCoreClosestPoint) {
  covnav::core::PolygonObstacle l_shape;
  l_shape.vertices_m = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  covnav::core::BoxObstacle box;
  box.center_m = {-2, 1};
  box.half_extents_m = {0.8, 0.3};
  box.yaw_rad = 0.6;
  covnav::core::CircleObstacle disc;
  disc.center_m = {2, -2};
  disc.radius_m = 0.7;
  covnav::core::SegmentObstacle wall;
  wall.a_m = {-3, -3};
  wall.b_m = {0, -1};
  wall.thickness_m = 0.2;
  const std::vector<covnav::core::Obstacle> all = {l_shape, box, disc, wall};
  const auto prepared = prepareObstacles(all);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Vector2d p(u(rng), u(rng));
    for (std::size_t o = 0; o < all.size(); ++o) {
      const auto ref = covnav::core::closestPoint(all[o], p);
      double d;
      Eigen::Vector2d n;
      detail::obstacleDistance(prepared[o], Eigen::Vector2d(p), &d, &n);
      EXPECT_NEAR(d, ref.signed_distance_m, 1e-6) << "obstacle " << o << " at " << p.transpose();
      EXPECT_NEAR(n.norm(), 1.0, 1e-6);
    }
  }
}

TEST(SocialForce, RelaxesToTheDesiredSpeed) {
  SocialForceParams params;
  SfmScene scene;
  scene.agents = {walker(0, {1000, 0}, 1.4)};
  scene.initial = {state({0, 0}, {0.2, 0})};
  scene.velocity_spacing_s = {0.4};
  scene.extrapolation_s = {0};
  const auto c = SfmCoefficients<double>::from(params);
  std::vector<SfmState<double>> s = scene.initial;
  double prev = 0.2;
  for (int k = 0; k < 12; ++k) {
    socialForceStep(params, c, scene.agents, {}, 0.4, &s);
    const double speed = s[0].v_mps.norm();
    EXPECT_GT(speed, prev - 1e-12);
    EXPECT_LE(speed, 1.4 + 1e-9);
    prev = speed;
    if (k == 0) {
      // Semi-implicit Euler of dv/dt = (v0 - v) / tau: (1 - h / tau)^substeps of the gap left.
      const double h = 0.4 / params.substeps;
      const double left = 1.2 * std::pow(1.0 - h / params.relaxation_time_s, params.substeps);
      EXPECT_NEAR(speed, 1.4 - left, 1e-3);
    }
  }
  EXPECT_NEAR(s[0].v_mps.norm(), 1.4, 1e-3);
  EXPECT_NEAR(s[0].v_mps.y(), 0.0, 1e-12);
}

TEST(SocialForce, SpeedIsCapped) {
  SocialForceParams params;
  SfmScene scene;
  scene.agents = {walker(0, {10, 0}, 1.0)};
  scene.initial = {state({0, 0}, {3.0, 0})};
  const auto c = SfmCoefficients<double>::from(params);
  std::vector<SfmState<double>> s = scene.initial;
  socialForceStep(params, c, scene.agents, {}, 0.4, &s);
  EXPECT_LE(s[0].v_mps.norm(), params.max_speed_factor * 1.0 + 1e-12);
}

TEST(SocialForceParams, ValidateRejectsBadValues) {
  EXPECT_EQ(SocialForceParams{}.validate(), "");
  std::vector<std::function<void(SocialForceParams&)>> bad = {
      [](auto& p) { p.relaxation_time_s = 0; },
      [](auto& p) { p.relaxation_time_s = NAN; },
      [](auto& p) { p.repulsion_mps2 = -1; },
      [](auto& p) { p.repulsion_range_m = 0; },
      [](auto& p) { p.anisotropy = 1.5; },
      [](auto& p) { p.anisotropy = -0.1; },
      [](auto& p) { p.agent_radius_m = -0.1; },
      [](auto& p) { p.obstacle_repulsion_mps2 = INFINITY; },
      [](auto& p) { p.obstacle_range_m = -1; },
      [](auto& p) { p.max_speed_factor = 0.9; },
      [](auto& p) { p.substeps = 0; },
      [](auto& p) { p.standing_speed_mps = -0.1; },
      [](auto& p) { p.goal_softening_m = 0; },
      [](auto& p) { p.cutoff_ranges = 0; },
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    SocialForceParams p;
    bad[i](p);
    EXPECT_NE(p.validate(), "") << "mutation " << i;
  }
  FpNoise n;
  EXPECT_EQ(n.validate(), "");
  n.obs_noise_m = 0;
  EXPECT_NE(n.validate(), "");
  n = {};
  n.accel_psd_lat = -1;
  EXPECT_NE(n.validate(), "");
}

namespace {

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("covnav_sfm_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
  static inline int counter_ = 0;
};

SocialForceModel sampleModel() {
  SocialForceModel m;
  m.goals = "cv";
  m.split = "zara1";
  m.training_command = "covnav train sfm --split zara1 --goals cv";
  m.params.relaxation_time_s = 0.73;
  m.params.repulsion_mps2 = 1.9;
  m.params.repulsion_range_m = 0.41;
  m.params.anisotropy = 0.22;
  m.params.substeps = 5;
  m.growth.accel_psd_lat = 0.33;
  m.fp_noise.obs_noise_m = 0.07;
  m.fp_q_noise.obs_noise_m = 0.03;
  m.fp_q_noise.accel_psd_long = 0.4;
  m.fp_q_noise.accel_psd_lat = 0.2;
  m.fit.iterations = 17;
  m.fit.seconds = 12.5;
  m.fit.ade_fitted_m = 0.41;
  m.fp_fit.mean_nll_q = 1.25;
  m.validation.push_back({"sfm_cv", 0.5, 1.1, 0.9, 0.4, 0.97});
  return m;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
}

/// Expects loading to throw a covnav::Error whose message names the file and contains `what`.
void expectLoadError(const std::string& path, const std::string& split, const std::string& goals,
                     const std::string& what) {
  try {
    loadSocialForceModel(path, split, goals);
    ADD_FAILURE() << "no exception for " << path;
  } catch (const covnav::Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

}  // namespace

TEST(SocialForceModelFile, SaveLoadRoundTrip) {
  TempDir dir;
  const auto m = sampleModel();
  const std::string path = socialForceModelPath(dir.file(""), "cv", "zara1");
  EXPECT_EQ(fs::path(path).filename(), "sfm_cv_zara1.json");
  saveSocialForceModel(m, path);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  const auto l = loadSocialForceModel(path, "zara1", "cv");
  EXPECT_EQ(l.goals, "cv");
  EXPECT_EQ(l.split, "zara1");
  EXPECT_EQ(l.training_command, m.training_command);
  EXPECT_EQ(l.params.relaxation_time_s, m.params.relaxation_time_s);
  EXPECT_EQ(l.params.repulsion_mps2, m.params.repulsion_mps2);
  EXPECT_EQ(l.params.repulsion_range_m, m.params.repulsion_range_m);
  EXPECT_EQ(l.params.anisotropy, m.params.anisotropy);
  EXPECT_EQ(l.params.substeps, 5);
  EXPECT_EQ(l.growth.accel_psd_lat, m.growth.accel_psd_lat);
  EXPECT_EQ(l.fp_noise.obs_noise_m, m.fp_noise.obs_noise_m);
  EXPECT_EQ(l.fp_q_noise.obs_noise_m, m.fp_q_noise.obs_noise_m);
  EXPECT_EQ(l.fp_q_noise.accel_psd_long, m.fp_q_noise.accel_psd_long);
  EXPECT_EQ(l.fit.iterations, 17);
  EXPECT_EQ(l.fp_fit.mean_nll_q, 1.25);
  ASSERT_EQ(l.validation.size(), 1u);
  EXPECT_EQ(l.validation[0].fde_m, 1.1);
}

TEST(SocialForceModelFile, EveryKindOfBadFileNamesTheFile) {
  TempDir dir;
  const std::string good = dir.file("sfm_cv_zara1.json");
  saveSocialForceModel(sampleModel(), good);
  const std::string text = readText(good);

  expectLoadError(dir.file("sfm_cv_eth.json"), "eth", "cv", "not found");

  const std::string truncated = dir.file("truncated.json");
  writeText(truncated, text.substr(0, text.size() / 2));
  expectLoadError(truncated, "zara1", "cv", "truncated");

  const std::string empty = dir.file("empty.json");
  writeText(empty, "");
  expectLoadError(empty, "zara1", "cv", "truncated");

  const std::string foreign = dir.file("foreign.json");
  writeText(foreign, "{\"weights\": [1, 2, 3]}");
  expectLoadError(foreign, "zara1", "cv", "not a covnav SFM model");

  const std::string version = dir.file("version.json");
  std::string v = text;
  v.replace(v.find("\"format_version\": 1"), 19, "\"format_version\": 7");
  writeText(version, v);
  expectLoadError(version, "zara1", "cv", "version 7");

  expectLoadError(good, "hotel", "cv", "split 'zara1', expected 'hotel'");
  expectLoadError(good, "zara1", "gt", "goals 'cv', expected 'gt'");

  const std::string negative = dir.file("negative.json");
  std::string n = text;
  n.replace(n.find("\"relaxation_time_s\": 0.73"), 25, "\"relaxation_time_s\": -1.0");
  writeText(negative, n);
  expectLoadError(negative, "zara1", "cv", "relaxation_time_s");

  const std::string missing_field = dir.file("missing_field.json");
  std::string mf = text;
  mf.replace(mf.find("\"obs_noise_m\""), 13, "\"obs_noise_x\"");
  writeText(missing_field, mf);
  expectLoadError(missing_field, "zara1", "cv", "obs_noise_m");
}

TEST(SocialForceModelFile, SaveReplacesAtomically) {
  TempDir dir;
  const std::string path = dir.file("sfm_cv_zara1.json");
  saveSocialForceModel(sampleModel(), path);
  // A stale temporary file of a killed save does not disturb the next save or a load.
  writeText(path + ".tmp", "{ half writ");
  auto m = sampleModel();
  m.params.relaxation_time_s = 0.9;
  saveSocialForceModel(m, path);
  EXPECT_EQ(loadSocialForceModel(path, "zara1", "cv").params.relaxation_time_s, 0.9);
  // The save's own temporary file (named after its process) is gone; the stale one is not its.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path())) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, 2u);
  // An invalid model is refused before anything is written.
  m.params.repulsion_range_m = -1;
  EXPECT_THROW(saveSocialForceModel(m, path), covnav::Error);
  EXPECT_EQ(loadSocialForceModel(path, "zara1", "cv").params.relaxation_time_s, 0.9);
}

namespace {

/// Five walkers crossing near the origin and one standing agent: an FP scene with interaction.
/// Goals: the constant-velocity goals, or points 30 m ahead (no pull toward a nearby goal).
SfmScene crossingScene(const SocialForceParams& params, bool far_goals = false) {
  Observation obs;
  obs.t0_s = 2.8;
  obs.agents = {
      straightTrack(0, {-4.2, 0.1}, {1.2, 0}, 8),    straightTrack(1, {4.0, -0.2}, {-1.1, 0}, 8),
      straightTrack(2, {0.3, -3.9}, {0, 1.0}, 8),    straightTrack(3, {-3.0, -3.0}, {0.8, 0.8}, 8),
      straightTrack(4, {-4.0, 1.0}, {1.1, 0.05}, 8), straightTrack(5, {0.8, 0.6}, {0, 0}, 8)};
  auto goals = ConstantVelocityGoal().predictGoals(obs);
  if (far_goals) {
    for (std::size_t i = 0; i < goals.size(); ++i) {
      const Eigen::Vector2d p = obs.agents[i].p_world.back();
      if ((goals[i] - p).norm() > 1e-9) goals[i] = p + 30.0 * (goals[i] - p).normalized();
    }
  }
  return makeSfmScene(params, obs, goals);
}

bool isSpd(const Eigen::Matrix2d& c) {
  if (!c.allFinite() || (c - c.transpose()).cwiseAbs().maxCoeff() > 1e-9) return false;
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(c).eigenvalues().minCoeff() > 0.0;
}

}  // namespace

TEST(ForwardPropagation, CovarianceStaysSpdAndGrows) {
  SocialForceParams params;
  FpNoise plain_noise, q_noise;
  plain_noise.obs_noise_m = q_noise.obs_noise_m = 0.05;
  q_noise.accel_psd_long = 0.3;
  q_noise.accel_psd_lat = 0.1;
  // Walkers 10 m apart toward goals far ahead: nothing contracts the spread, it grows at every
  // step with Q, and at first without.
  Observation obs;
  obs.t0_s = 2.8;
  for (int i = 0; i < 4; ++i) {
    const double th = 0.7 * i;
    obs.agents.push_back(
        straightTrack(i, {10.0 * i, 0}, 1.2 * Eigen::Vector2d(std::cos(th), std::sin(th)), 8));
  }
  std::vector<Eigen::Vector2d> far;
  for (const auto& a : obs.agents) {
    far.push_back(a.p_world.back() + 30.0 * (a.p_world[7] - a.p_world[6]).normalized());
  }
  const SfmScene apart = makeSfmScene(params, obs, far);
  const auto plain = forwardPropagateSocialForce(params, apart, {}, 0.4, 12, plain_noise);
  const auto with_q = forwardPropagateSocialForce(params, apart, {}, 0.4, 12, q_noise);
  for (std::size_t i = 0; i < apart.agents.size(); ++i) {
    const double initial =
        0.05 * 0.05 * detail::unitInitialCovariance(apart, i).topLeftCorner<2, 2>().trace();
    EXPECT_GT(plain.cov_m2[i][0].trace(), initial);
    double prev = initial;
    for (int k = 0; k < 12; ++k) {
      EXPECT_TRUE(isSpd(plain.cov_m2[i][k])) << i << " " << k;
      EXPECT_TRUE(isSpd(with_q.cov_m2[i][k])) << i << " " << k;
      EXPECT_GT(with_q.cov_m2[i][k].trace(), prev) << "agent " << i << " step " << k;
      prev = with_q.cov_m2[i][k].trace();
    }
  }
  // In a crossing crowd the linearised interaction stretches and folds the spread, so it need
  // not grow at every step; it stays SPD, grows over the horizon and Q only adds to it.
  const SfmScene crowd = crossingScene(params, true);
  const auto crowd_plain = forwardPropagateSocialForce(params, crowd, {}, 0.4, 12, plain_noise);
  const auto crowd_q = forwardPropagateSocialForce(params, crowd, {}, 0.4, 12, q_noise);
  for (std::size_t i = 0; i < crowd.agents.size(); ++i) {
    for (int k = 0; k < 12; ++k) {
      EXPECT_TRUE(isSpd(crowd_plain.cov_m2[i][k])) << i << " " << k;
      EXPECT_TRUE(isSpd(crowd_q.cov_m2[i][k])) << i << " " << k;
      const Eigen::Matrix2d added = crowd_q.cov_m2[i][k] - crowd_plain.cov_m2[i][k];
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(added).eigenvalues().minCoeff(),
                0.0);
    }
    EXPECT_GT(crowd_q.cov_m2[i][11].trace(), 2.0 * crowd_q.cov_m2[i][0].trace());
  }
  // The mean is the SFM rollout.
  const auto mean = rolloutSocialForce(params, crowd, {}, 0.4, 12);
  EXPECT_NEAR((crowd_plain.mean_m[2][11] - mean[2][11]).norm(), 0.0, 1e-12);
}

// Two agents at one position (a duplicated track): the force direction between them is undefined
// and its derivative was huge, so G's products overflowed to a non-finite covariance. Now the
// covariance stays finite and positive definite, for plain FP and with Q, and the two agents'
// predictions are the same.
TEST(ForwardPropagation, TwoAgentsAtOnePositionStayFinite) {
  SocialForceParams params;
  Observation obs;
  obs.t0_s = 2.8;
  obs.agents = {straightTrack(0, {0, 0}, {1.2, 0}, 8), straightTrack(1, {0, 0}, {1.2, 0}, 8),
                straightTrack(2, {3, 0.5}, {-1.0, 0}, 8)};
  const SfmScene scene = makeSfmScene(params, obs, ConstantVelocityGoal().predictGoals(obs));
  FpNoise plain, with_q;
  plain.obs_noise_m = with_q.obs_noise_m = 0.05;
  with_q.accel_psd_long = 0.3;
  with_q.accel_psd_lat = 0.1;
  for (const FpNoise& noise : {plain, with_q}) {
    const auto fp = forwardPropagateSocialForce(params, scene, {}, 0.4, 12, noise);
    for (std::size_t i = 0; i < scene.agents.size(); ++i) {
      for (int k = 0; k < 12; ++k) {
        EXPECT_TRUE(fp.mean_m[i][k].allFinite()) << i << " " << k;
        EXPECT_TRUE(isSpd(fp.cov_m2[i][k])) << i << " " << k << "\n" << fp.cov_m2[i][k];
        EXPECT_LT(fp.cov_m2[i][k].trace(), 100.0) << i << " " << k;
      }
    }
    EXPECT_NEAR((fp.cov_m2[0][11] - fp.cov_m2[1][11]).norm(), 0.0, 1e-9);
  }
}

// Two tracks a few millimetres apart (one person seen twice, or overlapping bodies) used to give
// covariances of 100 m^2 (docs/input_errors.md): the direction's Jacobian of a pair that starts
// within 5 cm is capped at the stiffness of a 5 cm pair, so they stay within a small factor of a
// pair 5 cm apart (the means never change).
TEST(ForwardPropagation, NearDuplicateTracksStayBounded) {
  SocialForceParams params;
  FpNoise noise;
  noise.obs_noise_m = 0.05;
  noise.accel_psd_long = 0.3;
  noise.accel_psd_lat = 0.1;
  // Agents 0 and 1 side by side sep_m apart, agent 2 crossing.
  auto sceneAt = [&](double sep_m) {
    Observation obs;
    obs.t0_s = 2.8;
    obs.agents = {straightTrack(0, {0, 0}, {1.2, 0}, 8), straightTrack(1, {0, sep_m}, {1.2, 0}, 8),
                  straightTrack(2, {3, 0.5}, {-1.0, 0}, 8)};
    return makeSfmScene(params, obs, ConstantVelocityGoal().predictGoals(obs));
  };
  auto largest = [&](double sep_m, std::vector<std::vector<Eigen::Vector2d>>* means) {
    const auto fp = forwardPropagateSocialForce(params, sceneAt(sep_m), {}, 0.4, 12, noise);
    if (means) *means = fp.mean_m;
    double m = 0.0;
    for (const auto& agent : fp.cov_m2) {
      for (const auto& c : agent) {
        EXPECT_TRUE(isSpd(c)) << sep_m << "\n" << c;
        m = std::max(m, c.cwiseAbs().maxCoeff());
      }
    }
    return m;
  };
  std::vector<std::vector<Eigen::Vector2d>> fp_means;
  const double at_5cm = largest(0.05, nullptr);
  for (double sep : {0.002, 0.005, 0.01, 0.03}) {
    const double m = largest(sep, &fp_means);
    EXPECT_LT(m, 2.0 * at_5cm) << "separation " << sep << " m; 5 cm gives " << at_5cm;
    // The means are the plain rollout's: only the Jacobian is capped.
    const auto roll = rolloutSocialForce(params, sceneAt(sep), {}, 0.4, 12);
    for (std::size_t i = 0; i < roll.size(); ++i) {
      for (int k = 0; k < 12; ++k) EXPECT_NEAR((roll[i][k] - fp_means[i][k]).norm(), 0.0, 1e-12);
    }
  }
}

// Agents that never come near each other are propagated as separate groups, exactly as jointly.
TEST(ForwardPropagation, SeparateGroupsArePropagatedAloneExactly) {
  SocialForceParams params;
  FpNoise noise;
  noise.obs_noise_m = 0.05;
  noise.accel_psd_long = 0.3;
  const SfmScene near = crossingScene(params, true);
  SfmScene both = near;
  for (std::size_t i = 0; i < near.agents.size(); ++i) {  // the same crowd 1 km away
    SfmAgent a = near.agents[i];
    a.goal_m += Eigen::Vector2d(1000, 0);
    SfmState<double> s = near.initial[i];
    s.p_m += Eigen::Vector2d(1000, 0);
    both.agents.push_back(a);
    both.initial.push_back(s);
    both.velocity_spacing_s.push_back(near.velocity_spacing_s[i]);
    both.extrapolation_s.push_back(near.extrapolation_s[i]);
  }
  const auto groups = detail::interactionGroups(params, both, {}, 0.4, 12);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].size(), near.agents.size());
  const auto alone = forwardPropagateSocialForce(params, near, {}, 0.4, 12, noise);
  const auto joint = forwardPropagateSocialForce(params, both, {}, 0.4, 12, noise);
  for (std::size_t i = 0; i < near.agents.size(); ++i) {
    const std::size_t far = i + near.agents.size();
    for (int k = 0; k < 12; ++k) {
      EXPECT_NEAR((joint.cov_m2[i][k] - alone.cov_m2[i][k]).norm(), 0.0, 1e-12);
      EXPECT_NEAR((joint.cov_m2[far][k] - alone.cov_m2[i][k]).norm(), 0.0, 1e-9);
      EXPECT_NEAR((joint.mean_m[far][k] - alone.mean_m[i][k] - Eigen::Vector2d(1000, 0)).norm(),
                  0.0, 1e-9);
    }
  }
}

// More agents than the limit in one interaction group: a clear error, not minutes of work; as
// many agents spread out are propagated group by group.
TEST(ForwardPropagation, RefusesAGroupLargerThanItsLimit) {
  SocialForceParams params;
  FpNoise noise;
  noise.obs_noise_m = 0.05;
  auto gridScene = [&](double spacing_m) {
    Observation obs;
    obs.t0_s = 2.8;
    const int n = static_cast<int>(kMaxForwardPropagationAgents) + 1;
    for (int i = 0; i < n; ++i) {
      obs.agents.push_back(
          straightTrack(i, {spacing_m * (i % 25), spacing_m * (i / 25)}, {1.0, 0.1}, 8));
    }
    return makeSfmScene(params, obs, ConstantVelocityGoal().predictGoals(obs));
  };
  const std::string e = covnav::test::errorOf(
      [&] { forwardPropagateSocialForce(params, gridScene(0.8), {}, 0.4, 12, noise); });
  EXPECT_NE(e.find("agents interact as one group"), std::string::npos) << e;
  EXPECT_NE(e.find("at most 500"), std::string::npos) << e;
  const auto spread = forwardPropagateSocialForce(params, gridScene(100.0), {}, 0.4, 12, noise);
  EXPECT_EQ(spread.cov_m2.size(), kMaxForwardPropagationAgents + 1);
  EXPECT_TRUE(isSpd(spread.cov_m2.back().back()));
}

TEST(ForwardPropagation, PlainFpCollapsesAcrossTheHeadingTowardANearGoal) {
  // The paper's observation: toward the constant-velocity goal every lateral error is steered
  // back onto the goal, so plain FP's lateral variance vanishes at the horizon.
  SocialForceParams params;
  Observation obs;
  obs.t0_s = 2.8;
  obs.agents = {straightTrack(0, {0, 0}, {1.2, 0}, 8)};
  const SfmScene scene = makeSfmScene(params, obs, ConstantVelocityGoal().predictGoals(obs));
  FpNoise noise;
  noise.obs_noise_m = 0.05;
  const auto fp = forwardPropagateSocialForce(params, scene, {}, 0.4, 12, noise);
  EXPECT_LT(fp.cov_m2[0][11](1, 1), 0.05 * fp.cov_m2[0][1](1, 1));
  EXPECT_GT(fp.cov_m2[0][11](0, 0), 0.5 * fp.cov_m2[0][1](0, 0));
}

TEST(ForwardPropagation, MatchesMonteCarloForSmallNoise) {
  // For small noise the linearisation is accurate: compare the propagated covariance of the
  // joint state with the sample covariance of the nonlinear SFM from perturbed initial states.
  SocialForceParams params;
  const SfmScene scene = crossingScene(params);
  FpNoise noise;
  noise.obs_noise_m = 0.01;
  const int steps = 4;
  const auto fp = forwardPropagateSocialForce(params, scene, {}, 0.4, steps, noise);
  const std::size_t n = scene.agents.size();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> z(0.0, 1.0);
  std::vector<Eigen::LLT<Eigen::Matrix4d>> chol;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Matrix4d s =
        noise.obs_noise_m * noise.obs_noise_m * detail::unitInitialCovariance(scene, i);
    s += 1e-14 * Eigen::Matrix4d::Identity();  // standing agents: zero velocity variance
    chol.emplace_back(s);
  }
  const int samples = 4000;
  std::vector<Eigen::Vector2d> sum(n, Eigen::Vector2d::Zero());
  std::vector<Eigen::Matrix2d> sum2(n, Eigen::Matrix2d::Zero());
  const auto c = SfmCoefficients<double>::from(params);
  for (int m = 0; m < samples; ++m) {
    auto s = scene.initial;
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector4d e(z(rng), z(rng), z(rng), z(rng));
      const Eigen::Vector4d d = chol[i].matrixL() * e;
      s[i].p_m += d.head<2>();
      s[i].v_mps += d.tail<2>();
    }
    for (int k = 0; k < steps; ++k) socialForceStep(params, c, scene.agents, {}, 0.4, &s);
    for (std::size_t i = 0; i < n; ++i) {
      sum[i] += s[i].p_m;
      sum2[i] += s[i].p_m * s[i].p_m.transpose();
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d mu = sum[i] / samples;
    const Eigen::Matrix2d cov = sum2[i] / samples - mu * mu.transpose();
    const Eigen::Matrix2d ref = fp.cov_m2[i][steps - 1];
    EXPECT_NEAR(cov.trace(), ref.trace(), 0.08 * ref.trace()) << "agent " << i;
    EXPECT_LT((cov - ref).norm(), 0.12 * ref.norm()) << "agent " << i << "\n" << cov << "\n" << ref;
  }
}

namespace {

/// Windows generated by the SFM itself: walkers crossing a square, observed accelerating along a
/// straight line (so the observed last displacement differs from the mean speed and tau shows),
/// whose future is the SFM rollout with `truth` toward their constant-velocity goals.
std::vector<Window> sfmGeneratedWindows(const SocialForceParams& truth, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ang(0.0, 2 * M_PI), spd(0.9, 1.5), off(-0.6, 0.6);
  std::vector<Window> windows;
  for (int w = 0; w < count; ++w) {
    Window win;
    win.observation.t0_s = 2.8;
    const int agents = 5;
    for (int a = 0; a < agents; ++a) {
      // Heading through (off, off) near the centre, 3.5 m away at t0.
      const double th = ang(rng), v = spd(rng);
      const Eigen::Vector2d u(std::cos(th), std::sin(th));
      const Eigen::Vector2d centre(off(rng), off(rng));
      const Eigen::Vector2d p0 = centre - 3.5 * u;
      covnav::core::AgentTrack obs;
      obs.id = a;
      // Speeds ramping 0.6 v .. 1.2 v over the observed steps, ending at p0.
      std::vector<Eigen::Vector2d> pts(8);
      pts[7] = p0;
      for (int k = 6; k >= 0; --k) {
        const double sk = v * (0.6 + 0.6 * (k + 1) / 7.0);
        pts[k] = pts[k + 1] - 0.4 * sk * u;
      }
      for (int k = 0; k < 8; ++k) obs.append(0.4 * k, pts[k]);
      win.observation.agents.push_back(obs);
    }
    const auto goals = ConstantVelocityGoal().predictGoals(win.observation);
    const SfmScene scene = makeSfmScene(truth, win.observation, goals);
    const auto pos = rolloutSocialForce(truth, scene, {}, 0.4, 12);
    for (int a = 0; a < agents; ++a) {
      covnav::core::AgentTrack fut;
      fut.id = a;
      for (int k = 0; k < 12; ++k) fut.append(2.8 + 0.4 * (k + 1), pos[a][k]);
      win.future.push_back(fut);
      win.targets.push_back(a);
    }
    windows.push_back(win);
  }
  return windows;
}

}  // namespace

TEST(SocialForceFit, RecoversKnownParametersFromSfmGeneratedData) {
  SocialForceParams truth;
  truth.relaxation_time_s = 0.9;
  truth.repulsion_mps2 = 3.0;
  truth.repulsion_range_m = 0.45;
  truth.anisotropy = 0.2;
  const auto windows = sfmGeneratedWindows(truth, 60, 5);
  SocialForceFitOptions o;
  o.progress = false;
  o.max_iterations = 100;
  o.num_threads = 1;
  const ConstantVelocityGoal cv;
  const auto fit = fitSocialForce(windows, &cv, o);
  EXPECT_EQ(fit.report.windows_used, 60u);
  EXPECT_NEAR(fit.params.relaxation_time_s, truth.relaxation_time_s,
              0.05 * truth.relaxation_time_s);
  EXPECT_NEAR(fit.params.repulsion_mps2, truth.repulsion_mps2, 0.10 * truth.repulsion_mps2);
  EXPECT_NEAR(fit.params.repulsion_range_m, truth.repulsion_range_m,
              0.05 * truth.repulsion_range_m);
  EXPECT_NEAR(fit.params.anisotropy, truth.anisotropy, 0.05);
  EXPECT_LT(fit.report.final_cost, 1e-4 * fit.report.initial_cost);
  EXPECT_LT(fit.report.ade_fitted_m, fit.report.ade_initial_m);
}

TEST(SocialForceFit, FpNoiseFitRecoversNoiseFromFpDistributedErrors) {
  // Futures drawn from the FP+Q marginal of each step around the SFM mean with known noise: the
  // maximum-likelihood fit recovers it, and plain FP (Q = 0) explains the data worse.
  SocialForceParams params;
  FpNoise truth;
  truth.obs_noise_m = 0.06;
  truth.accel_psd_long = 0.4;
  truth.accel_psd_lat = 0.15;
  std::mt19937 rng(9);
  std::normal_distribution<double> z(0.0, 1.0);
  std::uniform_real_distribution<double> ang(0.0, 2 * M_PI), spd(0.8, 1.6);
  const ConstantVelocityGoal cv;
  std::vector<Window> windows;
  for (int w = 0; w < 400; ++w) {
    Window win;
    win.observation.t0_s = 2.8;
    const double th = ang(rng);
    const Eigen::Vector2d v = spd(rng) * Eigen::Vector2d(std::cos(th), std::sin(th));
    win.observation.agents = {straightTrack(0, {0, 0}, v, 8)};
    const SfmScene scene = makeSfmScene(params, win.observation, windowGoals(win, &cv));
    const auto fp = forwardPropagateSocialForce(params, scene, {}, 0.4, 12, truth);
    covnav::core::AgentTrack fut;
    fut.id = 0;
    for (int k = 0; k < 12; ++k) {
      const Eigen::Matrix2d l = fp.cov_m2[0][k].llt().matrixL();
      fut.append(2.8 + 0.4 * (k + 1), fp.mean_m[0][k] + l * Eigen::Vector2d(z(rng), z(rng)));
    }
    win.future = {fut};
    win.targets = {0};
    windows.push_back(win);
  }
  const FpNoiseFit fit = fitFpNoise(params, windows, &cv, 0);
  EXPECT_EQ(fit.report.targets, 400u);
  EXPECT_TRUE(fit.report.converged);
  EXPECT_NEAR(fit.with_q.obs_noise_m, truth.obs_noise_m, 0.15 * truth.obs_noise_m);
  EXPECT_NEAR(fit.with_q.accel_psd_long, truth.accel_psd_long, 0.15 * truth.accel_psd_long);
  EXPECT_NEAR(fit.with_q.accel_psd_lat, truth.accel_psd_lat, 0.15 * truth.accel_psd_lat);
  // Plain FP keeps the observation noise and drops Q: it explains the data worse, and on its
  // own it would have to inflate the observation noise to cover the growing spread.
  EXPECT_EQ(fit.plain.obs_noise_m, fit.with_q.obs_noise_m);
  EXPECT_EQ(fit.plain.accel_psd_long, 0.0);
  EXPECT_LT(fit.report.mean_nll_q, fit.report.mean_nll_plain);
  EXPECT_GT(fit.report.plain_ml_obs_noise_m, 1.5 * truth.obs_noise_m);
  EXPECT_LT(fit.report.mean_nll_plain_ml, fit.report.mean_nll_plain);
}

TEST(SocialForceFit, GrowthOverloadWithTheCvMeanReproducesTheOriginalFit) {
  const auto windows = sfmGeneratedWindows(SocialForceParams{}, 40, 21);
  GrowthFitReport a, b;
  const GrowthParams original = fitGrowthParams(KinematicMean::kConstantVelocity, windows, &a);
  const GrowthMeanFunction cv_mean = [](const Window& w) {
    std::vector<std::vector<Eigen::Vector2d>> out;
    for (std::size_t idx : w.targets) {
      const auto est =
          detail::estimateMotion(w.observation.agents[idx], KinematicMean::kConstantVelocity);
      std::vector<Eigen::Vector2d> m;
      for (double t : w.future[idx].t_s) m.push_back(est.meanAt(t));
      out.push_back(m);
    }
    return out;
  };
  const GrowthParams overload =
      fitGrowthParams(KinematicMean::kConstantVelocity, windows, cv_mean, &b);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_DOUBLE_EQ(original.obs_noise_long_m, overload.obs_noise_long_m);
  EXPECT_DOUBLE_EQ(original.vel_noise_lat_mps, overload.vel_noise_lat_mps);
  EXPECT_DOUBLE_EQ(original.accel_psd_long, overload.accel_psd_long);
  // A wrong-sized answer is a broken contract, not silently used.
  const GrowthMeanFunction short_mean = [](const Window&) {
    return std::vector<std::vector<Eigen::Vector2d>>{};
  };
  EXPECT_THROW(fitGrowthParams(KinematicMean::kConstantVelocity, windows, short_mean),
               covnav::Error);
}

namespace {

/// Agent 0 walks +x and turns 60 degrees left at t0; agent 1 stands far away.
Window turningWindow() {
  Window w;
  w.observation.t0_s = 2.8;
  const Eigen::Vector2d turn(std::cos(M_PI / 3), std::sin(M_PI / 3));
  w.observation.agents = {straightTrack(0, {-3.36, 0}, {1.2, 0}, 8),
                          straightTrack(1, {20, 20}, {0, 0}, 8)};
  covnav::core::AgentTrack f0, f1;
  f0.id = 0;
  f1.id = 1;
  for (int k = 1; k <= 12; ++k) {
    f0.append(2.8 + 0.4 * k, 1.2 * 0.4 * k * turn);
    f1.append(2.8 + 0.4 * k, {20, 20});
  }
  w.future = {f0, f1};
  w.targets = {0, 1};
  return w;
}

}  // namespace

TEST(SocialForcePredictor, PredictsFromAModelFileAndMarksTheOracle) {
  TempDir dir;
  auto model = sampleModel();
  model.split = "eth";
  for (const char* goals : {"gt", "cv"}) {
    model.goals = goals;
    saveSocialForceModel(model, socialForceModelPath(dir.file(""), goals, "eth"));
  }
  const PredictorConfig ctx{dir.file(""), "eth", {}};
  const Window w = turningWindow();
  for (auto cov : {SfmCovariance::kGrowth, SfmCovariance::kForwardPropagation,
                   SfmCovariance::kForwardPropagationQ}) {
    auto oracle = makeSocialForcePredictor("o", "gt", cov, ctx);
    auto plain = makeSocialForcePredictor("p", "cv", cov, ctx);
    EXPECT_TRUE(isOracle(*oracle));
    EXPECT_FALSE(isOracle(*plain));
    EXPECT_THROW(oracle->predict(w.observation), covnav::Error);
    const auto po = predictWindow(*oracle, w);
    const auto pp = predictWindow(*plain, w);
    ASSERT_EQ(po.size(), 2u);
    // The oracle turns toward the true endpoint, the cv goal walks straight on.
    const Eigen::Vector2d end = w.future[0].p_world.back();
    EXPECT_LT((po[0].steps[11].top().mean() - end).norm(), 1.0);
    EXPECT_GT((pp[0].steps[11].top().mean() - end).norm(), 4.0);
    // The standing agent stays put under both.
    EXPECT_EQ(po[1].steps[11].top().mean(), Eigen::Vector2d(20, 20));
    EXPECT_EQ(pp[1].steps[11].top().mean(), Eigen::Vector2d(20, 20));
  }
  EXPECT_THROW(makeSocialForcePredictor("x", "cv", SfmCovariance::kGrowth,
                                        PredictorConfig{dir.file(""), "hotel", {}}),
               covnav::Error);
  EXPECT_THROW(SocialForcePredictor("x", model, SfmCovariance::kGrowth, nullptr), covnav::Error);
}
