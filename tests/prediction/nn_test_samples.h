#pragma once

// The synthetic inputs of the network tests (one generator each): random samples on the
// observation grid and a small scene of walkers.

#include <cmath>
#include <random>

#include "covnav/prediction/observation.h"
#include "networks/nn_data.h"

namespace covnav::prediction::detail {

/// Random samples on the default grid (T 8, K 12, P 12): agent 0 sees only its last 3 slots,
/// agent 1 has no neighbour, agent 2 misses its last slot (horizon shift 1) and its first two,
/// agent 3 has 2 slots, agent 4 has all 12 neighbours on every slot; the others have random
/// neighbour masks. Masked entries are zero, as samplesFromObservation writes them.
inline SampleSet randomSamples(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> normal;
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  SampleSet s;
  const std::size_t T = s.T(), K = s.K(), P = s.P();
  s.size = n;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t first = 0, last = T - 1;
    if (i == 0) first = T - 3;
    if (i == 2) first = 2, last = T - 2;
    if (i == 3) first = T - 2;
    for (std::size_t t = 0; t < T; ++t) {
      const bool m = t >= first && t <= last;
      s.obs.push_back(m ? 2.0f * normal(rng) : 0.0f);
      s.obs.push_back(m ? 2.0f * normal(rng) : 0.0f);
      s.obs_mask.push_back(m ? 1.0f : 0.0f);
    }
    s.horizon_shift.push_back(static_cast<float>(T - 1 - last));
    for (std::size_t k = 0; k < K; ++k) {
      for (std::size_t t = 0; t < T; ++t) {
        const bool m = i == 4 || (i != 1 && unit(rng) < 0.6f);
        s.nb.push_back(m ? 3.0f * normal(rng) : 0.0f);
        s.nb.push_back(m ? 3.0f * normal(rng) : 0.0f);
        s.nb_mask.push_back(m ? 1.0f : 0.0f);
      }
    }
    for (std::size_t k = 0; k < P; ++k) {
      s.base.push_back(0.5f * (k + 1) * normal(rng));
      s.base.push_back(0.5f * (k + 1) * normal(rng));
    }
    s.origin_world.emplace_back(0.0, 0.0);
    s.agent_id.push_back(static_cast<int>(i));
  }
  return s;
}

/// A scene of walkers in a 6 x 6 m square (close enough to pool each other): agent 0 seen for 2
/// slots, agent 1 once, agent 2 with a missing slot, agent 3 last seen 2 slots before t0 (it is
/// rolled out from there), the others for all 8 slots.
inline Observation walkersObservation(unsigned seed, int agents = 9) {
  Observation obs;
  obs.t0_s = 10.0;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int a = 0; a < agents; ++a) {
    covnav::core::AgentTrack tr;
    tr.id = 10 + a;
    const Eigen::Vector2d p0(6.0 * u(rng), 6.0 * u(rng));
    const double h = 6.283 * u(rng), v = 0.3 + 1.2 * u(rng);
    const int samples = a == 0 ? 2 : a == 1 ? 1 : 8;
    for (int k = 8 - samples; k < 8; ++k) {
      if (a == 2 && k == 4) continue;
      if (a == 3 && k >= 6) continue;
      const double t = obs.t0_s - (7 - k) * 0.4;
      tr.append(t, p0 + v * (t - obs.t0_s) * Eigen::Vector2d(std::cos(h), std::sin(h)) +
                       0.03 * Eigen::Vector2d(u(rng), u(rng)));
    }
    obs.agents.push_back(tr);
  }
  return obs;
}

}  // namespace covnav::prediction::detail
