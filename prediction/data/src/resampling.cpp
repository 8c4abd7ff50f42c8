#include "covnav/prediction/resampling.h"

#include <cmath>

#include "covnav/core/error.h"

namespace covnav::prediction {

namespace {
constexpr double kOnGridS = 1e-6;  ///< a sample this close to a grid time is taken as it is
}  // namespace

std::string GridOptions::validate() const {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) return "dt_s must be > 0";
  if (obs_len < 1) return "obs_len must be >= 1";
  if (horizon_steps < 1) return "horizon_steps must be >= 1";
  if (!(max_gap_s > 0.0)) return "max_gap_s must be > 0";
  return {};
}

core::AgentTrack resampleTrack(const core::AgentTrack& track, double t0_s,
                               const GridOptions& options) {
  if (auto p = options.validate(); !p.empty()) throw Error("resampleTrack: " + p);
  const core::AgentTrack seen = track.until(t0_s);
  core::AgentTrack out;
  out.id = track.id;
  if (seen.empty()) return out;
  const double dt = options.dt_s;
  const double t_first = seen.t_s.front(), t_last = seen.t_s.back();
  std::size_t j = 0;  // seen.t_s[j] is the first sample at or after the grid time
  for (int k = options.obs_len - 1; k >= 0; --k) {
    const double t = t0_s - k * dt;
    if (t < t_first - kOnGridS || t > t_last + kOnGridS) continue;
    while (j < seen.size() && seen.t_s[j] < t - kOnGridS) ++j;
    if (j < seen.size() && std::abs(seen.t_s[j] - t) <= kOnGridS) {
      out.append(t, seen.p_world[j]);
      continue;
    }
    if (j == 0 || j >= seen.size()) continue;
    const double ta = seen.t_s[j - 1], tb = seen.t_s[j];
    if (tb - ta > options.max_gap_s) continue;
    const double w = (t - ta) / (tb - ta);
    out.append(t, (1.0 - w) * seen.p_world[j - 1] + w * seen.p_world[j]);
  }
  if (!out.empty()) return out;
  // No grid time inside the span: the latest sample on the nearest grid time.
  const double k = std::round((t0_s - t_last) / dt);
  if (k <= options.obs_len - 1) out.append(t0_s - k * dt, seen.p_world.back());
  return out;
}

Observation resampleObservation(const std::vector<core::AgentTrack>& tracks, double t0_s,
                                const GridOptions& options) {
  Observation obs;
  obs.t0_s = t0_s;
  obs.dt_s = options.dt_s;
  obs.horizon_steps = options.horizon_steps;
  for (const auto& track : tracks) {
    auto r = resampleTrack(track, t0_s, options);
    if (!r.empty()) obs.agents.push_back(std::move(r));
  }
  obs.validate();
  return obs;
}

}  // namespace covnav::prediction
