#include "networks/nn_data.h"

#include <algorithm>
#include <cmath>

#include "covnav/core/error.h"
#include "covnav/core/progress.h"
#include "covnav/prediction/evaluation.h"
#include "covnav/prediction/splits.h"

namespace covnav::prediction::detail {

int toGrid(const core::AgentTrack& track, double t0, double dt, int T,
           std::vector<Eigen::Vector2d>& pos, std::vector<float>& mask) {
  pos.assign(T, Eigen::Vector2d::Zero());
  mask.assign(T, 0.0f);
  int last = -1;
  for (std::size_t i = 0; i < track.size(); ++i) {
    const double k = (T - 1) + (track.t_s[i] - t0) / dt;
    const long slot = std::lround(k);
    if (slot < 0 || slot >= T || std::abs(k - static_cast<double>(slot)) > 0.5) continue;
    pos[slot] = track.p_world[i];  // a later sample in the same slot wins
    mask[slot] = 1.0f;
    last = std::max(last, static_cast<int>(slot));
  }
  return last;
}

namespace {

/// Every agent of an observation on the T-slot grid ending at t0 (toGrid), for inference and
/// training alike. An agent whose samples are all older than the grid keeps its last sample in
/// the oldest slot, so it is still predicted and still a neighbour (a window's agents always
/// have a sample on the grid, so this never changes a training sample).
struct ObservationGrid {
  std::vector<std::vector<Eigen::Vector2d>> pos;
  std::vector<std::vector<float>> mask;
  std::vector<int> last;
};

ObservationGrid observationGrid(const Observation& obs, int T) {
  const std::size_t n = obs.agents.size();
  ObservationGrid g;
  g.pos.resize(n);
  g.mask.resize(n);
  g.last.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    g.last[i] = toGrid(obs.agents[i], obs.t0_s, obs.dt_s, T, g.pos[i], g.mask[i]);
    if (g.last[i] < 0 && !obs.agents[i].empty()) {
      g.pos[i].assign(T, Eigen::Vector2d::Zero());
      g.mask[i].assign(T, 0.0f);
      g.pos[i][0] = obs.agents[i].p_world.back();
      g.mask[i][0] = 1.0f;
      g.last[i] = 0;
    }
  }
  return g;
}

void appendAgent(SampleSet& s, const Observation& obs, std::size_t self,
                 const std::vector<std::vector<Eigen::Vector2d>>& grid_pos,
                 const std::vector<std::vector<float>>& grid_mask, const std::vector<int>& last) {
  const int T = s.options.obs_len;
  const int K = s.options.max_neighbours;
  const Eigen::Vector2d origin = grid_pos[self][last[self]];
  s.origin_world.push_back(origin);
  s.agent_id.push_back(obs.agents[self].id);
  s.horizon_shift.push_back(static_cast<float>(T - 1 - last[self]));
  for (int t = 0; t < T; ++t) {
    const bool m = grid_mask[self][t] > 0;
    const Eigen::Vector2d p =
        m ? Eigen::Vector2d(grid_pos[self][t] - origin) : Eigen::Vector2d::Zero();
    s.obs.push_back(static_cast<float>(p.x()));
    s.obs.push_back(static_cast<float>(p.y()));
    s.obs_mask.push_back(m ? 1.0f : 0.0f);
  }
  // Neighbours: other agents with a sample on the grid, nearest first (distance between the
  // agent's origin and the neighbour's last grid position), within the radius.
  std::vector<std::pair<double, std::size_t>> cand;
  for (std::size_t j = 0; j < obs.agents.size(); ++j) {
    if (j == self || last[j] < 0) continue;
    const double d = (grid_pos[j][last[j]] - origin).norm();
    if (d <= s.options.neighbour_radius_m) cand.emplace_back(d, j);
  }
  // Only the K nearest are used: a partial sort gives exactly the first K of the full sort (the
  // pairs (distance, index) are distinct), in N log K instead of N log N.
  const std::size_t keep = std::min(cand.size(), static_cast<std::size_t>(std::max(K, 0)));
  std::partial_sort(cand.begin(), cand.begin() + static_cast<std::ptrdiff_t>(keep), cand.end());
  for (int k = 0; k < K; ++k) {
    const bool present = k < static_cast<int>(cand.size());
    for (int t = 0; t < T; ++t) {
      const bool m = present && grid_mask[cand[k].second][t] > 0;
      const Eigen::Vector2d p =
          m ? Eigen::Vector2d(grid_pos[cand[k].second][t] - origin) : Eigen::Vector2d::Zero();
      s.nb.push_back(static_cast<float>(p.x()));
      s.nb.push_back(static_cast<float>(p.y()));
      s.nb_mask.push_back(m ? 1.0f : 0.0f);
    }
  }
  ++s.size;
}

}  // namespace

void SampleSet::append(const SampleSet& o) {
  auto cat = [](auto& a, const auto& b) { a.insert(a.end(), b.begin(), b.end()); };
  cat(obs, o.obs);
  cat(obs_mask, o.obs_mask);
  cat(nb, o.nb);
  cat(nb_mask, o.nb_mask);
  cat(fut, o.fut);
  cat(base, o.base);
  cat(horizon_shift, o.horizon_shift);
  cat(origin_world, o.origin_world);
  cat(agent_id, o.agent_id);
  size += o.size;
}

SampleSet SampleSet::select(const std::vector<std::size_t>& idx) const {
  SampleSet s;
  s.options = options;
  s.size = idx.size();
  auto pick = [&](const auto& src, auto& dst, std::size_t stride) {
    if (src.empty()) return;
    dst.reserve(idx.size() * stride);
    for (std::size_t i : idx) {
      dst.insert(dst.end(), src.begin() + i * stride, src.begin() + (i + 1) * stride);
    }
  };
  pick(obs, s.obs, T() * 2);
  pick(obs_mask, s.obs_mask, T());
  pick(nb, s.nb, K() * T() * 2);
  pick(nb_mask, s.nb_mask, K() * T());
  pick(fut, s.fut, P() * 2);
  pick(base, s.base, P() * 2);
  pick(horizon_shift, s.horizon_shift, 1);
  pick(origin_world, s.origin_world, 1);
  pick(agent_id, s.agent_id, 1);
  return s;
}

SampleSet samplesFromObservation(const Observation& obs, const SampleOptions& options) {
  SampleSet s;
  s.options = options;
  const ObservationGrid g = observationGrid(obs, options.obs_len);
  for (std::size_t i = 0; i < obs.agents.size(); ++i) appendAgent(s, obs, i, g.pos, g.mask, g.last);
  return s;
}

SampleSet samplesFromWindows(const std::vector<Window>& windows, const SampleOptions& options) {
  SampleSet all;
  all.options = options;
  const int T = options.obs_len, P = options.pred_len;
  for (const auto& w : windows) {
    const auto& obs = w.observation;
    const ObservationGrid g = observationGrid(obs, T);
    for (std::size_t idx : w.targets) {
      if (g.last[idx] != T - 1 || static_cast<int>(w.future[idx].size()) != P) {
        throw Error("samplesFromWindows: target agent " + std::to_string(obs.agents[idx].id) +
                    " of " + w.scene + " lacks a full observation or future");
      }
      appendAgent(all, obs, idx, g.pos, g.mask, g.last);
      const Eigen::Vector2d origin = all.origin_world.back();
      for (int k = 0; k < P; ++k) {
        const Eigen::Vector2d p = w.future[idx].p_world[k] - origin;
        all.fut.push_back(static_cast<float>(p.x()));
        all.fut.push_back(static_cast<float>(p.y()));
      }
    }
  }
  return all;
}

double rmsObservedPosition(const SampleSet& s) {
  double ss = 0.0, cnt = 0.0;
  for (std::size_t i = 0; i < s.obs_mask.size(); ++i) {
    if (s.obs_mask[i] > 0) {
      ss += s.obs[2 * i] * s.obs[2 * i] + s.obs[2 * i + 1] * s.obs[2 * i + 1];
      cnt += 2;
    }
  }
  return cnt > 0 ? std::sqrt(ss / cnt) : 1.0;
}

std::vector<float> baseMeansForWindows(const Predictor& base, const std::vector<Window>& windows,
                                       const SampleSet& samples, bool progress,
                                       const std::string& label) {
  std::vector<float> out;
  out.reserve(samples.size * samples.P() * 2);
  std::size_t n = 0;
  core::ProgressBar bar(label, windows.size(), progress);
  for (std::size_t wi = 0; wi < windows.size(); ++wi) {
    const auto& w = windows[wi];
    const auto preds = predictWindow(base, w);
    for (std::size_t idx : w.targets) {
      const Eigen::Vector2d origin = samples.origin_world.at(n++);
      for (const auto& step : preds[idx].steps) {
        const Eigen::Vector2d m = step.top().mean() - origin;
        out.push_back(static_cast<float>(m.x()));
        out.push_back(static_cast<float>(m.y()));
      }
    }
    bar.update(wi + 1);
  }
  bar.finish();
  if (n != samples.size) throw Error("baseMeansForWindows: sample order mismatch");
  return out;
}

void setBaseMeans(SampleSet& samples, const std::vector<core::PredictedTrajectory>& preds) {
  if (preds.size() != samples.size) throw Error("setBaseMeans: one prediction per sample needed");
  samples.base.clear();
  samples.base.reserve(samples.size * samples.P() * 2);
  for (std::size_t i = 0; i < samples.size; ++i) {
    for (const auto& step : preds[i].steps) {
      const Eigen::Vector2d m = step.top().mean() - samples.origin_world[i];
      samples.base.push_back(static_cast<float>(m.x()));
      samples.base.push_back(static_cast<float>(m.y()));
    }
  }
}

}  // namespace covnav::prediction::detail
