#include "covnav/prediction/windows.h"

#include <algorithm>

#include "covnav/core/error.h"

namespace covnav::prediction {

std::string WindowOptions::validate() const {
  if (obs_len < 1) return "obs_len must be >= 1";
  if (pred_len < 1) return "pred_len must be >= 1";
  if (stride < 1) return "stride must be >= 1";
  if (min_targets < 1) return "min_targets must be >= 1";
  return {};
}

std::vector<Window> buildWindows(const RecordedScene& rec, const WindowOptions& options) {
  if (const auto problem = options.validate(); !problem.empty()) {
    throw Error("buildWindows: " + problem);
  }
  const int seq_len = options.obs_len + options.pred_len;
  const auto& frames = rec.frames;
  const std::int64_t step = rec.format.frame_step;
  const double tol = 1e-6 * rec.format.dt_s;
  std::vector<Window> out;
  if (static_cast<int>(frames.size()) < seq_len) return out;
  for (std::size_t i = 0; i + seq_len <= frames.size(); i += options.stride) {
    if (frames[i + seq_len - 1] - frames[i] != static_cast<std::int64_t>(seq_len - 1) * step) {
      continue;  // the window would straddle a gap in the recording
    }
    const double t_first = rec.timeOf(frames[i]);
    const double t0 = rec.timeOf(frames[i + options.obs_len - 1]);
    const double t_last = rec.timeOf(frames[i + seq_len - 1]);
    Window w;
    w.scene = rec.scene.name;
    w.first_frame = frames[i];
    w.observation.t0_s = t0;
    w.observation.dt_s = rec.format.dt_s;
    w.observation.horizon_steps = options.pred_len;
    for (const auto& track : rec.scene.agents) {
      if (track.t_s.back() < t_first - tol || track.t_s.front() > t0 + tol) continue;
      core::AgentTrack obs, fut;
      obs.id = fut.id = track.id;
      for (std::size_t k = 0; k < track.size(); ++k) {
        const double t = track.t_s[k];
        if (t < t_first - tol || t > t_last + tol) continue;
        if (t <= t0 + tol) {
          obs.t_s.push_back(t);
          obs.p_world.push_back(track.p_world[k]);
        } else {
          fut.t_s.push_back(t);
          fut.p_world.push_back(track.p_world[k]);
        }
      }
      if (obs.empty()) continue;
      const bool full = static_cast<int>(obs.size()) == options.obs_len &&
                        static_cast<int>(fut.size()) == options.pred_len;
      if (full) w.targets.push_back(w.observation.agents.size());
      w.observation.agents.push_back(std::move(obs));
      w.future.push_back(std::move(fut));
    }
    if (static_cast<int>(w.targets.size()) >= options.min_targets) out.push_back(std::move(w));
  }
  return out;
}

}  // namespace covnav::prediction
