#include "crowd_motion.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "covnav/core/error.h"
#include "covnav/navigation/closest_approach.h"
#include "covnav/prediction/social_force.h"

namespace covnav::scenarios::detail {

using navigation::positionAt;

core::AgentTrack CrowdMotion::futureOf(int, double) const {
  throw Error("closed loop: only a replayed crowd knows its future (the oracle needs it)");
}

namespace {

/// The samples of a track in [lo, hi] (inclusive, 1e-9 s tolerance).
core::AgentTrack window(const core::AgentTrack& a, double lo, double hi) {
  core::AgentTrack out;
  out.id = a.id;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a.t_s[i] >= lo - 1e-9 && a.t_s[i] <= hi + 1e-9) out.append(a.t_s[i], a.p_world[i]);
  return out;
}

/// The recorded path of a track over [t0, t1]: its position at the clipped ends and the samples
/// between. Empty when the track does not cover any of [t0, t1].
PedestrianPath recordedPath(const core::AgentTrack& a, double t0, double t1) {
  PedestrianPath out;
  out.id = a.id;
  if (a.empty() || a.t_s.front() > t1 + 1e-12 || a.t_s.back() < t0 - 1e-12) return out;
  const double lo = std::max(t0, a.t_s.front()), hi = std::min(t1, a.t_s.back());
  out.t_s.push_back(lo);
  out.p_m.push_back(positionAt(a.t_s, a.p_world, lo));
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.t_s[i] > lo + 1e-12 && a.t_s[i] < hi - 1e-12) {
      out.t_s.push_back(a.t_s[i]);
      out.p_m.push_back(a.p_world[i]);
    }
  }
  if (hi > lo) {
    out.t_s.push_back(hi);
    out.p_m.push_back(positionAt(a.t_s, a.p_world, hi));
  }
  return out;
}

/// Recorded velocity of a track at t: the segment that contains t (the first or last one
/// outside the span), zero for a single sample.
Eigen::Vector2d recordedVelocity(const core::AgentTrack& a, double t) {
  if (a.size() < 2) return Eigen::Vector2d::Zero();
  std::size_t j = 1;
  while (j + 1 < a.size() && a.t_s[j] < t) ++j;
  return (a.p_world[j] - a.p_world[j - 1]) / (a.t_s[j] - a.t_s[j - 1]);
}

// ---- replay ------------------------------------------------------------------------------------

class ReplayMotion : public CrowdMotion {
 public:
  explicit ReplayMotion(const core::Scene& crowd) : crowd_(crowd) {}

  std::vector<core::AgentTrack> tracks(double t, double keep) const override {
    std::vector<core::AgentTrack> out;
    for (const auto& a : crowd_.agents) {
      if (a.empty() || a.t_s.front() > t + 1e-9 || a.t_s.back() < t - keep - 1e-9) continue;
      core::AgentTrack w = window(a, t - keep, t);
      if (!w.empty()) out.push_back(std::move(w));
    }
    return out;
  }

  std::vector<PedestrianPath> advance(double t0, double t1, const RobotMotion&) override {
    std::vector<PedestrianPath> out;
    for (const auto& a : crowd_.agents) {
      PedestrianPath p = recordedPath(a, t0, t1);
      if (!p.t_s.empty()) out.push_back(std::move(p));
    }
    return out;
  }

  core::AgentTrack futureOf(int id, double t) const override {
    for (const auto& a : crowd_.agents)
      if (a.id == id) return a.after(t);
    core::AgentTrack none;
    none.id = id;
    return none;
  }

 protected:
  const core::Scene& crowd_;
};

// ---- reactive (Social Force Model) -------------------------------------------------------------

class ReactiveMotion final : public CrowdMotion {
 public:
  ReactiveMotion(const core::Scene& crowd, double start, const std::vector<core::Obstacle>& obs)
      : crowd_(crowd), obstacles_(prediction::prepareObstacles(obs)) {
    agents_.resize(crowd.agents.size());
    for (std::size_t i = 0; i < crowd.agents.size(); ++i) {
      const auto& a = crowd.agents[i];
      Agent& s = agents_[i];
      s.history = window(a, -std::numeric_limits<double>::infinity(), start);
      if (a.empty()) continue;
      // What the simulator (not the predictor) knows: where the pedestrian went and how fast.
      s.goal = a.p_world.back();
      double length = 0.0;
      for (std::size_t j = 1; j < a.size(); ++j) length += (a.p_world[j] - a.p_world[j - 1]).norm();
      const double duration = a.t_s.back() - a.t_s.front();
      s.speed = duration > 0.0 ? length / duration : 0.0;
      s.standing =
          duration <= 0.0 || (a.p_world.back() - a.p_world.front()).norm() / duration <= 0.05;
    }
    activate(start);
  }

  std::vector<core::AgentTrack> tracks(double t, double keep) const override {
    std::vector<core::AgentTrack> out;
    for (const auto& s : agents_) {
      if (s.history.empty() || s.history.t_s.back() < t - keep - 1e-9) continue;
      core::AgentTrack w = window(s.history, t - keep, t);
      if (!w.empty()) out.push_back(std::move(w));
    }
    return out;
  }

  std::vector<PedestrianPath> advance(double t0, double t1, const RobotMotion& robot) override {
    activate(t0);
    std::vector<std::size_t> idx;
    prediction::SfmScene scene;
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      if (!agents_[i].active) continue;
      idx.push_back(i);
      const Agent& s = agents_[i];
      scene.agents.push_back(
          {crowd_.agents[i].id, s.goal, s.standing ? 0.0 : s.speed, s.standing, {}});
      scene.initial.push_back({s.p, s.v});
    }
    std::vector<PedestrianPath> out;
    if (idx.empty()) return out;
    // The robot is one more agent that the pedestrians avoid; its own SFM motion is ignored.
    const Eigen::Vector2d rp = robot.p_m.front(), rv = robot.v_start_mps;
    const double rs = rv.norm();
    scene.agents.push_back({std::numeric_limits<int>::min(),
                            rs > 1e-6 ? Eigen::Vector2d(rp + 100.0 * rv / rs) : rp,
                            rs,
                            rs <= 1e-6,
                            {}});
    scene.initial.push_back({rp, rv});
    scene.velocity_spacing_s.assign(scene.agents.size(), t1 - t0);
    scene.extrapolation_s.assign(scene.agents.size(), 0.0);
    const auto next = prediction::rolloutSocialForce(params_, scene, obstacles_, t1 - t0, 1);
    for (std::size_t j = 0; j < idx.size(); ++j) {
      Agent& s = agents_[idx[j]];
      PedestrianPath path;
      path.id = crowd_.agents[idx[j]].id;
      path.t_s = {t0, t1};
      path.p_m = {s.p, next[j][0]};
      out.push_back(std::move(path));
      s.v = (next[j][0] - s.p) / (t1 - t0);
      s.p = next[j][0];
      s.history.append(t1, s.p);
      const double last = crowd_.agents[idx[j]].t_s.back();
      // It leaves where its recording left the scene, or 10 s after its recording ended.
      if (t1 >= last && ((s.p - s.goal).norm() < 0.5 || t1 > last + 10.0)) {
        s.active = false;
        s.done = true;
      }
    }
    return out;
  }

 private:
  struct Agent {
    core::AgentTrack history;
    Eigen::Vector2d p = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero(), goal;
    double speed = 0.0;
    bool standing = false, active = false, done = false;
  };

  void activate(double t) {
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      Agent& s = agents_[i];
      const auto& a = crowd_.agents[i];
      if (s.active || s.done || a.empty() || a.t_s.front() > t + 1e-9) continue;
      if (a.t_s.back() < t - 1e-9) {
        s.done = true;  // gone before the robot came
        continue;
      }
      s.active = true;
      s.p = positionAt(a.t_s, a.p_world, t);
      s.v = recordedVelocity(a, t);
      if (s.history.empty() || s.history.t_s.back() < t - 1e-9) s.history.append(t, s.p);
    }
  }

  const core::Scene& crowd_;
  std::vector<prediction::SfmObstacle> obstacles_;
  prediction::SocialForceParams params_;
  std::vector<Agent> agents_;
};

// ---- sampled from the predictions --------------------------------------------------------------

class SampledMotion final : public ReplayMotion {
 public:
  explicit SampledMotion(const core::Scene& crowd) : ReplayMotion(crowd) {}

  std::vector<core::AgentTrack> tracks(double t, double keep) const override {
    std::vector<core::AgentTrack> out;
    for (const auto& a : crowd_.agents) {
      const auto it = sampled_.find(a.id);
      const core::AgentTrack& src = it != sampled_.end() ? it->second.history : a;
      if (src.empty() || src.t_s.front() > t + 1e-9 || src.t_s.back() < t - keep - 1e-9) continue;
      core::AgentTrack w = window(src, t - keep, t);
      if (!w.empty()) out.push_back(std::move(w));
    }
    return out;
  }

  void beginCycle(double t, const std::vector<core::PredictedTrajectory>& predictions,
                  const planner::CrowdRiskOptions& risk, std::mt19937_64& rng) override {
    draws_.clear();
    risk_.reset();
    if (predictions.empty()) return;
    risk_ = std::make_unique<planner::CrowdRisk>(predictions, risk);
    std::normal_distribution<double> n01(0.0, 1.0);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (std::size_t i = 0; i < predictions.size(); ++i) {
      const int id = predictions[i].agent_id;
      Draw d;
      d.agent = i;
      const auto mix = risk_->distributionAt(i, t);
      double r = u01(rng), acc = 0.0;
      d.component = mix.size() - 1;
      for (std::size_t c = 0; c < mix.size(); ++c) {
        acc += mix.components()[c].weight;
        if (r <= acc) {
          d.component = c;
          break;
        }
      }
      d.z = Eigen::Vector2d(n01(rng), n01(rng));
      draws_[id] = d;
      if (!sampled_.count(id)) {
        // From now on this agent moves by the draws: its history so far is the recorded one.
        Sampled s;
        for (const auto& a : crowd_.agents)
          if (a.id == id) s.history = window(a, -std::numeric_limits<double>::infinity(), t);
        s.end_s = t;
        for (const auto& a : crowd_.agents)
          if (a.id == id && !a.empty()) s.end_s = a.t_s.back();
        sampled_[id] = std::move(s);
      }
    }
  }

  std::vector<PedestrianPath> advance(double t0, double t1, const RobotMotion& robot) override {
    std::vector<PedestrianPath> out;
    for (const auto& a : crowd_.agents) {
      const auto it = sampled_.find(a.id);
      if (it == sampled_.end()) {
        PedestrianPath p = recordedPath(a, t0, t1);
        if (!p.t_s.empty()) out.push_back(std::move(p));
        continue;
      }
      Sampled& s = it->second;
      if (t0 >= s.end_s) continue;  // its recording has ended: it left
      PedestrianPath p;
      p.id = a.id;
      const auto d = draws_.find(a.id);
      const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / kKnotStep - 1e-9)));
      for (int k = 0; k <= n; ++k) {
        const double t = t0 + (t1 - t0) * k / n;
        Eigen::Vector2d x;
        if (d == draws_.end() || !risk_) {
          x = s.history.p_world.back();  // not predicted this cycle: it stands
        } else {
          const auto mix = risk_->distributionAt(d->second.agent, t);
          const auto& g = mix.components()[std::min(d->second.component, mix.size() - 1)].gaussian;
          const Eigen::Matrix2d l = g.cov().llt().matrixL();
          x = g.mean() + l * d->second.z;
        }
        p.t_s.push_back(t);
        p.p_m.push_back(x);
        if (k > 0 && t > s.history.t_s.back() + 1e-9) s.history.append(t, x);
      }
      out.push_back(std::move(p));
    }
    (void)robot;
    return out;
  }

 private:
  static constexpr double kKnotStep = 0.05;  // the sampled path is linear between these
  struct Draw {
    std::size_t agent = 0, component = 0;
    Eigen::Vector2d z = Eigen::Vector2d::Zero();
  };
  struct Sampled {
    core::AgentTrack history;
    double end_s = 0.0;
  };
  std::unique_ptr<planner::CrowdRisk> risk_;
  std::map<int, Draw> draws_;
  std::map<int, Sampled> sampled_;
};

}  // namespace

std::unique_ptr<CrowdMotion> makeCrowdMotion(PedestrianMotion motion, const core::Scene& crowd,
                                             double start_time_s,
                                             const std::vector<core::Obstacle>& obstacles) {
  switch (motion) {
    case PedestrianMotion::kReplay:
      return std::make_unique<ReplayMotion>(crowd);
    case PedestrianMotion::kReactive:
      return std::make_unique<ReactiveMotion>(crowd, start_time_s, obstacles);
    case PedestrianMotion::kSampled:
      return std::make_unique<SampledMotion>(crowd);
  }
  throw Error("closed loop: unknown pedestrian motion");
}

}  // namespace covnav::scenarios::detail
