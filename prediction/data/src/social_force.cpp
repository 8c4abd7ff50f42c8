#include "covnav/prediction/social_force.h"

#include <cmath>
#include <sstream>
#include <variant>

#include "covnav/core/error.h"

namespace covnav::prediction {

namespace {

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

std::string SocialForceParams::validate() const {
  if (!positiveFinite(relaxation_time_s)) return "relaxation_time_s must be finite and > 0";
  if (!(std::isfinite(repulsion_mps2) && repulsion_mps2 >= 0.0)) {
    return "repulsion_mps2 must be finite and >= 0";
  }
  if (!positiveFinite(repulsion_range_m)) return "repulsion_range_m must be finite and > 0";
  if (!(anisotropy >= 0.0 && anisotropy <= 1.0)) return "anisotropy must be in [0, 1]";
  if (!(std::isfinite(agent_radius_m) && agent_radius_m >= 0.0)) {
    return "agent_radius_m must be finite and >= 0";
  }
  if (!(std::isfinite(obstacle_repulsion_mps2) && obstacle_repulsion_mps2 >= 0.0)) {
    return "obstacle_repulsion_mps2 must be finite and >= 0";
  }
  if (!positiveFinite(obstacle_range_m)) return "obstacle_range_m must be finite and > 0";
  if (!(std::isfinite(max_speed_factor) && max_speed_factor >= 1.0)) {
    return "max_speed_factor must be finite and >= 1";
  }
  if (substeps < 1 || substeps > 1000) return "substeps must be in [1, 1000]";
  if (!(std::isfinite(standing_speed_mps) && standing_speed_mps >= 0.0)) {
    return "standing_speed_mps must be finite and >= 0";
  }
  if (!positiveFinite(goal_softening_m)) return "goal_softening_m must be finite and > 0";
  if (!positiveFinite(cutoff_ranges)) return "cutoff_ranges must be finite and > 0";
  return {};
}

namespace detail {

bool insideOutline(const std::vector<Eigen::Vector2d>& v, const Eigen::Vector2d& p) {
  return core::insideOutline(v, p);
}

}  // namespace detail

std::vector<SfmObstacle> prepareObstacles(const std::vector<core::Obstacle>& obstacles) {
  std::vector<SfmObstacle> out;
  out.reserve(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const auto& o = obstacles[i];
    if (const std::string problem = core::validateObstacle(o); !problem.empty()) {
      throw Error("social force: obstacle " + std::to_string(i) + ": " + problem);
    }
    SfmObstacle s;
    if (const auto* c = std::get_if<core::CircleObstacle>(&o)) {
      s.kind = SfmObstacle::Kind::kDisc;
      s.center_m = c->center_m;
      s.radius_m = c->radius_m;
    } else if (const auto* w = std::get_if<core::SegmentObstacle>(&o)) {
      s.kind = SfmObstacle::Kind::kSegment;
      s.a_m = w->a_m;
      s.b_m = w->b_m;
      s.half_thickness_m = 0.5 * w->thickness_m;
    } else {
      s.kind = SfmObstacle::Kind::kOutline;
      s.outline_m = core::obstacleOutline(o);
    }
    out.push_back(std::move(s));
  }
  return out;
}

SfmScene makeSfmScene(const SocialForceParams& params, const Observation& observation,
                      const std::vector<Eigen::Vector2d>& goals) {
  if (goals.size() != observation.agents.size()) {
    throw Error("social force: " + std::to_string(goals.size()) + " goals for " +
                std::to_string(observation.agents.size()) + " agents");
  }
  SfmScene scene;
  const std::size_t n = observation.agents.size();
  scene.agents.resize(n);
  scene.initial.resize(n);
  scene.velocity_spacing_s.assign(n, 0.0);
  scene.extrapolation_s.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& track = observation.agents[i];
    if (track.empty()) {
      throw Error("social force: agent " + std::to_string(track.id) + " has no samples");
    }
    if (!goals[i].allFinite()) {
      throw Error("social force: the goal of agent " + std::to_string(track.id) + " is not finite");
    }
    SfmAgent& agent = scene.agents[i];
    agent.id = track.id;
    agent.goal_m = goals[i];
    SfmState<double>& s = scene.initial[i];
    const std::size_t m = track.size();
    s.p_m = track.p_world.back();
    if (m < 2) {
      agent.standing = true;
      continue;
    }
    const double span_s = track.t_s.back() - track.t_s.front();
    const double net_speed = (track.p_world.back() - track.p_world.front()).norm() / span_s;
    if (!(net_speed > params.standing_speed_mps)) {
      agent.standing = true;
      continue;
    }
    double path_m = 0.0;
    for (std::size_t k = 1; k < m; ++k) path_m += (track.p_world[k] - track.p_world[k - 1]).norm();
    agent.desired_speed_mps = path_m / span_s;
    const double spacing = track.t_s[m - 1] - track.t_s[m - 2];
    s.v_mps = (track.p_world[m - 1] - track.p_world[m - 2]) / spacing;
    const double gap = observation.t0_s - track.t_s.back();
    s.p_m += gap * s.v_mps;
    scene.velocity_spacing_s[i] = spacing;
    scene.extrapolation_s[i] = gap;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const double d = (scene.initial[i].p_m - scene.initial[j].p_m).norm();
      if (d < detail::kStiffDirectionM) {
        scene.agents[i].overlapping_ids.push_back(scene.agents[j].id);
        scene.agents[j].overlapping_ids.push_back(scene.agents[i].id);
      }
    }
  }
  return scene;
}

std::vector<std::vector<Eigen::Vector2d>> rolloutSocialForce(
    const SocialForceParams& params, const SfmScene& scene,
    const std::vector<SfmObstacle>& obstacles, double dt_s, int steps) {
  std::vector<SfmState<double>> states = scene.initial;
  const auto c = SfmCoefficients<double>::from(params);
  std::vector<std::vector<Eigen::Vector2d>> out(states.size());
  for (auto& o : out) o.reserve(steps);
  for (int k = 0; k < steps; ++k) {
    socialForceStep(params, c, scene.agents, obstacles, dt_s, &states);
    for (std::size_t i = 0; i < states.size(); ++i) out[i].push_back(states[i].p_m);
  }
  return out;
}

}  // namespace covnav::prediction
