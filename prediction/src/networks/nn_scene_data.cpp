#include "networks/nn_scene_data.h"

#include <cmath>

#include "covnav/core/error.h"
#include "networks/nn_data.h"

namespace covnav::prediction::detail {

namespace {

/// Appends one scene: per agent its grid positions (world) and masks over `slots` slots.
void appendScene(SceneSet& s, const std::vector<std::vector<Eigen::Vector2d>>& pos,
                 const std::vector<std::vector<float>>& mask, const std::vector<int>& last_obs,
                 const std::vector<std::size_t>& index, const std::vector<bool>& target) {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  for (std::size_t a = 0; a < pos.size(); ++a) origin += pos[a][last_obs[a]];
  if (!pos.empty()) origin /= static_cast<double>(pos.size());
  s.origin_world.push_back(origin);
  for (std::size_t a = 0; a < pos.size(); ++a) {
    for (int t = 0; t < s.slots; ++t) {
      const bool m = mask[a][t] > 0;
      const Eigen::Vector2d p = m ? Eigen::Vector2d(pos[a][t] - origin) : Eigen::Vector2d::Zero();
      s.pos.push_back(static_cast<float>(p.x()));
      s.pos.push_back(static_cast<float>(p.y()));
      s.mask.push_back(m ? 1.0f : 0.0f);
    }
    s.target.push_back(target[a] ? 1.0f : 0.0f);
    s.agent_index.push_back(index[a]);
  }
  s.first_agent.push_back(s.first_agent.back() + pos.size());
}

}  // namespace

int SceneSet::lastObserved(std::size_t a) const {
  for (int t = obs_len - 1; t >= 0; --t) {
    if (mask[a * slots + t] > 0) return t;
  }
  return -1;
}

SceneSet sceneFromObservation(const Observation& obs, int obs_len) {
  SceneSet s;
  s.obs_len = s.slots = obs_len;
  const std::size_t n = obs.agents.size();
  std::vector<std::vector<Eigen::Vector2d>> pos(n);
  std::vector<std::vector<float>> mask(n);
  std::vector<int> last(n);
  std::vector<std::size_t> index(n);
  for (std::size_t i = 0; i < n; ++i) {
    index[i] = i;
    last[i] = toGrid(obs.agents[i], obs.t0_s, obs.dt_s, obs_len, pos[i], mask[i]);
    if (last[i] < 0) {
      pos[i].assign(obs_len, Eigen::Vector2d::Zero());
      mask[i].assign(obs_len, 0.0f);
      pos[i][0] = obs.agents[i].p_world.back();
      mask[i][0] = 1.0f;
      last[i] = 0;
    }
  }
  appendScene(s, pos, mask, last, index, std::vector<bool>(n, false));
  return s;
}

SceneSet scenesFromWindows(const std::vector<Window>& windows, int obs_len, int pred_len) {
  SceneSet s;
  s.obs_len = obs_len;
  s.slots = obs_len + pred_len;
  for (const auto& w : windows) {
    const auto& obs = w.observation;
    std::vector<std::vector<Eigen::Vector2d>> pos;
    std::vector<std::vector<float>> mask;
    std::vector<int> last;
    std::vector<std::size_t> index;
    std::vector<bool> target(obs.agents.size(), false);
    for (std::size_t idx : w.targets) target[idx] = true;
    std::vector<bool> kept_target;
    for (std::size_t i = 0; i < obs.agents.size(); ++i) {
      std::vector<Eigen::Vector2d> po, pf;
      std::vector<float> mo, mf;
      const int lo = toGrid(obs.agents[i], obs.t0_s, obs.dt_s, obs_len, po, mo);
      if (lo < 0) continue;  // seen before the grid only
      toGrid(w.future[i], obs.t0_s + pred_len * obs.dt_s, obs.dt_s, pred_len, pf, mf);
      po.insert(po.end(), pf.begin(), pf.end());
      mo.insert(mo.end(), mf.begin(), mf.end());
      if (target[i]) {
        for (float m : mo) {
          if (m <= 0) {
            throw Error("scenesFromWindows: target agent " + std::to_string(obs.agents[i].id) +
                        " of " + w.scene + " lacks a full observation or future");
          }
        }
      }
      pos.push_back(std::move(po));
      mask.push_back(std::move(mo));
      last.push_back(lo);
      index.push_back(i);
      kept_target.push_back(target[i]);
    }
    appendScene(s, pos, mask, last, index, kept_target);
  }
  return s;
}

double rmsStepDisplacement(const SceneSet& s) {
  double ss = 0.0, cnt = 0.0;
  for (std::size_t a = 0; a < s.agents(); ++a) {
    for (int t = 1; t < s.slots; ++t) {
      const std::size_t i = a * s.slots + t;
      if (s.mask[i] <= 0 || s.mask[i - 1] <= 0) continue;
      const double dx = s.pos[2 * i] - s.pos[2 * i - 2], dy = s.pos[2 * i + 1] - s.pos[2 * i - 1];
      ss += dx * dx + dy * dy;
      cnt += 2;
    }
  }
  return cnt > 0 ? std::sqrt(ss / cnt) : 1.0;
}

}  // namespace covnav::prediction::detail
