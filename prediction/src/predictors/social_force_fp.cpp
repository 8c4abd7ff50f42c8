#include "covnav/prediction/social_force_fp.h"

#include <ceres/jet.h>

#include <Eigen/Sparse>
#include <cmath>

#include "covnav/core/error.h"

namespace covnav::prediction {

std::string FpNoise::validate() const {
  if (!(std::isfinite(obs_noise_m) && obs_noise_m > 0.0)) {
    return "obs_noise_m must be finite and > 0";
  }
  if (!(std::isfinite(accel_psd_long) && accel_psd_long >= 0.0) ||
      !(std::isfinite(accel_psd_lat) && accel_psd_lat >= 0.0)) {
    return "accel_psd_long and accel_psd_lat must be finite and >= 0";
  }
  return {};
}

namespace detail {

namespace {

using Jet4 = ceres::Jet<double, 4>;

SfmState<Jet4> constantJet(const SfmState<double>& s) {
  SfmState<Jet4> j;
  for (int r = 0; r < 2; ++r) {
    j.p_m[r] = Jet4(s.p_m[r]);
    j.v_mps[r] = Jet4(s.v_mps[r]);
  }
  return j;
}

/// One step: advances `states` and appends the non-zero entries of G as triplets. Column block j
/// comes from one forward-mode pass that seeds agent j's four state components; only the agents
/// that agent j can reach within the step (through chains of interacting pairs, sub-step by
/// sub-step) are evaluated with Jets, the others keep their mean sub-step states as constants.
void stepWithJacobian(const SocialForceParams& params, const std::vector<SfmAgent>& agents,
                      const std::vector<SfmObstacle>& obstacles, double dt_s,
                      std::vector<SfmState<double>>* states,
                      std::vector<Eigen::Triplet<double>>* triplets) {
  const std::size_t n = states->size();
  const int substeps = params.substeps;
  const double h = dt_s / substeps;
  const auto c = SfmCoefficients<double>::from(params);
  std::vector<std::vector<SfmState<double>>> sub(substeps + 1);
  sub[0] = *states;
  for (int s = 0; s < substeps; ++s) {
    sub[s + 1] = sub[s];
    socialForceSubstep(params, c, agents, obstacles, h, &sub[s + 1]);
  }
  const auto cj = SfmCoefficients<Jet4>::from(params);
  const double range = params.repulsion_range_m;
  std::vector<SfmState<Jet4>> js(n);
  std::vector<char> active(n), compute(n);
  std::vector<std::size_t> active_list;
  std::vector<Vec2<Jet4>> acc(n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < n; ++k) js[k] = constantJet(sub[0][k]);
    js[j].p_m.x().v[0] = 1.0;
    js[j].p_m.y().v[1] = 1.0;
    js[j].v_mps.x().v[2] = 1.0;
    js[j].v_mps.y().v[3] = 1.0;
    std::fill(active.begin(), active.end(), 0);
    active[j] = 1;
    active_list.assign(1, j);
    for (int s = 0; s < substeps; ++s) {
      compute = active;
      for (std::size_t k = 0; k < n; ++k) {
        if (compute[k] || agents[k].standing) continue;
        for (std::size_t a : active_list) {
          if (agentsInteract(params, range, sub[s][k].p_m, sub[s][a].p_m)) {
            compute[k] = 1;
            break;
          }
        }
      }
      for (std::size_t k = 0; k < n; ++k) {
        if (compute[k]) acc[k] = socialForceAcceleration(params, cj, agents, obstacles, js, k);
      }
      for (std::size_t k = 0; k < n; ++k) {
        if (compute[k]) {
          integrateSocialForce(params, agents[k], acc[k], h, &js[k]);
        } else {
          js[k] = constantJet(sub[s + 1][k]);
        }
      }
      active.swap(compute);
      active_list.clear();
      for (std::size_t k = 0; k < n; ++k) {
        if (active[k]) active_list.push_back(k);
      }
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (!active[k]) continue;
      const Jet4* out[4] = {&js[k].p_m.x(), &js[k].p_m.y(), &js[k].v_mps.x(), &js[k].v_mps.y()};
      for (int r = 0; r < 4; ++r) {
        for (int col = 0; col < 4; ++col) {
          const double g = out[r]->v[col];
          if (g != 0.0) {
            triplets->emplace_back(static_cast<int>(4 * k) + r, static_cast<int>(4 * j) + col, g);
          }
        }
      }
    }
  }
  *states = sub[substeps];
}

/// The unit process noise of one agent over dt (4x4, [p, v] blocks) along or across its heading.
Eigen::Matrix4d unitProcessNoise(const SocialForceParams& params, const SfmAgent& agent,
                                 const SfmState<double>& s, double dt_s, bool along) {
  Eigen::Matrix2d m;
  const double speed = s.v_mps.norm();
  if (agent.standing || !(speed > params.standing_speed_mps)) {
    m = 0.5 * Eigen::Matrix2d::Identity();
  } else {
    const Eigen::Vector2d u = s.v_mps / speed;
    const Eigen::Vector2d d = along ? u : Eigen::Vector2d(-u.y(), u.x());
    m = d * d.transpose();
  }
  Eigen::Matrix4d q;
  q << dt_s * dt_s * dt_s / 3.0 * m, dt_s * dt_s / 2.0 * m, dt_s * dt_s / 2.0 * m, dt_s * m;
  return q;
}

/// One covariance propagated through the steps: Sigma_0 = obs_var * unit Sigma_0, Q = q_long *
/// unit long + q_lat * unit lat.
struct Channel {
  double obs_var, q_long, q_lat;
};

struct Propagation {
  std::vector<std::vector<Eigen::Vector2d>> mean_m;
  std::vector<std::vector<std::vector<Eigen::Matrix2d>>> cov;  // [channel][agent][step]
};

/// The joint propagation of all agents of `scene` (one interaction group).
Propagation propagateJoint(const SocialForceParams& params, const SfmScene& scene,
                           const std::vector<SfmObstacle>& obstacles, double dt_s, int steps,
                           const std::vector<Channel>& channels) {
  const std::size_t n = scene.agents.size();
  const int dim = static_cast<int>(4 * n);
  Propagation out;
  out.mean_m.assign(n, {});
  out.cov.assign(channels.size(), std::vector<std::vector<Eigen::Matrix2d>>(n));
  std::vector<Eigen::MatrixXd> sigma(channels.size(), Eigen::MatrixXd::Zero(dim, dim));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix4d s0 = unitInitialCovariance(scene, i);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      sigma[c].block<4, 4>(4 * i, 4 * i) = channels[c].obs_var * s0;
    }
  }
  std::vector<SfmState<double>> states = scene.initial;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SparseMatrix<double> g(dim, dim);
  Eigen::MatrixXd tmp;
  for (int k = 0; k < steps; ++k) {
    std::vector<Eigen::Matrix4d> q_long(n), q_lat(n);
    for (std::size_t i = 0; i < n; ++i) {
      q_long[i] = unitProcessNoise(params, scene.agents[i], states[i], dt_s, true);
      q_lat[i] = unitProcessNoise(params, scene.agents[i], states[i], dt_s, false);
    }
    triplets.clear();
    stepWithJacobian(params, scene.agents, obstacles, dt_s, &states, &triplets);
    g.setFromTriplets(triplets.begin(), triplets.end());
    for (std::size_t c = 0; c < channels.size(); ++c) {
      tmp = g * sigma[c];              // G Sigma
      sigma[c] = g * tmp.transpose();  // G (G Sigma)^T = G Sigma G^T
      sigma[c] = 0.5 * (sigma[c] + sigma[c].transpose()).eval();
      for (std::size_t i = 0; i < n; ++i) {
        sigma[c].block<4, 4>(4 * i, 4 * i) +=
            channels[c].q_long * q_long[i] + channels[c].q_lat * q_lat[i];
        out.cov[c][i].push_back(sigma[c].block<2, 2>(4 * i, 4 * i));
      }
    }
    for (std::size_t i = 0; i < n; ++i) out.mean_m[i].push_back(states[i].p_m);
  }
  return out;
}

/// Index of the set of `i` (union-find with path halving).
std::size_t findSet(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

/// A scene of some agents of `scene`, in their order.
SfmScene subScene(const SfmScene& scene, const std::vector<std::size_t>& members) {
  SfmScene s;
  for (std::size_t i : members) {
    s.agents.push_back(scene.agents[i]);
    s.initial.push_back(scene.initial[i]);
    s.velocity_spacing_s.push_back(scene.velocity_spacing_s[i]);
    s.extrapolation_s.push_back(scene.extrapolation_s[i]);
  }
  return s;
}

/// Propagates each interaction group alone (interactionGroups) and puts the results back in the
/// scene's order; refuses a group larger than kMaxForwardPropagationAgents.
Propagation propagate(const SocialForceParams& params, const SfmScene& scene,
                      const std::vector<SfmObstacle>& obstacles, double dt_s, int steps,
                      const std::vector<Channel>& channels) {
  if (const std::string p = params.validate(); !p.empty()) {
    throw Error("forward propagation: bad social force parameters: " + p);
  }
  const auto groups = interactionGroups(params, scene, obstacles, dt_s, steps);
  for (const auto& g : groups) {
    if (g.size() > kMaxForwardPropagationAgents) {
      throw Error("forward propagation: " + std::to_string(g.size()) + " of the scene's " +
                  std::to_string(scene.agents.size()) +
                  " agents interact as one group (chains of neighbours within the SFM cutoff), "
                  "at most " +
                  std::to_string(kMaxForwardPropagationAgents) +
                  " (a group's joint covariance costs up to the cube of its agents); use a "
                  "growth-covariance predictor such as sfm_goal for denser crowds");
    }
  }
  if (groups.size() == 1) return propagateJoint(params, scene, obstacles, dt_s, steps, channels);
  Propagation out;
  out.mean_m.assign(scene.agents.size(), {});
  out.cov.assign(channels.size(), std::vector<std::vector<Eigen::Matrix2d>>(scene.agents.size()));
  for (const auto& g : groups) {
    Propagation part = propagateJoint(params, subScene(scene, g), obstacles, dt_s, steps, channels);
    for (std::size_t k = 0; k < g.size(); ++k) {
      out.mean_m[g[k]] = std::move(part.mean_m[k]);
      for (std::size_t c = 0; c < channels.size(); ++c)
        out.cov[c][g[k]] = std::move(part.cov[c][k]);
    }
  }
  return out;
}

}  // namespace

std::vector<std::vector<std::size_t>> interactionGroups(const SocialForceParams& params,
                                                        const SfmScene& scene,
                                                        const std::vector<SfmObstacle>& obstacles,
                                                        double dt_s, int steps) {
  const std::size_t n = scene.agents.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  const auto c = SfmCoefficients<double>::from(params);
  const double h = dt_s / params.substeps;
  std::vector<SfmState<double>> states = scene.initial;
  // The pairs tested at the start of every sub-step, as the step Jacobian tests them.
  for (int k = 0; k < steps; ++k) {
    for (int s = 0; s < params.substeps; ++s) {
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i + 1; j < n; ++j) {
          if (findSet(parent, i) == findSet(parent, j)) continue;
          if (agentsInteract(params, params.repulsion_range_m, states[i].p_m, states[j].p_m))
            parent[findSet(parent, i)] = findSet(parent, j);
        }
      }
      socialForceSubstep(params, c, scene.agents, obstacles, h, &states);
    }
  }
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::size_t> group_of_root(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t r = findSet(parent, i);
    if (group_of_root[r] == n) {
      group_of_root[r] = groups.size();
      groups.emplace_back();
    }
    groups[group_of_root[r]].push_back(i);
  }
  return groups;
}

Eigen::MatrixXd socialForceStepJacobian(const SocialForceParams& params,
                                        const std::vector<SfmAgent>& agents,
                                        const std::vector<SfmObstacle>& obstacles, double dt_s,
                                        std::vector<SfmState<double>>* states) {
  std::vector<Eigen::Triplet<double>> triplets;
  stepWithJacobian(params, agents, obstacles, dt_s, states, &triplets);
  const int dim = static_cast<int>(4 * states->size());
  Eigen::SparseMatrix<double> g(dim, dim);
  g.setFromTriplets(triplets.begin(), triplets.end());
  return Eigen::MatrixXd(g);
}

Eigen::Matrix4d unitInitialCovariance(const SfmScene& scene, std::size_t i) {
  Eigen::Matrix4d s = Eigen::Matrix4d::Zero();
  const Eigen::Matrix2d eye = Eigen::Matrix2d::Identity();
  if (scene.agents[i].standing) {
    s.topLeftCorner<2, 2>() = eye;
    return s;
  }
  // p0 = (1 + r) p_n - r p_{n-1}, v = (p_n - p_{n-1}) / D with r = gap / D, samples iid.
  const double d = scene.velocity_spacing_s[i];
  const double r = scene.extrapolation_s[i] / d;
  const double var_p = (1 + r) * (1 + r) + r * r;
  const double var_v = 2.0 / (d * d);
  const double cov_pv = (1 + 2 * r) / d;
  s.topLeftCorner<2, 2>() = var_p * eye;
  s.bottomRightCorner<2, 2>() = var_v * eye;
  s.topRightCorner<2, 2>() = cov_pv * eye;
  s.bottomLeftCorner<2, 2>() = cov_pv * eye;
  return s;
}

FpBasis forwardPropagationBasis(const SocialForceParams& params, const SfmScene& scene,
                                const std::vector<SfmObstacle>& obstacles, double dt_s, int steps) {
  auto p = propagate(params, scene, obstacles, dt_s, steps,
                     {{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}});
  FpBasis b;
  b.mean_m = std::move(p.mean_m);
  b.obs = std::move(p.cov[0]);
  b.q_long = std::move(p.cov[1]);
  b.q_lat = std::move(p.cov[2]);
  return b;
}

}  // namespace detail

FpPrediction forwardPropagateSocialForce(const SocialForceParams& params, const SfmScene& scene,
                                         const std::vector<SfmObstacle>& obstacles, double dt_s,
                                         int steps, const FpNoise& noise) {
  if (const std::string p = noise.validate(); !p.empty()) {
    throw Error("forward propagation: bad noise: " + p);
  }
  auto p = detail::propagate(
      params, scene, obstacles, dt_s, steps,
      {{noise.obs_noise_m * noise.obs_noise_m, noise.accel_psd_long, noise.accel_psd_lat}});
  FpPrediction out;
  out.mean_m = std::move(p.mean_m);
  out.cov_m2 = std::move(p.cov[0]);
  return out;
}

}  // namespace covnav::prediction
